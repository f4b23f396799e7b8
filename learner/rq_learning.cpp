#include "learner/rq_learning.hpp"

namespace rookie::learn {

std::string_view to_string(AlphaSchedule s) {
    return s == AlphaSchedule::Constant ? "constant" : "visits";
}

}  // namespace rookie::learn
