#include "learner/rq_learning.hpp"

namespace rookie::learn {

std::string_view to_string(AlphaSchedule s) {
    return s == AlphaSchedule::Constant ? "constant" : "visits";
}

std::string_view to_string(Method m) {
    switch (m) {
        case Method::QLambda:
            return "qlambda";
        case Method::OneStep:
            return "q";
        case Method::Model:
            return "model";
    }
    return "qlambda";
}

namespace {

constexpr Method Methods[] = {Method::QLambda, Method::OneStep, Method::Model};
constexpr AlphaSchedule Schedules[] = {AlphaSchedule::Constant, AlphaSchedule::Visits};

template <class Enum, std::size_t N>
std::optional<Enum> parse_name(const Enum (&all)[N], std::string_view name) {
    for (const Enum e : all)
        if (name == to_string(e)) return e;
    return std::nullopt;
}

template <class Enum, std::size_t N>
std::vector<std::string> names_of(const Enum (&all)[N]) {
    std::vector<std::string> out;
    for (const Enum e : all) out.emplace_back(to_string(e));
    return out;
}

}  // namespace

std::optional<Method> parse_method(std::string_view name) {
    return parse_name(Methods, name);
}

std::optional<AlphaSchedule> parse_schedule(std::string_view name) {
    return parse_name(Schedules, name);
}

std::vector<std::string> method_names() {
    return names_of(Methods);
}

std::vector<std::string> schedule_names() {
    return names_of(Schedules);
}

}  // namespace rookie::learn
