#include "learner/rq_learning.hpp"

#include "base/enum_names.hpp"

namespace rookie::learn {

namespace {

constexpr EnumName<Method> Methods[] = {
    {Method::QLambda, "qlambda"}, {Method::OneStep, "q"}, {Method::Model, "model"}};
constexpr EnumName<AlphaSchedule> Schedules[] = {{AlphaSchedule::Constant, "constant"},
                                                 {AlphaSchedule::Visits, "visits"}};

}  // namespace

std::string_view to_string(AlphaSchedule s) {
    return name_of(Schedules, s);
}

std::string_view to_string(Method m) {
    return name_of(Methods, m);
}

std::optional<Method> parse_method(std::string_view name) {
    return value_of(Methods, name);
}

std::optional<AlphaSchedule> parse_schedule(std::string_view name) {
    return value_of(Schedules, name);
}

std::vector<std::string> method_names() {
    return names_of(Methods);
}

std::vector<std::string> schedule_names() {
    return names_of(Schedules);
}

}  // namespace rookie::learn
