#include <catch2/catch.hpp>

#include "tests/run_command.hpp"

using rookie::testing::rookie_binary;
using rookie::testing::run_command;

namespace {

bool one_line(const std::string& s) {
    return !s.empty() && s.back() == '\n' && s.find('\n') == s.size() - 1;
}

}  // namespace

TEST_CASE("help on the program and every subcommand exits 0", "[cli]") {
    for (const char* args : {"--help", "perft --help", "bench --help", "demo --help"}) {
        INFO(args);
        const auto r = run_command(rookie_binary() + " " + args);
        REQUIRE(r.exit_code == 0);
        REQUIRE(r.out.find("Usage:") != std::string::npos);
    }
}

TEST_CASE("the version flag prints the version", "[cli]") {
    const auto r = run_command(rookie_binary() + " --version");
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out.rfind("rookie ", 0) == 0);
}

TEST_CASE("usage errors exit 2 with one line on stderr", "[cli]") {
    for (const char* args :
         {"", "--bogus", "frobnicate", "perft", "perft '8/8/8/4k3/8/8/8/R3K3 w - - 0 1'",
          "perft '8/8/8/4k3/8/8/8/R3K3 w - - 0 1' x", "perft '8/8/8/4k3/8/8/8/R3K3 w - - 0 1' 99",
          "bench nonsense", "bench --depth 0"}) {
        INFO(args);
        const auto r = run_command(rookie_binary() + " " + args);
        REQUIRE(r.exit_code == 2);
        REQUIRE(one_line(r.err));
        REQUIRE(r.out.empty());
    }
}

TEST_CASE("perft prints the count last, and divide lists root moves", "[cli]") {
    auto r = run_command(rookie_binary() + " perft '8/8/8/4k3/8/8/8/R3K3 w - - 0 1' 4");
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out == "Nodes searched: 13224\n");

    r = run_command(rookie_binary() + " perft '8/8/8/8/8/8/1Rk5/K7 b - - 0 1' 2 --divide");
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out.rfind("c2c1: 15\nc2d1: 16\nc2c3: 16\nc2d3: 16\n\n", 0) == 0);
    REQUIRE(r.out.size() > 20);
    REQUIRE(r.out.substr(r.out.size() - 19) == "Nodes searched: 63\n");

    // Black owning the rook: moves are printed as in the given position.
    r = run_command(rookie_binary() + " perft 'r3k3/8/8/8/4K3/8/8/8 b - - 0 1' 1 --divide");
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out.find("a8a2: 1") != std::string::npos);
    REQUIRE(r.out.find("Nodes searched: 15") != std::string::npos);
}

TEST_CASE("perft on a bad FEN exits 3 with the parser's message", "[cli]") {
    const auto r = run_command(rookie_binary() + " perft '8/8/8/4k3/8/8/4p3/R3K3 w - - 0 1' 3");
    REQUIRE(r.exit_code == 3);
    REQUIRE(r.err == "rookie perft: bad FEN: not a KRK position: 'p' on e2\n");
    REQUIRE(r.out.empty());
}

TEST_CASE("bench perft runs at a small depth and agrees with Stockfish", "[cli]") {
    const auto r = run_command(rookie_binary() + " bench perft --depth 4 --json");
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out.find("\"mismatch\":false") != std::string::npos);
    REQUIRE(r.out.find("\"nodes\":13224") != std::string::npos);
}
