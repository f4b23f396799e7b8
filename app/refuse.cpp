#include "app/refuse.hpp"

#include <fmt/format.h>

#include "app/exit_code.hpp"
#include "app/interrupt.hpp"

namespace rookie {

int refuse(std::string_view command, const Refusal& r) {
    fmt::print(stderr, "rookie {}: {}\n", command, r.message);
    switch (r.kind) {
        case Refusal::Kind::Usage:
            return code(ExitCode::Usage);
        case Refusal::Kind::Data:
            return code(ExitCode::Data);
        case Refusal::Kind::Interrupted:
            break;
    }
    return InterruptGuard::exit_code();
}

int fail(std::string_view command, ExitCode exit, std::string_view message) {
    fmt::print(stderr, "rookie {}: {}\n", command, message);
    return code(exit);
}

}  // namespace rookie
