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

std::optional<Method> parse_method(std::string_view name) {
    for (const Method m : {Method::QLambda, Method::OneStep, Method::Model})
        if (name == to_string(m)) return m;
    return std::nullopt;
}

}  // namespace rookie::learn
