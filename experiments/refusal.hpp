#pragma once
// Refusal: why a service (training, report, evaluation, ...) would not do what it was asked,
// in one line, and of which kind, so that every command maps it to the same exit code
// (app/refuse.hpp): a bad request (usage), a bad or missing file or record (data), or a stop
// asked for by the user (interrupted).

#include <string>
#include <utility>

namespace rookie {

struct Refusal {
    enum class Kind { Usage, Data, Interrupted };
    std::string message;
    Kind kind = Kind::Usage;

    [[nodiscard]] static Refusal usage(std::string m) { return {std::move(m), Kind::Usage}; }
    [[nodiscard]] static Refusal data(std::string m) { return {std::move(m), Kind::Data}; }
};

}  // namespace rookie
