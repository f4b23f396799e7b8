#include "app/json.hpp"

#include <fmt/format.h>

namespace rookie {

std::string dump_json(const Json& j) {
    return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

void print_json(const Json& j) {
    fmt::print("{}\n", dump_json(j));
}

}  // namespace rookie
