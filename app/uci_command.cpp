// `rookie uci`: the UCI engine (play/uci_engine.hpp) on stdin and stdout.

#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "play/uci_engine.hpp"

namespace rookie {

int run_uci() {
    // A GUI may close its end before the engine's last line (a bestmove released by `quit`):
    // that write then fails with EPIPE instead of killing the engine, which still exits 0.
    std::signal(SIGPIPE, SIG_IGN);
    UciEngine engine([](const std::string& line) {
        std::fwrite(line.data(), 1, line.size(), stdout);
        std::fputc('\n', stdout);
        std::fflush(stdout);
    });
    std::string line;
    while (std::getline(std::cin, line))
        if (!engine.handle(line)) return code(ExitCode::Success);
    engine.quit();  // EOF means quit
    return code(ExitCode::Success);
}

}  // namespace rookie
