#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "board/pgn.hpp"
#include "board/sized.hpp"
#include "board/sized_notation.hpp"
#include "tests/run_command.hpp"
#include "tests/temp_dir.hpp"
#include "tests/xml_check.hpp"

using rookie::testing::rookie_binary;
using rookie::testing::run_command;

namespace {

bool one_line(const std::string& s) {
    return !s.empty() && s.back() == '\n' && s.find('\n') == s.size() - 1;
}

// The subcommands a --help text lists (the first word of each line under "Subcommands:").
std::vector<std::string> subcommands(const std::string& help) {
    std::vector<std::string> out;
    const auto at = help.find("\nSubcommands:\n");
    if (at == std::string::npos) return out;
    std::istringstream lines(help.substr(at + 14));
    for (std::string line; std::getline(lines, line);)
        if (std::istringstream words(line); words >> line) out.push_back(line);
    return out;
}

// What `tablebase build`, `stats --json` and `verify` print on one board.
struct TablebaseWants {
    std::vector<std::string> build, stats;
    std::string verify;
};

// The three commands on one board (`size`: "" for 8x8, or " --size N") and database (`db`:
// " --db FILE"): each exits 0 and prints what `wants` lists; the build shows no mismatch with
// the references, and stats reads the stored table (nothing on stderr).
void require_build_stats_verify(const std::string& size, const std::string& db,
                                const TablebaseWants& wants) {
    auto r = run_command(rookie_binary() + " tablebase build" + size + db);
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out.find("MISMATCH") == std::string::npos);
    for (const auto& want : wants.build) REQUIRE(r.out.find(want) != std::string::npos);

    r = run_command(rookie_binary() + " tablebase stats" + size + " --json" + db);
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.err.empty());  // read from the database, not rebuilt
    for (const auto& want : wants.stats) REQUIRE(r.out.find(want) != std::string::npos);

    r = run_command(rookie_binary() + " tablebase verify" + size + db);
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out.find(wants.verify) != std::string::npos);
}

}  // namespace

TEST_CASE("docs/cli.md holds every command's --help as the binary prints it", "[cli]") {
    const std::string doc =
        rookie::testing::read_file(std::filesystem::path(ROOKIE_SOURCE_DIR) / "docs/cli.md");
    // Every command and subcommand, found through the binary's own help.
    std::vector<std::string> commands{""};
    for (const auto& c : subcommands(run_command(rookie_binary() + " --help").out)) {
        commands.push_back(c);
        for (const auto& s : subcommands(run_command(rookie_binary() + " " + c + " --help").out))
            commands.push_back(c + " " + s);
    }
    REQUIRE(commands.size() > 15);
    std::size_t blocks = 0;
    for (std::size_t at = doc.find("<!-- rookie"); at != std::string::npos;
         at = doc.find("<!-- rookie", at + 1))
        ++blocks;
    REQUIRE(blocks == commands.size());  // no block for a command that is gone
    for (const auto& c : commands) {
        const std::string cmd = c.empty() ? "rookie" : "rookie " + c;
        CAPTURE(cmd);
        const auto r = run_command(rookie_binary() + (c.empty() ? "" : " " + c) + " --help");
        REQUIRE(r.exit_code == 0);
        const std::string marker = "<!-- " + cmd + " --help -->\n```text\n";
        const auto at = doc.find(marker);
        INFO("make cli-docs writes docs/cli.md's --help section anew");
        REQUIRE(at != std::string::npos);
        const auto from = at + marker.size();
        const auto to = doc.find("\n```\n", from);
        REQUIRE(to != std::string::npos);
        REQUIRE(doc.substr(from, to + 1 - from) == r.out);
    }
}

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

TEST_CASE("tablebase build stores the table and prints the reference comparison", "[cli]") {
    rookie::testing::TempDir dir;
    require_build_stats_verify("", " --db '" + (dir / "r.db").string() + "'",
                               {.build = {"propagate (17 rounds)", "175168      175168  ok"},
                                .stats = {"\"legal_black\":223944"},
                                .verify = "399112 positions checked, 0 errors"});
}

TEST_CASE("tablebase --size builds, stores, verifies and probes an n x n table", "[cli]") {
    rookie::testing::TempDir dir;
    const std::string db = " --db '" + (dir / "r.db").string() + "'";
    require_build_stats_verify(
        " --size 6", db,
        {.build = {"6x6 KRK tablebase built and stored", "25440       25440  ok (REFERENCE.md)",
                   "12          12  ok (OEIS A225552)"},
         .stats = {"\"size\":6,\"legal_white\":25440,\"legal_black\":35360",
                   "\"ply_classes\":[14,70,36,231,"},
         .verify = "60800 positions checked, 0 errors"});

    // Another size is not in the file: built in memory, said on stderr.
    auto r = run_command(
        rookie_binary() + " tablebase probe --size 12 --json" + db +
        " '12/12/12/12/12/12/12/4k7/12/12/1K10/R11 w - - 0 1' '8/8/8/4k3/8/8/8/R3K3 w - -'");
    REQUIRE(r.exit_code == 3);
    REQUIRE(r.err.find("no 12x12 tablebase") != std::string::npos);
    REQUIRE(r.out.find("\"size\":12,\"stm\":\"w\",\"result\":\"win\",\"dtm\":21,\"best\":[") !=
            std::string::npos);
    REQUIRE(r.out.find("\"error\":\"placement: 8 ranks; expected 12 (--size 12)\"") !=
            std::string::npos);

    r = run_command(rookie_binary() + " tablebase probe --size 10 --quiet" + db +
                    " 'k9/10/1K8/10/10/10/10/10/10/9R w - - 0 1'");
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out == "mate in 1 (Rj10#)\n");

    for (const char* bad : {" tablebase build --size 17", " tablebase stats --size 2",
                            " tablebase verify --size 6 --gaviota /usr/share/gaviotatb/gtb4"}) {
        r = run_command(rookie_binary() + bad + db);
        INFO(bad);
        REQUIRE(r.exit_code == 2);
        REQUIRE_FALSE(r.err.empty());
    }
}

TEST_CASE("train --size learns on a small board and eval --size plays the policy on another",
          "[cli]") {
    rookie::testing::TempDir dir;
    const std::string db = " --db '" + (dir / "r.db").string() + "'";
    auto r = run_command(
        rookie_binary() +
        " train --size 5 --episodes 1000 --checkpoint-every 1000 --seed 3 --quiet" + db);
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out.find("krk-random-5x5-s3: 1000 episodes") != std::string::npos);
    REQUIRE(r.out.find("exact against the random king") != std::string::npos);

    r = run_command(rookie_binary() +
                    " eval --size 6 --strategy learned --policy krk-random-5x5-s3 --json --quiet" +
                    db);
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out.find("\"size\":6") != std::string::npos);
    REQUIRE(r.out.find("\"starts\":25440") != std::string::npos);
    // Under the progress shield by default, its proof computed on the 6x6 graph.
    REQUIRE(r.out.find("\"policy\":\"krk-random-5x5-s3\",\"shield\":\"progress\"") !=
            std::string::npos);
    r = run_command(rookie_binary() +
                    " eval --size 6 --strategy learned --policy krk-random-5x5-s3 --defender "
                    "optimal --json --quiet" +
                    db);
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out.find("\"starts\":25440,\"mates\":25440") != std::string::npos);
    REQUIRE(r.out.find("\"draw_probability\":0.0,") != std::string::npos);
    REQUIRE(r.out.find("\"forced_draw_starts\":0") != std::string::npos);
    r = run_command(rookie_binary() +
                    " eval --size 6 --strategy learned --policy krk-random-5x5-s3 --shield none "
                    "--json --quiet" +
                    db);
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out.find("\"policy\":\"krk-random-5x5-s3\",\"shield\":\"none\"") !=
            std::string::npos);
    // The budget shield, from the 6x6 tables: mate from every start, the overrides measured.
    r = run_command(rookie_binary() +
                    " eval --size 6 --strategy learned --policy krk-random-5x5-s3 --shield budget "
                    "--defender optimal --json --quiet" +
                    db);
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out.find("\"starts\":25440,\"mates\":25440") != std::string::npos);
    REQUIRE(r.out.find("\"forced_draw_starts\":0") != std::string::npos);
    REQUIRE(r.out.find("\"shield\":\"budget\"") != std::string::npos);
    REQUIRE(r.out.find("\"shield_overrides_per_game\":") != std::string::npos);
    // play --size with it: rookie, white, moves under the budget shield.
    r = run_command(rookie_binary() +
                        " play --size 6 --strategy learned --policy krk-random-5x5-s3 --shield "
                        "budget --as black --fen '6/6/2k3/6/1K4/R5 w - - 0 1'" +
                        db,
                    "quit\n");
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("rookie plays"));
    // Even on 3x3, where the hand-made strategy's uniform choice lets the optimal defender draw
    // from 8 of the 108 starts, its proof holds every start, and so does the shield.
    r = run_command(rookie_binary() +
                    " eval --size 3 --strategy manual --defender optimal --json --quiet" + db);
    REQUIRE(r.out.find("\"forced_draw_starts\":8") != std::string::npos);
    r = run_command(rookie_binary() +
                    " eval --size 3 --strategy learned --policy krk-random-5x5-s3 --defender "
                    "optimal --json --quiet" +
                    db);
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out.find("\"starts\":108,\"mates\":108") != std::string::npos);
    REQUIRE(r.out.find("\"shield\":\"progress\"") != std::string::npos);
    // Expectimax on n x n: it mates from every start, in fewer moves than the hand-made strategy.
    r = run_command(rookie_binary() + " eval --size 5 --strategy expectimax --json --quiet" + db);
    REQUIRE(r.exit_code == 0);
    const double expectimax = std::stod(r.out.substr(r.out.find("\"mean_white_moves\":") + 19));
    REQUIRE(r.out.find("\"starts\":7040,\"mates\":7040") != std::string::npos);
    r = run_command(rookie_binary() + " eval --size 5 --strategy manual --json --quiet" + db);
    REQUIRE(expectimax < std::stod(r.out.substr(r.out.find("\"mean_white_moves\":") + 19)));

    // explain --size: the relations and r-actions of a 12x12 position, with the DTM of each move.
    r = run_command(rookie_binary() + " explain --size 12 --json --quiet " +
                    "'12/12/12/12/12/12/12/4k7/12/12/1K10/R11 w - - 0 1'" + db);
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out.find("\"dtm\":21") != std::string::npos);
    REQUIRE(r.out.find("\"manual\":\"") != std::string::npos);
    r = run_command(rookie_binary() + " explain --size 12 '8/8/8/4k3/8/8/8/R3K3 w - - 0 1'" + db);
    REQUIRE(r.exit_code == 3);
    REQUIRE(r.err == "rookie explain: bad FEN: placement: 8 ranks; expected 12 (--size 12)\n");

    // The paper's protocol on 6x6: the learned policy under the shield mates the best defence
    // in every game; bare, it plays games too.
    // Under the budget shield too: the game carries its budget from move to move.
    for (const char* shield : {"progress", "budget"}) {
        r = run_command(rookie_binary() +
                        " eval --size 6 --strategy learned --policy krk-random-5x5-s3 --defender "
                        "optimal --positions 30 --repeat 2 --json --quiet --shield " +
                        shield + db);
        REQUIRE(r.exit_code == 0);
        REQUIRE_THAT(r.out, Catch::Contains("\"games\":60,\"mates\":60,"));
        REQUIRE_THAT(r.out, Catch::Contains("\"size\":6"));
    }
    r = run_command(rookie_binary() +
                    " eval --size 6 --strategy learned --policy krk-random-5x5-s3 --shield none "
                    "--positions 30 --json --quiet" +
                    db);
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("\"games\":90,"));

    r = run_command(rookie_binary() +
                    " eval --size 4 --strategy manual --defender optimal --json --quiet" + db);
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out.find("\"starts\":1312,\"mates\":1312") != std::string::npos);
    REQUIRE(r.out.find("\"forced_draw_starts\":0") != std::string::npos);

    for (const auto& [bad, message] : std::vector<std::pair<std::string, std::string>>{
             {" eval --size 6 --strategy manual --shield none", "applies to --strategy learned"},
             {" eval --size 20", "is not N or NxN with N from 3 to 16"},
             {" eval --size 5x6", "is not N or NxN"},
             {" train --size 0 --episodes 10", "is not N or NxN"}}) {
        r = run_command(rookie_binary() + bad + db);
        INFO(bad);
        REQUIRE(r.exit_code == 2);
        REQUIRE(r.err.find(message) != std::string::npos);
    }
}

TEST_CASE("tablebase probe answers arguments and stdin, text and JSON", "[cli]") {
    auto r = run_command(rookie_binary() +
                         " tablebase probe --db /nonexistent/r.db '8/8/8/8/8/2k5/1R6/K7 w - - 0 1' "
                         "'k6R/8/1K6/8/8/8/8/8 b - - 0 1' '8/8/8/8/8/4K3/1k6/R7 b - - 0 1'");
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.out == "mate in 16 (Kb1 Ka2 Rb1 Ra2 Rg2 Rh2 Rb7 Rb8)\ncheckmated\ndraw\n");
    // No database: built in memory, said once on stderr.
    REQUIRE(r.err.find("built one in memory") != std::string::npos);

    r = run_command(rookie_binary() + " tablebase probe --json --quiet",
                    "k7/8/1K6/8/8/8/8/7R b - - 0 1\n\nnot a fen\n8/8/8/4k3/8/8/8/4K3 w - -\n");
    REQUIRE(r.exit_code == 3);
    REQUIRE(r.out ==
            "{\"fen\":\"k7/8/1K6/8/8/8/8/7R b - - 0 1\",\"stm\":\"b\",\"result\":\"win\",\"dtm\":1,"
            "\"best\":[\"a8b8\"]}\n"
            "{\"fen\":\"not a fen\",\"error\":\"FEN has 3 fields; expected 6 (or 4 without the "
            "clocks)\"}\n"
            "{\"fen\":\"8/8/8/4k3/8/8/8/4K3 w - -\",\"stm\":\"w\",\"result\":\"draw\",\"dtm\":null,"
            "\"best\":[\"e1d1\",\"e1f1\",\"e1d2\",\"e1e2\",\"e1f2\"]}\n");

    r = run_command(rookie_binary() + " tablebase probe --quiet",
                    "8/8/8/8/8/2k5/1R6/K7 w - - 0 1\n8/8/8/8/8/2k5/1R6/K7 w Q - 0 1\n");
    REQUIRE(r.exit_code == 3);
    REQUIRE(r.err ==
            "rookie tablebase probe: line 2: bad FEN: castling rights 'Q' are not "
            "supported in KRK\n");
    REQUIRE(r.out.rfind("mate in 16", 0) == 0);
}

TEST_CASE("eval prints the exact figures as JSON", "[cli]") {
    const auto r = run_command(rookie_binary() +
                               " eval --strategy tablebase --defender random --exact --json");
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    REQUIRE(j.at("strategy") == "tablebase");
    REQUIRE(j.at("defender") == "random");
    REQUIRE(j.at("starts") == 175168);
    REQUIRE(j.at("mates") == 175168);
    REQUIRE(j.at("mean_white_moves").get<double>() == Approx(6.8948).margin(5e-5));
    REQUIRE(j.at("sd_white_moves").is_number());
    REQUIRE(j.at("draw_probability").get<double>() == Approx(0).margin(1e-9));
    REQUIRE(j.at("max_white_moves").is_number());
    REQUIRE(j.at("forced_draw_starts") == 0);
    REQUIRE(r.err.empty());  // --json keeps stderr quiet too
}

TEST_CASE("eval plays the paper's protocol", "[cli]") {
    const auto r = run_command(
        rookie_binary() + " eval --strategy expectimax --positions 100 --repeat 3 --seed 9 --json");
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("\"games\":300"));
    REQUIRE_THAT(r.out, Catch::Contains("\"mates\":300"));
}

TEST_CASE("eval and tablebase usage errors exit 2", "[cli]") {
    for (const char* args :
         {"eval --strategy nonsense", "eval --defender lazy", "eval --exact --positions 10",
          "eval --positions 0", "tablebase", "tablebase frobnicate",
          "eval --strategy learned --shield maybe", "play --strategy learned --shield maybe"}) {
        INFO(args);
        const auto r = run_command(rookie_binary() + " " + args);
        REQUIRE(r.exit_code == 2);
        REQUIRE(one_line(r.err));
    }
    // A shield is for the learned strategy only, and says so.
    for (const char* args :
         {"eval --strategy manual --shield none", "play --strategy tablebase --shield budget"}) {
        INFO(args);
        const auto r = run_command(rookie_binary() + " " + args);
        REQUIRE(r.exit_code == 2);
        REQUIRE(one_line(r.err));
        REQUIRE_THAT(r.err, Catch::Contains("--shield applies to --strategy learned"));
    }
}

TEST_CASE("a foreign database file is refused with exit 3 and not touched", "[cli]") {
    rookie::testing::TempDir dir;
    rookie::testing::write_file(dir / "x.db", "plain text, not SQLite\n");
    const std::string db = "'" + (dir / "x.db").string() + "'";
    for (const char* cmd : {"tablebase build", "tablebase stats", "eval"}) {
        INFO(cmd);
        const auto r = run_command(rookie_binary() + " " + cmd + " --db " + db);
        REQUIRE(r.exit_code == 3);
        REQUIRE(one_line(r.err));
        REQUIRE_THAT(r.err, Catch::Contains("not a SQLite database"));
        REQUIRE(rookie::testing::read_file(dir / "x.db") == "plain text, not SQLite\n");
    }
}

TEST_CASE("docs/relations.md is what explain --list --markdown prints", "[cli]") {
    const auto r = run_command(rookie_binary() + " explain --list --markdown");
    REQUIRE(r.exit_code == 0);
    const auto doc = rookie::testing::read_file(std::filesystem::path(ROOKIE_SOURCE_DIR) / "docs" /
                                                "relations.md");
    // Regenerate with: build/rookie explain --list --markdown > docs/relations.md
    REQUIRE(doc == r.out);
}

TEST_CASE("explain shows relations, r-actions with moves and DTMs, and the manual choice",
          "[cli]") {
    auto r =
        run_command(rookie_binary() + " explain '8/8/8/4k3/8/8/8/R3K3 w - - 0 1' --json --quiet");
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("{\"name\":\"rook_far\",\"holds\":true}"));
    REQUIRE_THAT(r.out, Catch::Contains("{\"name\":\"mate\",\"applicable\":false,\"moves\":[]}"));
    REQUIRE_THAT(r.out, Catch::Contains("{\"name\":\"squeeze\",\"applicable\":true,\"moves\":[{"
                                        "\"uci\":\"a1a4\",\"san\":\"Ra4\",\"dtm\":14}]}"));
    REQUIRE_THAT(r.out, Catch::Contains("\"manual\":\"squeeze\""));
    r = run_command(rookie_binary() + " explain '8/8/8/4k3/8/8/8/R3K3 w - - 0 1' --quiet");
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("manual strategy: squeeze"));
    // A black-owned rook is explained in the given orientation.
    r = run_command(rookie_binary() + " explain 'r3k3/8/8/8/4K3/8/8/8 b - - 0 1' --quiet");
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("(a8a4, dtm"));
}

TEST_CASE("explain refuses bad FENs and the defender's move with exit 3", "[cli]") {
    auto r = run_command(rookie_binary() + " explain 'garbage'");
    REQUIRE(r.exit_code == 3);
    REQUIRE(r.err ==
            "rookie explain: bad FEN: FEN has 1 fields; expected 6 (or 4 without the clocks)\n");
    r = run_command(rookie_binary() + " explain '8/8/8/4k3/8/8/8/R3K3 b - - 0 1'");
    REQUIRE(r.exit_code == 3);
    REQUIRE(one_line(r.err));
    r = run_command(rookie_binary() + " explain");
    REQUIRE(r.exit_code == 2);
}

TEST_CASE("rspace reports the r-space as JSON", "[cli]") {
    const auto r = run_command(rookie_binary() + " rspace --json");
    REQUIRE(r.exit_code == 0);
    for (const char* key :
         {"\"positions\":175168", "\"relations\":26", "\"ractions\":27",
          "\"rstates\":", "\"mean_applicable_ractions\":", "\"pairs\":", "\"violations\":["})
        REQUIRE_THAT(r.out, Catch::Contains(key));
}

TEST_CASE("eval knows the manual strategy", "[cli]") {
    const auto r = run_command(rookie_binary() + " eval --strategy manual --json --quiet");
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("\"mates\":175168"));
    REQUIRE_THAT(r.out, Catch::Contains("\"forced_draw_starts\":0"));
}

namespace {

// The Q rows of a stored policy, through sqlite3's CLI-independent view: the store API.
std::string q_rows(const std::filesystem::path& db, const std::string& name) {
    const auto r =
        run_command("sqlite3 '" + db.string() +
                    "' \"SELECT rstate, raction, q, visits FROM policy_q JOIN policy ON id = "
                    "policy_id WHERE name = '" +
                    name + "' ORDER BY rstate, raction\"");
    return r.out;
}

}  // namespace

TEST_CASE("train stores a policy that eval, policies and resume use", "[cli]") {
    rookie::testing::TempDir dir;
    const auto dbp = dir / "t.db";
    const std::string db = " --db '" + dbp.string() + "'";
    auto r = run_command(
        rookie_binary() +
        " train --method qlambda --episodes 600 --seed 4 --name full --json --quiet" + db);
    REQUIRE(r.exit_code == 0);
    for (const char* key : {"\"episodes\":600", "\"seconds\":", "\"episodes_per_second\":",
                            "\"r_states\":", "\"pairs\":", "\"final_mean_white_moves\":"})
        REQUIRE_THAT(r.out, Catch::Contains(key));

    // Interrupted after 300 episodes (a checkpoint), then resumed: the same Q-table.
    r = run_command(rookie_binary() +
                    " train --method qlambda --episodes 300 --seed 4 --name split --quiet "
                    "--checkpoint-every 100" +
                    db);
    REQUIRE(r.exit_code == 0);
    r = run_command(rookie_binary() + " train --episodes 600 --name split --resume --quiet" + db);
    REQUIRE(r.exit_code == 0);
    REQUIRE(q_rows(dbp, "full").size() > 1000);
    REQUIRE(q_rows(dbp, "split") == q_rows(dbp, "full"));

    // The model-based default: the same Q-table however often it checkpoints, and resumed
    // from its stored model, the same as learned in one go.
    r = run_command(rookie_binary() + " train --episodes 600 --seed 4 --name m1 --quiet" + db);
    REQUIRE(r.exit_code == 0);
    r = run_command(rookie_binary() +
                    " train --episodes 600 --seed 4 --name m2 --quiet --checkpoint-every 150" + db);
    REQUIRE(r.exit_code == 0);
    REQUIRE(q_rows(dbp, "m1").size() > 500);
    REQUIRE(q_rows(dbp, "m1") == q_rows(dbp, "m2"));
    r = run_command(rookie_binary() + " train --episodes 300 --seed 4 --name m3 --quiet" + db);
    REQUIRE(r.exit_code == 0);
    REQUIRE(q_rows(dbp, "m3") != q_rows(dbp, "m1"));
    r = run_command(rookie_binary() + " train --episodes 600 --name m3 --resume --quiet" + db);
    REQUIRE(r.exit_code == 0);
    REQUIRE(q_rows(dbp, "m3") == q_rows(dbp, "m1"));
    // A model that is not one is refused, and the policy is left as it was.
    run_command("sqlite3 '" + dbp.string() +
                "' \"UPDATE policy_model SET data = X'52' WHERE policy_id = (SELECT id FROM policy "
                "WHERE name = 'm3')\"");
    r = run_command(rookie_binary() + " train --episodes 900 --name m3 --resume --quiet" + db);
    REQUIRE(r.exit_code == 3);
    REQUIRE_THAT(r.err, Catch::Contains("has a damaged model"));
    REQUIRE(one_line(r.err));
    REQUIRE(q_rows(dbp, "m3") == q_rows(dbp, "m1"));

    // Several runs in parallel, with the paper's figure 9 over them.
    r = run_command(rookie_binary() + " train --runs 2 --episodes 1000 --name pair --json --quiet" +
                    db);
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("\"name\":\"pair-1\""));
    REQUIRE_THAT(r.out, Catch::Contains("\"name\":\"pair-2\""));
    REQUIRE_THAT(r.out, Catch::Contains("\"curve\":[{\"episode\":500,"));

    // A name in use is not overwritten.
    r = run_command(rookie_binary() + " train --episodes 10 --name full --quiet" + db);
    REQUIRE(r.exit_code == 2);
    REQUIRE_THAT(r.err, Catch::Contains("exists; use --resume"));

    r = run_command(rookie_binary() + " policies" + db);
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("full"));
    REQUIRE_THAT(r.out, Catch::Contains("split"));

    r = run_command(rookie_binary() + " eval --strategy learned --policy full --json --quiet" + db);
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("\"mates\":175168"));

    // A policy learned over another r-space is refused.
    run_command("sqlite3 '" + dbp.string() +
                "' \"UPDATE policy SET rspace_hash = 'feedfacefeedface' WHERE name = 'full'\"");
    r = run_command(rookie_binary() + " eval --strategy learned --policy full --quiet" + db);
    REQUIRE(r.exit_code == 3);
    REQUIRE_THAT(r.err, Catch::Contains("learned over another r-space"));
    REQUIRE(one_line(r.err));
    r = run_command(rookie_binary() + " eval --strategy learned --policy nonesuch --quiet" + db);
    REQUIRE(r.exit_code == 3);
}

TEST_CASE("SIGINT during train writes a checkpoint and exits 130", "[cli]") {
    rookie::testing::TempDir dir;
    const auto dbp = dir / "t.db";
    const auto err = dir / "err";
    // Interrupt only once training runs (tabulating takes long under the sanitizers).
    rookie::testing::write_file(
        dir / "run.sh", rookie_binary() +
                            " train --episodes 1000000000 --name long --no-progress --db '" +
                            dbp.string() + "' 2>'" + err.string() + "' &\npid=$!\n" +
                            "for i in $(seq 1 1200); do grep -q tabulated '" + err.string() +
                            "' && break; sleep 0.1; done\n" +
                            "sleep 1\nkill -INT $pid\nwait $pid\necho \"exit=$?\"\n");
    const auto r = run_command("sh '" + (dir / "run.sh").string() + "'");
    REQUIRE(r.out == "exit=130\n");
    REQUIRE_THAT(rookie::testing::read_file(err), Catch::Contains("checkpointed at"));
    const auto rows = run_command("sqlite3 '" + dbp.string() +
                                  "' \"SELECT episodes > 0 FROM policy WHERE name = 'long'\"");
    REQUIRE(rows.out == "1\n");
    // The default learner stored its model with the checkpoint, so --resume continues it.
    const auto episodes = run_command("sqlite3 '" + dbp.string() +
                                      "' \"SELECT episodes FROM policy WHERE name = 'long'\"");
    const long stopped = std::stol(episodes.out);
    const auto r2 =
        run_command(rookie_binary() + " train --resume --name long --quiet --json " +
                    "--episodes " + std::to_string(stopped + 200) + " --db '" + dbp.string() + "'");
    REQUIRE(r2.exit_code == 0);
    REQUIRE_THAT(r2.out, Catch::Contains("\"episodes\":" + std::to_string(stopped + 200) + ","));
}

TEST_CASE("rspace optimize stores a policy whose fresh evaluation matches", "[cli]") {
    rookie::testing::TempDir dir;
    const std::string db = " --db '" + (dir / "o.db").string() + "'";
    auto r = run_command(rookie_binary() +
                         " rspace optimize --max-iterations 2 --name pi --json --quiet" + db);
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("\"ending\":\"iteration limit\""));
    REQUIRE_THAT(r.out, Catch::Contains("\"start\":\"hand-made\""));
    REQUIRE_THAT(r.out, Catch::Contains("\"reached_best\":true"));
    const auto at = r.out.find("\"best_mean_white_moves\":");
    REQUIRE(at != std::string::npos);
    const double best = std::stod(r.out.substr(at + 24));
    REQUIRE(best < 11.4822);  // one improvement step already beats the hand-made order
    r = run_command(rookie_binary() +
                    " eval --strategy learned --policy pi --shield none --json --quiet" + db);
    REQUIRE(r.exit_code == 0);
    const auto mean_at = r.out.find("\"mean_white_moves\":");
    REQUIRE(std::stod(r.out.substr(mean_at + 19)) == Approx(best).margin(1e-6));
    REQUIRE_THAT(r.out, Catch::Contains("\"shield\":null"));
}

TEST_CASE("rspace and rspace optimize take --size N", "[cli]") {
    rookie::testing::TempDir dir;
    const std::string db = " --db '" + (dir / "o.db").string() + "'";
    auto r = run_command(rookie_binary() + " rspace --size 5 --json");
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("\"size\":5,\"positions\":7040,"));
    r = run_command(rookie_binary() + " rspace optimize --size 5 --name p5 --json --quiet" + db);
    REQUIRE(r.exit_code == 0);
    const auto at = r.out.find("\"best_mean_white_moves\":");
    REQUIRE(at != std::string::npos);
    const double best = std::stod(r.out.substr(at + 24));
    // Stored with its board size: eval --size 5 plays it to the same figure.
    r = run_command(rookie_binary() +
                    " eval --size 5 --strategy learned --policy p5 --shield none --json --quiet" +
                    db);
    REQUIRE(r.exit_code == 0);
    const auto mean_at = r.out.find("\"mean_white_moves\":");
    REQUIRE(std::stod(r.out.substr(mean_at + 19)) == Approx(best).margin(1e-6));
    // The name is taken: refused, in one line, unless --force.
    r = run_command(rookie_binary() + " rspace optimize --size 5 --name p5 --quiet" + db);
    REQUIRE(r.exit_code == 2);
    REQUIRE(r.err ==
            "rookie rspace optimize: policy 'p5' exists; use --force to replace it or "
            "another --name\n");
    r = run_command(rookie_binary() + " rspace optimize --size 5 --name p5 --force --quiet" + db);
    REQUIRE(r.exit_code == 0);
    for (const std::string& bad :
         {std::string(" rspace --size 2"), " rspace optimize --size 17" + db}) {
        r = run_command(rookie_binary() + bad);
        INFO(bad);
        REQUIRE(r.exit_code == 2);
        REQUIRE(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        REQUIRE_THAT(r.err, Catch::Contains("--size"));
    }
}

TEST_CASE("rspace diagnose splits the gap exactly and draws the most aliased r-states", "[cli]") {
    rookie::testing::TempDir dir;
    const std::string db = " --db '" + (dir / "d.db").string() + "'";
    const std::string pics = (dir / "pics").string();
    // 8x8, the hand-made strategy: its exact 11.4822 against the optimum's 5.7080.
    auto r = run_command(rookie_binary() + " rspace diagnose --policy manual --json --out '" +
                         pics + "'" + db);
    REQUIRE(r.exit_code == 0);
    auto j = nlohmann::json::parse(r.out);
    CHECK(j.at("subject") == "the hand-made strategy");
    CHECK(j.at("exact_mean").get<double>() == Approx(11.4822).margin(1e-4));
    CHECK(j.at("optimum").get<double>() == Approx(5.7080).margin(1e-4));
    CHECK(std::abs(j.at("residual").get<double>()) < 1e-6);
    const double parts = j.at("vocabulary").get<double>() + j.at("aliasing").get<double>() +
                         j.at("choice").get<double>();
    CHECK(parts == Approx(j.at("gap").get<double>()).margin(1e-6));
    CHECK(j.at("rstates").size() == 1042);  // every r-state of the 8x8 board
    REQUIRE(j.at("pairs").size() == 3);
    int files = 0;
    for (const auto& f : std::filesystem::directory_iterator(pics)) {
        std::ifstream in(f.path());
        const std::string svg((std::istreambuf_iterator<char>(in)), {});
        INFO(f.path().string());
        CHECK(rookie::testing::xml_problem(svg).empty());
        CHECK_THAT(svg, Catch::Contains("\u2656"));  // the rook on the board
        ++files;
    }
    CHECK(files == 3);
    // n x n, the default subject: the best r-space policy found afresh.
    r = run_command(rookie_binary() + " rspace diagnose --size 5 --top 3 --quiet" + db);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("on the 5x5 board under the best r-space policy found"));
    CHECK_THAT(r.out, Catch::Contains("aliasing (one r-action per r-state)"));
    // The estimate from the default learner's first games, beside the exact figures.
    r = run_command(rookie_binary() +
                    " rspace diagnose --size 5 --policy manual --estimate 300 --json" + db);
    REQUIRE(r.exit_code == 0);
    j = nlohmann::json::parse(r.out);
    REQUIRE(j.at("estimate").is_object());
    CHECK(j.at("estimate").at("games") == 300);
    CHECK(j.at("estimate").at("moves").get<long>() > 300);
    CHECK(j.at("rstates")[0].contains("estimated_aliasing"));
    // Bad input: one line each, nothing written.
    const std::string stored = " --db '" + (dir / "p.db").string() + "'";
    REQUIRE(run_command(rookie_binary() +
                        " rspace optimize --size 5 --max-iterations 1 --name p5 --quiet" + stored)
                .exit_code == 0);
    const std::string file = (dir / "a-file").string();
    std::ofstream(file) << "not a directory\n";
    const std::vector<std::tuple<std::string, int, std::string>> bad = {
        {" rspace diagnose --policy nope" + db, 3, "no database"},
        {" rspace diagnose --policy nope" + stored, 3, "no policy 'nope'"},
        {" rspace diagnose --seed 3" + db, 2, "--seed requires --estimate"},
        {" rspace diagnose --pictures 21" + db, 2, "--pictures"},
        {" rspace diagnose --size 17" + db, 2, "--size"},
        {" rspace diagnose --estimate -1" + db, 2, "--estimate"},
        {" rspace diagnose --policy manual --out '" + file + "'" + db, 3,
         "cannot create the directory"}};
    for (const auto& [args, exit, says] : bad) {
        r = run_command(rookie_binary() + args);
        INFO(args);
        CHECK(r.exit_code == exit);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK_THAT(r.err, Catch::Contains(says));
        CHECK(r.out.empty());
    }
}

TEST_CASE("rspace ablate leaves parts out in turn and searches the smallest set", "[cli]") {
    rookie::testing::TempDir dir;
    const std::string db = " --db '" + (dir / "a.db").string() + "'";
    auto r = run_command(rookie_binary() +
                         " rspace ablate --parts kings_close,take_opposition --seeds 1 "
                         "--games 100,300 --max-iterations 1 --threads 2 --json" +
                         db);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    const auto& rows = j.at("rows");
    REQUIRE(rows.size() == 4);  // the full set, the two parts, the smallest set found
    CHECK(rows[0].at("kind") == "full");
    CHECK(rows[0].at("rstates") == 1042);
    CHECK(rows[1].at("removed") == "kings_close");
    CHECK(rows[1].at("rstates").get<int>() < 1042);  // r-states merged
    CHECK(rows[2].at("removed") == "take_opposition");
    CHECK(rows[2].at("rstates") == 1042);  // the r-states unchanged
    CHECK(rows[3].at("kind") == "smallest set");
    for (const auto& row : rows) {
        REQUIRE(row.at("learned").size() == 2);
        CHECK(row.at("learned")[1].at("games") == 300);
        CHECK(row.at("learned")[1].at("seeds").size() == 1);
        CHECK(row.at("best_found").get<double>() > 5.708);  // never better than the optimum
    }
    const auto& smallest = j.at("smallest");
    CHECK(smallest.at("kept").size() + smallest.at("dropped").size() == 26);
    // Bad input: one line each.
    for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
             {" rspace ablate --parts nope", "'nope' is no relation or r-action"},
             {" rspace ablate --parts any_move", "'any_move'"},
             {" rspace ablate --games 300,100", "ascending"},
             {" rspace ablate --seeds x", "--seeds 'x'"},
             {" rspace ablate --only moves", "--only"},
             {" rspace ablate --games 100,100", "strictly ascending"},
             {" rspace ablate --parts kings_close --only ractions", "excludes"},
             {" rspace --size 6 ablate", "8x8 board only"}}) {
        r = run_command(rookie_binary() + args + db);
        INFO(args);
        CHECK(r.exit_code == 2);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK_THAT(r.err, Catch::Contains(says));
    }
}

TEST_CASE("rspace refine splits r-states as it plays, beside the hand-made r-space", "[cli]") {
    rookie::testing::TempDir dir;
    const std::string db = " --db '" + (dir / "r.db").string() + "'";
    auto r = run_command(rookie_binary() +
                         " rspace refine --seeds 1-2 --games 1000,2000 --block 500 --threshold 0 "
                         "--max-splits 5 --json" +
                         db);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    REQUIRE(j.at("refined").size() == 2);
    REQUIRE(j.at("handmade").size() == 2);
    const auto& refined = j.at("refined")[1];
    const auto& handmade = j.at("handmade")[1];
    CHECK(refined.at("games") == 2000);
    REQUIRE(refined.at("seeds").size() == 2);
    int splits = 0;
    for (std::size_t s = 0; s < 2; ++s) {
        // Three rounds of at most 5 splits before 2,000 games (at 500, 1,000 and 1,500).
        splits += refined.at("splits")[s].get<int>();
        CHECK(refined.at("splits")[s].get<int>() <= 15);
        CHECK(handmade.at("splits")[s] == 0);
        CHECK(refined.at("states")[s].get<int>() > 500);
    }
    CHECK(splits > 0);
    // The round at 500 games splits nothing on these seeds (too few moves a side), so at 1,000
    // both are the same run to the last digit: the refinement changes nothing but the states.
    CHECK(j.at("refined")[0].at("seeds") == j.at("handmade")[0].at("seeds"));
    for (const auto& bad :
         {std::string(" rspace refine --block 0"), std::string(" rspace refine --games 600,300"),
          std::string(" rspace refine --games 1000,1000"), std::string(" rspace --size 6 refine"),
          std::string(" rspace refine --max-splits 0")}) {
        r = run_command(rookie_binary() + bad + db);
        INFO(bad);
        CHECK(r.exit_code == 2);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
}

TEST_CASE("rspace scratch learns from the pool alone and plays on another board", "[cli]") {
    rookie::testing::TempDir dir;
    const std::string db = " --db '" + (dir / "r.db").string() + "'";
    auto r = run_command(rookie_binary() +
                         " rspace scratch --size 5 --play-on 6 --seeds 1-2 --games 400,800 "
                         "--block 200 --max-splits 10 --json" +
                         db);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j.at("size") == 5);
    REQUIRE(j.at("checkpoints").size() == 2);
    const auto& last = j.at("checkpoints")[1];
    CHECK(last.at("games") == 800);
    REQUIRE(last.at("seeds").size() == 2);
    for (std::size_t s = 0; s < 2; ++s) {
        // Rounds at 200, 400 and 600 games, at most 10 splits each.
        CHECK(last.at("splits")[s].get<int>() > 0);
        CHECK(last.at("splits")[s].get<int>() <= 30);
        CHECK(last.at("draw_probability")[s].get<double>() >= 0);
        CHECK(last.at("draw_probability")[s].get<double>() <= 1);
        CHECK(last.at("cpu_seconds")[s].get<double>() >=
              j.at("checkpoints")[0].at("cpu_seconds")[s].get<double>());
    }
    REQUIRE(j.at("played_on").size() == 1);
    CHECK(j.at("played_on")[0].at("size") == 6);
    CHECK(j.at("played_on")[0].at("seeds").size() == 2);
    CHECK(j.at("played_on")[0].at("handmade").get<double>() == Approx(7.6617).margin(1e-4));
    // Stored under a name, the first seed's final policy plays in eval and uci as it was
    // evaluated; the name is not taken twice without --force.
    const std::string learn = rookie_binary() +
                              " rspace scratch --size 5 --seeds 4 --games 600 --block 200 "
                              "--max-splits 10 --name tiny --json" +
                              db;
    r = run_command(learn);
    REQUIRE(r.exit_code == 0);
    const double learned =
        nlohmann::json::parse(r.out).at("checkpoints")[0].at("seeds")[0].get<double>();
    r = run_command(rookie_binary() + " eval --size 5 --strategy scratch --policy tiny --json" +
                    db);
    REQUIRE(r.exit_code == 0);
    CHECK(nlohmann::json::parse(r.out).at("mean_white_moves").get<double>() ==
          Approx(learned).epsilon(1e-12));
    r = run_command(learn);
    CHECK(r.exit_code == 3);
    CHECK_THAT(r.err, Catch::Contains("scratch policy 'tiny' exists; use --force"));
    CHECK(run_command(learn + " --force").exit_code == 0);
    r = run_command(rookie_binary() + " policies" + db);
    CHECK_THAT(r.out, Catch::Contains("learned from scratch (--strategy scratch --policy NAME):"));
    CHECK_THAT(r.out, Catch::Contains("tiny "));
    r = run_command(rookie_binary() + " eval --size 5 --strategy scratch --policy other" + db);
    CHECK(r.exit_code == 3);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_THAT(r.err, Catch::Contains("no policy learned from scratch named 'other'"));
    r = run_command(rookie_binary() + " uci",
                    "setoption name Strategy value scratch\nsetoption name Database value " +
                        (dir / "r.db").string() +
                        "\nposition fen 8/8/8/4k3/8/8/8/R3K3 w - - 0 1\ngo\nquit\n");
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("info string leaf "));
    CHECK_THAT(r.out, Catch::Contains("bestmove "));
    for (const auto& bad :
         {std::string(" rspace scratch --block 0"), std::string(" rspace scratch --games 600,300"),
          std::string(" rspace scratch --size 17"), std::string(" rspace scratch --play-on 2"),
          std::string(" rspace scratch --epsilon 1.5"),
          std::string(" rspace scratch --seeds 3-1")}) {
        r = run_command(rookie_binary() + bad + db);
        INFO(bad);
        CHECK(r.exit_code == 2);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
}

TEST_CASE("selfplay and train --self-play store a pair that eval plays as it learned", "[cli]") {
    rookie::testing::TempDir dir;
    const std::string db = " --db '" + (dir / "r.db").string() + "'";
    auto r = run_command(rookie_binary() +
                         " selfplay --size 5 --seeds 1-2 --white-games 1000 --block 500 "
                         "--games 1000,3000 --name duo --json" +
                         db);
    REQUIRE(r.exit_code == 0);
    auto j = nlohmann::json::parse(r.out);
    CHECK(j.at("schedule") == "repair");
    REQUIRE(j.at("checkpoints").size() == 2);
    const nlohmann::json last = j.at("checkpoints")[1];
    REQUIRE(last.at("optimal_holds").size() == 2);
    for (std::size_t s = 0; s < 2; ++s)
        CHECK(last.at("black_holds")[s].get<long>() <= last.at("optimal_holds")[s].get<long>());
    // The stored pair: white bare against the random king and against its defender, as the
    // first seed's last checkpoint measured them.
    r = run_command(rookie_binary() +
                    " eval --size 5 --strategy learned --policy duo --shield none --json" + db);
    REQUIRE(r.exit_code == 0);
    CHECK(nlohmann::json::parse(r.out).at("mean_white_moves").get<double>() ==
          Approx(last.at("white_random_means")[0].get<double>()).epsilon(1e-12));
    r = run_command(rookie_binary() +
                    " eval --size 5 --strategy learned --policy duo --shield none --defender "
                    "policy:duo-black --json" +
                    db);
    REQUIRE(r.exit_code == 0);
    j = nlohmann::json::parse(r.out);
    CHECK(j.at("fixed_defender").at("holds") == last.at("black_holds")[0]);
    CHECK(j.at("fixed_defender").at("optimal_holds") == last.at("optimal_holds")[0]);
    r = run_command(rookie_binary() +
                    " eval --size 5 --strategy manual --defender policy:duo-black" + db);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("it holds           0 starts"));
    // play --as white against it: its replies are its greedy choices, the PGN names it.
    r = run_command(rookie_binary() +
                        " play --size 5 --defender policy:duo-black --fen '5/5/2k2/5/R3K w - - 0 "
                        "1' --ascii" +
                        db,
                    "Ra4\npgn\nquit\n");
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("[Black \"rookie learned defender duo-black\"]"));
    CHECK_THAT(r.out, Catch::Contains("1. Ra4 K"));
    // train --self-play: one run, both sides stored.
    r = run_command(rookie_binary() +
                    " train --self-play --size 5 --episodes 800 --method qlambda --seed 3 "
                    "--name tsp" +
                    db);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("tsp: 800 games of self-play on 5x5"));
    r = run_command(rookie_binary() + " policies" + db);
    CHECK_THAT(r.out, Catch::Contains("learned defenders (eval --defender policy:NAME):"));
    CHECK_THAT(r.out, Catch::Contains("tsp-black "));
    CHECK_THAT(r.out, Catch::Contains("duo-black "));
    // Bad input, one line each: the exit code says whose fault.
    for (const auto& [args, code, message] : std::vector<std::tuple<std::string, int, std::string>>{
             {" train --self-play --size 5 --episodes 800 --name tsp", 3, "'tsp' exists"},
             {" train --self-play --runs 2", 2, "one run"},
             {" train --self-play --defender optimal", 2, "--defender does not go with"},
             {" train --self-play --domain grid", 2, "KRK's"},
             {" train --self-play --resume --name tsp", 2, "does not resume"},
             {" train --resume --name tsp --size 5", 2, "learned by self-play"},
             {" selfplay --games 300,100", 2, "strictly ascending"},
             {" selfplay --black-alpha 0", 2, "--black-alpha"},
             {" selfplay --schedule league", 2, "--schedule"},
             {" eval --size 5 --defender policy:nobody", 3, "no defender 'nobody'"},
             {" eval --size 6 --defender policy:duo-black", 3, "learned on 5x5, not 6x6"},
             {" eval --size 5 --defender policy:", 2, "needs a name"},
             {" eval --size 5 --defender policy:duo-black --positions 10", 2, "exactly"},
             {" eval --defender nobody", 2, "random, optimal or policy:NAME"},
             {" play --size 5 --defender policy:nobody", 3, "no defender 'nobody'"},
             {" play --size 5 --defender policy:duo-black --as black", 2, "--as white"},
             {" play --defender perfect", 2, "tablebase or policy:NAME"}}) {
        r = run_command(rookie_binary() + args + db);
        INFO(args);
        CHECK(r.exit_code == code);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK_THAT(r.err, Catch::Contains(message));
    }
}

TEST_CASE("sweep prints one job per run, runs them, and leaves databases alone", "[cli]") {
    rookie::testing::TempDir dir;
    const std::string runs = (dir / "runs").string();
    auto r =
        run_command(rookie_binary() +
                    " sweep --domain grid --method q,qlambda --prior handmade,shuffled "
                    "--param epsilon=0.1,0.2 --seeds 3-5 --episodes 20 --print-jobs --db-dir " +
                    runs);
    REQUIRE(r.exit_code == 0);
    REQUIRE(std::count(r.out.begin(), r.out.end(), '\n') == 2 * 2 * 2 * 3);
    REQUIRE_THAT(r.out, Catch::Contains(" train --no-progress --db " + runs +
                                        "/grid-qlambda-shuffled-epsilon0.2-s5.db --domain grid "
                                        "--method qlambda --prior shuffled --seed 5 --name "
                                        "grid-qlambda-shuffled-epsilon0.2-s5 --experiment "
                                        "grid-qlambda-shuffled-epsilon0.2"));
    REQUIRE(!std::filesystem::exists(runs));  // printing runs nothing

    // Bad grids are refused before anything runs, in one line; so is a bad ablation ladder,
    // which takes the seeds, games, rungs, directory and jobs, and nothing of the grid.
    for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
             {"--domain grid --seeds 5-3", "--seeds '5-3'"},
             {"--domain grid --seeds x", "--seeds 'x'"},
             {"--domain grid --param tau=1", "NAME one of epsilon"},
             {"--domain grid --param epsilon=2", "not a number in [0, 1]"},
             {"--domain grid --defender optimal", "--defender applies to --domain krk"},
             {"--domain grid --method sarsa", "--method"},
             {"--ladder --method model", "--method excludes --ladder"},
             {"--ladder --domain grid", "--domain excludes --ladder"},
             {"--rungs rstate-ractions", "--rungs requires --ladder"},
             {"--ladder --episodes 999",
              "--episodes 999: the ladder's first checkpoint is 1000 games"},
             {"--ladder --seeds 3-x", "--seeds '3-x'"}}) {
        r = run_command(rookie_binary() + " sweep " + args + " --db-dir " + runs);
        CAPTURE(args, r.err);
        REQUIRE(r.exit_code == 2);
        REQUIRE(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        REQUIRE_THAT(r.err, Catch::Contains(message));
    }
    REQUIRE(!std::filesystem::exists(runs));

    // Run locally, two at a time; a second sweep finds them done, and an unfinished or
    // foreign database is reported and left alone.
    const std::string grid =
        " sweep --domain grid --method q --seeds 1-3 --episodes 20 -j 2 "
        "--quiet --db-dir " +
        runs;
    r = run_command(rookie_binary() + grid);
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("3 runs: 3 trained, 0 already done"));
    r = run_command(rookie_binary() + " policies --db " + runs + "/grid-q-handmade-s2.db");
    REQUIRE_THAT(r.out, Catch::Contains("grid-q-handmade-s2"));
    {
        std::ofstream f(dir / "runs" / "grid-q-handmade-s3.db", std::ios::trunc);
        f << "not a database";
    }
    r = run_command(rookie_binary() + grid);
    REQUIRE(r.exit_code == 1);
    REQUIRE_THAT(r.out, Catch::Contains("3 runs: 0 trained, 2 already done, 1 left unfinished"));
    REQUIRE_THAT(r.err, Catch::Contains("grid-q-handmade-s3.db does not hold the run"));
    REQUIRE(rookie::testing::read_file(dir / "runs" / "grid-q-handmade-s3.db") == "not a database");
}

TEST_CASE("play through a pipe: garbage, a judged move, undo, mate, pgn", "[cli]") {
    const auto r =
        run_command(rookie_binary() + " play --ascii --fen 'k7/8/1K6/8/8/8/8/7R w - - 0 1'",
                    "this is not a move\nRa1+\nundo\nRh8\nRh7\npgn\nquit\n");
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("white to move; mate in 1"));
    // One line saying why, then the prompt again.
    REQUIRE_THAT(r.out, Catch::Contains("white> move 'this is not a move' is neither UCI"));
    REQUIRE_THAT(r.out, Catch::Contains("Ra1+ loses 2 move(s): mate in 3 instead of 1"));
    REQUIRE_THAT(r.out, Catch::Contains("rookie plays K"));  // the defender answered the check
    REQUIRE_THAT(r.out, Catch::Contains("Rh8# is optimal"));
    REQUIRE_THAT(r.out, Catch::Contains("game over: white mates"));
    REQUIRE_THAT(r.out, Catch::Contains("the game is over (white mates)"));
    REQUIRE_THAT(r.out, Catch::Contains("[FEN \"k7/8/1K6/8/8/8/8/7R w - - 0 1\"]"));
    REQUIRE_THAT(r.out, Catch::Contains("1. Rh8# 1-0"));
}

TEST_CASE("play defends as black against the engine and refuses a bad FEN", "[cli]") {
    auto r = run_command(
        rookie_binary() + " play --as black --ascii --fen 'k7/8/1K6/8/8/8/8/7R w - - 0 1'",
        "quit\n");
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("rookie plays Rh8#"));
    r = run_command(rookie_binary() + " play --fen 'nonsense'", "");
    REQUIRE(r.exit_code == 3);
    REQUIRE(one_line(r.err));
}

namespace {

// Every king move of the n x n board in coordinates, one a line: a human who types them all plays
// the first that is legal (each other one refused with a line saying why), whatever the position.
std::string every_king_move(int n) {
    auto name = [](int f, int r) { return std::string(1, char('a' + f)) + std::to_string(r + 1); };
    std::string out;
    for (int f = 0; f < n; ++f)
        for (int r = 0; r < n; ++r)
            for (int df = -1; df <= 1; ++df)
                for (int dr = -1; dr <= 1; ++dr)
                    if ((df || dr) && f + df >= 0 && f + df < n && r + dr >= 0 && r + dr < n)
                        out += name(f, r) + name(f + df, r + dr) + "\n";
    return out;
}

// The tablebase's answer for a position of the n x n board: "mate in 7 (Kd2 Rb5)".
std::string probe(const std::string& fen, int n, const std::string& db) {
    const auto r = run_command(rookie_binary() + " tablebase probe --quiet --size " +
                               std::to_string(n) + db + " '" + fen + "'");
    REQUIRE(r.exit_code == 0);
    return r.out.substr(0, r.out.size() - 1);
}

// The game `pgn` printed: from its Event tag to the line that ends the movetext.
std::string pgn_in(const std::string& out) {
    const auto at = out.rfind("[Event ");
    REQUIRE(at != std::string::npos);
    const auto movetext = out.find("\n\n", at);
    return out.substr(at, out.find("\nwhite> ", movetext) - at + 1);
}

// The engine plays `strategy` as white on n x n against a human who tries every king move in
// turn: it mates, the PGN printed replays to that mate, and (the tablebase strategy) each of its
// moves is DTM-optimal.
void engine_mates_on(int n, const std::string& options, const std::string& db,
                     const std::string& strategy = "tablebase") {
    std::string input;
    for (int i = 0; i < 60; ++i) input += every_king_move(n);
    const auto r =
        run_command(rookie_binary() + " play --size " + std::to_string(n) +
                        " --as black --ascii --seed 4 --strategy " + strategy + options + db,
                    input + "pgn\nquit\n");
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("game over: white mates"));
    REQUIRE_THAT(r.out, !Catch::Contains("playing the manual strategy"));  // no fallback
    REQUIRE_THAT(r.out, Catch::Contains("[White \"rookie " + strategy + "\"]"));
    REQUIRE_THAT(r.out, Catch::Contains("black> illegal move '"));  // a refused try: one line
    const auto game = rookie::parse_sized_pgn(pgn_in(r.out));
    REQUIRE(game.ok());
    REQUIRE(game->start.size == n);
    REQUIRE(game->result == "1-0");
    REQUIRE_THAT(r.out, Catch::Contains("[Variant \"" + std::to_string(n) + "x" +
                                        std::to_string(n) + "+0_fairy\"]"));
    // Each white move DTM-optimal: the tablebase's mate in d before it, mate in d - 1 after.
    rookie::sized::Position p = game->start;
    std::string fens;
    int white_moves = 0;
    for (auto m : game->moves) {
        const bool white = p.side_to_move == rookie::Color::White;
        if (white) fens += rookie::sized::to_fen(p) + "\n";
        p = rookie::sized::make_move(p, m);
        if (white) fens += rookie::sized::to_fen(p) + "\n";
        white_moves += white;
    }
    REQUIRE(rookie::sized::is_checkmate(p));
    REQUIRE(white_moves >= 1);
    if (strategy != "tablebase") return;
    const auto probed = run_command(
        rookie_binary() + " tablebase probe --quiet --size " + std::to_string(n) + db, fens);
    REQUIRE(probed.exit_code == 0);
    std::istringstream lines(probed.out);
    auto dtm = [](const std::string& line) {
        return line == "checkmated" ? 0 : std::stoi(line.substr(line.find("mate in ") + 8));
    };
    for (std::string before, after; std::getline(lines, before) && std::getline(lines, after);) {
        INFO(before << " -> " << after);
        REQUIRE(dtm(after) == dtm(before) - 1);
    }
}

}  // namespace

TEST_CASE("play --size 10 and 5: the engine's tablebase strategy mates a scripted defender",
          "[cli]") {
    rookie::testing::TempDir dir;
    const std::string db = " --db '" + (dir / "r.db").string() + "'";
    engine_mates_on(10, " --fen '10/10/10/10/4k5/10/10/10/1K8/R9 w - - 0 1'", db);
    engine_mates_on(5, "", db);  // a random start of the 5x5 board
    // A policy learned on 5x5 plays 6x6 under the progress shield, its proof computed there.
    const auto trained =
        run_command(rookie_binary() + " train --size 5 --episodes 1000 --seed 3 --quiet" + db);
    REQUIRE(trained.exit_code == 0);
    engine_mates_on(6, " --policy krk-random-5x5-s3", db, "learned");
}

TEST_CASE("play --size 10: hint, a refused move, a judged one, explain, undo, new, the board",
          "[cli]") {
    rookie::testing::TempDir dir;
    const std::string db = " --db '" + (dir / "r.db").string() + "'";
    const std::string fen = "10/10/10/10/4k5/10/10/10/1K8/R9 w - - 0 1";
    const std::string best = probe(fen, 10, db);  // "mate in N (m1 m2 ...)"
    const auto open = best.find('(');
    const std::string moves = best.substr(open + 1, best.size() - open - 2);
    const std::string first = moves.substr(0, moves.find(' '));
    // No --size: the FEN's ten ranks give the board.
    const auto r = run_command(rookie_binary() + " play --ascii --fen '" + fen + "'" + db,
                               "hint\nKz11\nRa11\n" + first + "\nundo\nexplain\nfen\nnew\nquit\n");
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("white> DTM-optimal: " + moves + "\n"));
    REQUIRE_THAT(r.out, Catch::Contains("white> move 'Kz11' is neither coordinates"));
    REQUIRE_THAT(r.out, Catch::Contains("white> move 'Ra11' is neither coordinates"));
    REQUIRE_THAT(r.out, Catch::Contains(first + " is optimal\n"));
    REQUIRE_THAT(r.out, Catch::Contains("rookie plays K"));
    REQUIRE_THAT(r.out, Catch::Contains("white> r-state: "));
    REQUIRE_THAT(r.out, Catch::Contains("the hand-made strategy plays "));
    REQUIRE_THAT(r.out, Catch::Contains("white> " + fen + "\n"));  // undo went back to the start
    REQUIRE_THAT(r.out, Catch::Contains("white to move; " + best.substr(0, open - 1)));
    // Ten ranks, the numbers right-aligned, ten files.
    REQUIRE_THAT(r.out, Catch::Contains("\n10  . . . . . . . . . .\n 9  . . . . . . . . . .\n"));
    REQUIRE_THAT(r.out, Catch::Contains("\n 1  R . . . . . . . . .\n    a b c d e f g h i j\n"));
}

TEST_CASE("play help gives its move formats with a legal move of the board on the board", "[cli]") {
    rookie::testing::TempDir dir;
    const std::string db = " --db '" + (dir / "r.db").string() + "'";
    // On 4x4 there is no e1: the example is the position's first legal move, Ka1 here.
    const auto r = run_command(rookie_binary() + " play --ascii --fen 'k3/4/1K2/3R w - - 0 1'" + db,
                               "help\nquit\n");
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("moves in SAN (Ka1) or UCI (b2a1); commands: new"));
}

TEST_CASE("play --size: bad sizes, FENs of another board and misplaced shields refused", "[cli]") {
    rookie::testing::TempDir dir;
    const std::string db = " --db '" + (dir / "r.db").string() + "'";
    for (const auto& [args, exit, message] : std::vector<std::tuple<std::string, int, std::string>>{
             {"--size 2", 2, "--size: Value 2 not in range 3 to 16"},
             {"--size 17", 2, "--size: Value 17 not in range 3 to 16"},
             {"--size 8 --fen '10/10/10/10/4k5/10/10/10/1K8/R9 w - - 0 1'", 3,
              "rookie play: bad FEN: placement: 10 ranks; expected 8 (--size 8)\n"},
             {"--size 12 --fen 'k7/8/1K6/8/8/8/8/7R w - - 0 1'", 3,
              "rookie play: bad FEN: placement: 8 ranks; expected 12 (--size 12)\n"},
             {"--fen '5/5/2k2/5/K4 w - - 0 1'", 3,
              "rookie play: bad FEN: the console plays K+R vs K with white owning the rook\n"},
             {"--size 6 --strategy manual --shield none", 2, "applies to --strategy learned"}}) {
        INFO(args);
        const auto r = run_command(rookie_binary() + " play " + args + db, "quit\n");
        REQUIRE(r.exit_code == exit);
        REQUIRE(one_line(r.err));
        REQUIRE_THAT(r.err, Catch::Contains(message));
        REQUIRE(r.out.empty());
    }
}

TEST_CASE("eval writes the protocol's games as PGN that replays", "[cli]") {
    rookie::testing::TempDir dir;
    const auto file = dir / "games.pgn";
    const auto r = run_command(rookie_binary() +
                               " eval --strategy manual --positions 3 --repeat 1 --quiet --pgn '" +
                               file.string() + "'");
    REQUIRE(r.exit_code == 0);
    const std::string text = rookie::testing::read_file(file);
    REQUIRE_THAT(text, Catch::Contains("[White \"rookie manual\"]"));
    // Three games, each read back by the SAN parser.
    std::size_t games = 0;
    for (std::size_t at = text.find("[Event"); at != std::string::npos;
         at = text.find("[Event", at + 1)) {
        const std::size_t end = text.find("[Event", at + 1);
        REQUIRE(rookie::parse_pgn(
                    text.substr(at, end == std::string::npos ? std::string::npos : end - at))
                    .ok());
        ++games;
    }
    REQUIRE(games == 3);
}

TEST_CASE("eval --size N plays the protocol on n x n and its PGN replays on that board", "[cli]") {
    rookie::testing::TempDir dir;
    const auto file = dir / "games.pgn";
    const std::string db = " --db '" + (dir / "r.db").string() + "'";
    auto r = run_command(rookie_binary() +
                         " eval --size 5 --strategy random --positions 4 --repeat 2 --seed 3 "
                         "--quiet --pgn '" +
                         file.string() + "'" + db);
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::StartsWith("on the 5x5 board: strategy random against the random "
                                          "defender, 4 starts x 2 (seed 3)\n"));
    REQUIRE_THAT(r.out, Catch::Contains("  games              8\n"));
    const std::string text = rookie::testing::read_file(file);
    // Eight games, each read back on the 5x5 board (its moves replayed and checked for
    // legality), the result tag saying how it ended.
    std::size_t games = 0;
    for (std::size_t at = text.find("[Event"); at != std::string::npos;
         at = text.find("[Event", at + 1)) {
        const std::size_t end = text.find("[Event", at + 1);
        const auto game = rookie::parse_sized_pgn(
            text.substr(at, end == std::string::npos ? std::string::npos : end - at));
        REQUIRE(game.ok());
        REQUIRE(int(game->start.size) == 5);
        auto p = game->start;
        for (const auto m : game->moves) p = rookie::make_move(p, m);
        REQUIRE(game->result == (rookie::sized::is_checkmate(p) ? "1-0" : "1/2-1/2"));
        ++games;
    }
    REQUIRE(games == 8);
    REQUIRE_THAT(text, Catch::Contains("[Variant \"5x5+0_fairy\"]"));

    // The tablebase against the best defence mates in every game; the JSON names the board.
    r = run_command(rookie_binary() +
                    " eval --size 6 --strategy tablebase --defender optimal --positions 50 "
                    "--json --quiet" +
                    db);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    REQUIRE(j.at("mode") == "protocol");
    REQUIRE(j.at("size") == 6);
    REQUIRE(j.at("games") == 150);
    REQUIRE(j.at("mates") == 150);
    REQUIRE(j.at("max_white_moves").get<int>() <= 12);  // 6x6's longest mate (A225552)

    for (const char* bad : {" eval --size 6 --positions 10 --exact", " eval --size 6 --positions 0",
                            " eval --size 6 --positions 10 --strategy manual --shield none"}) {
        INFO(bad);
        r = run_command(rookie_binary() + bad + db);
        REQUIRE(r.exit_code == 2);
        REQUIRE(one_line(r.err));
        REQUIRE(r.out.empty());
    }
}

TEST_CASE("policies --json stays valid JSON and UTF-8 for hostile names and bytes", "[cli]") {
    rookie::testing::TempDir dir;
    const auto dbp = dir / "h.db";
    const std::string db = " --db '" + dbp.string() + "'";
    auto r = run_command(rookie_binary() + " train --domain grid --episodes 2 --quiet --name " +
                         "'q\"uote\\back' " + db);
    REQUIRE(r.exit_code == 0);
    // Bytes that are not UTF-8 and control characters, in every text column the output shows.
    r = run_command("sqlite3 '" + dbp.string() +
                    "' \"UPDATE policy SET name = name || X'FF0A01', experiment = X'C3', "
                    "rspace_hash = X'E2809F80', domain = 'gr' || X'FE' || 'id', "
                    "updated_at = X'1B5B'\"");
    REQUIRE(r.exit_code == 0);
    r = run_command(rookie_binary() + " policies --json" + db);
    REQUIRE(r.exit_code == 0);
    nlohmann::json j;
    REQUIRE_NOTHROW(j = nlohmann::json::parse(r.out));  // throws on invalid UTF-8
    REQUIRE(j.size() == 1);
    REQUIRE(j[0].at("name") == "q\"uote\\back\xEF\xBF\xBD\n\x01");
    REQUIRE(j[0].at("experiment") == "\xEF\xBF\xBD");
    REQUIRE(j[0].at("domain") == "gr\xEF\xBF\xBDid");
    REQUIRE(j[0].at("current_rspace") == false);
    // The text listing goes on too.
    REQUIRE(run_command(rookie_binary() + " policies" + db).exit_code == 0);
}

TEST_CASE("probe --json stays valid JSON and UTF-8 for bytes that are not UTF-8", "[cli]") {
    const std::string lines[] = {"8/8/8/4k3/8/8/8/R3K3 w - - 0 1\xFF", "\xE9t\xC3\xA9\x01\x1B[2J",
                                 "\"\\", "8/8/8/4k3/8/8/8/R3K3 w - - 0 1"};
    std::string input;
    for (const auto& l : lines) input += l + "\n";
    const auto r = run_command(rookie_binary() + " tablebase probe --json --quiet", input);
    REQUIRE(r.exit_code == 3);  // the bad lines
    std::size_t start = 0, n = 0;
    for (std::size_t end; (end = r.out.find('\n', start)) != std::string::npos; start = end + 1) {
        INFO(r.out.substr(start, end - start));
        nlohmann::json j;
        REQUIRE_NOTHROW(j = nlohmann::json::parse(r.out.substr(start, end - start)));
        REQUIRE(j.contains("fen"));
        REQUIRE(j.contains(n < 3 ? "error" : "result"));
        ++n;
    }
    REQUIRE(n == 4);
}

TEST_CASE("rspace front runs every weight from every start, and refuses bad settings", "[cli]") {
    rookie::testing::TempDir dir;
    const std::string db = " --db '" + (dir / "f.db").string() + "'";
    const std::string plot = (dir / "front.svg").string();
    auto r = run_command(rookie_binary() +
                         " rspace front --size 4 --weights 1,0 --random-starts 1 "
                         "--max-iterations 4 --json --plot '" +
                         plot + "'" + db);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j.at("size") == 4);
    REQUIRE(j.at("starts").size() == 2);  // the hand-made one and one random
    CHECK(j.at("starts")[1].at("start") == "random seed 1");
    for (const auto& s : j.at("starts")) CHECK(s.at("runs").size() == 2);
    REQUIRE(!j.at("front").empty());
    for (const auto& p : j.at("front")) CHECK(p.at("held") == 0);
    CHECK(j.at("robust").at("held") == 0);
    CHECK(rookie::testing::read_file(plot).find("<svg") != std::string::npos);
    const std::vector<std::pair<std::string, std::string>> bad{
        {" --weights 1.5", "--weights"},
        {" --temperatures 0", "--temperatures"},
        {" --mixtures -0.1", "--mixtures"},
        {" --plot '" + (dir / "no" / "f.svg").string() + "'", "no such directory"},
        {" --learned nosuch", "no database"},
        {" --from nosuch", "no database"}};
    for (const auto& [flags, message] : bad) {
        r = run_command(rookie_binary() + " rspace front --size 4 --max-iterations 1 --quiet" +
                        flags + db);
        INFO(flags);
        CHECK(r.exit_code != 0);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK_THAT(r.err, Catch::Contains(message));
    }
}
