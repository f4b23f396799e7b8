#include "play/version.hpp"

namespace rookie {

std::string_view version() {
    return ROOKIE_VERSION;  // defined by play/CMakeLists.txt from project(VERSION)
}

}  // namespace rookie
