#pragma once
// Refusal: why a service (training, report, evaluation, ...) would not do what it was asked,
// in one line, and of which kind, so that every command maps it to the same exit code
// (app/refuse.hpp): a bad request (usage), a bad or missing file or record (data), or a stop
// asked for by the user (interrupted).

#include <string>

namespace rookie {

struct Refusal {
    enum class Kind { Usage, Data, Interrupted };
    std::string message;
    Kind kind = Kind::Usage;
};

}  // namespace rookie
