#include "play/version.hpp"

namespace rookie {

std::string_view version() {
    return ROOKIE_VERSION;  // defined by app/CMakeLists.txt from project(VERSION)
}

}  // namespace rookie
