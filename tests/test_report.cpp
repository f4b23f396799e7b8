// rookie report on a small database: the files it writes, their form, and its numbers against
// rookie eval's for the same policies.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "store/baseline_table.hpp"
#include "store/rookie_db.hpp"
#include "tests/run_command.hpp"
#include "tests/sanitized.hpp"
#include "tests/temp_dir.hpp"
#include "tests/xml_check.hpp"

using rookie::testing::read_file;
using rookie::testing::rookie_binary;
using rookie::testing::run_command;
using rookie::testing::xml_problem;

namespace {

// The value of "key":<number> in a JSON line. (No std::regex: GCC 12 warns inside it under
// the sanitizers.)
double json_number(const std::string& json, const std::string& key) {
    const std::string needle = "\"" + key + "\":";
    const auto at = json.find(needle);
    REQUIRE(at != std::string::npos);
    return std::strtod(json.c_str() + at + needle.size(), nullptr);
}

// The targets of the Markdown links and images: every "](target)".
std::vector<std::string> link_targets(const std::string& md) {
    std::vector<std::string> out;
    for (auto at = md.find("]("); at != std::string::npos; at = md.find("](", at + 2)) {
        const auto end = md.find(')', at + 2);
        if (end == std::string::npos) break;
        out.push_back(md.substr(at + 2, end - at - 2));
    }
    return out;
}

// The CSV row that starts with `first` (a quoted name), split into its cells (RFC 4180:
// commas inside quotes belong to the cell, a doubled quote inside quotes is one quote).
std::vector<std::string> csv_row(const std::string& csv, const std::string& first) {
    std::istringstream in(csv);
    for (std::string line; std::getline(in, line);) {
        if (!line.starts_with(first)) continue;
        std::vector<std::string> cells(1);
        bool quoted = false;
        for (std::size_t i = 0; i < line.size(); ++i) {
            const char c = line[i];
            if (c == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"')
                cells.back() += line[++i];
            else if (c == '"')
                quoted = !quoted;
            else if (c == ',' && !quoted)
                cells.emplace_back();
            else
                cells.back() += c;
        }
        return cells;
    }
    FAIL("no row " << first);
    return {};
}

}  // namespace

TEST_CASE("report: every file exists, every SVG is well-formed, the numbers are eval's",
          "[report]") {
    const rookie::testing::TempDir dir;
    const std::string db = " --db " + (dir / "r.db").string();
    const std::string out = (dir / "report").string();
    // Under the sanitizers a curve point every 300 games, not 100: each is an exact evaluation.
    const bool fewer = rookie::testing::Sanitized;
    for (const std::string& train : std::vector<std::string>{
             std::string("train --episodes 600 --curve-every ") + (fewer ? "300" : "100") +
                 " --checkpoint-every 300 --name k",
             "train --domain grid --episodes 10 --runs 3 --name g",
             "train --domain taxi --episodes 60 --runs 2 --name t",
             "train --domain taxi --baseline flat --episodes 300 --curve-every 50 --runs 2 --name "
             "f",
             "train --domain taxi --variant augmented --episodes 60 --name a",
             // Grouped with t-1 and t-2 by its experiment column, not by its name.
             "train --domain taxi --episodes 60 --name other --experiment t",
             // Names from the database go into CSV cells and file names.
             std::string("train --episodes 300 --curve-every ") + (fewer ? "300" : "100") +
                 " --name 'q\"x, y' --experiment '../e\"x'",
             "train --size 5 --episodes 300 --checkpoint-every 300 --name small",
             // A representation learned from scratch on 5x5, which the report plays on 8x8.
             "rspace scratch --size 5 --seeds 3 --games 400 --block 100 --max-splits 5 --name "
             "sc --json",
             // A self-play pair, white as sp and the defender as sp-black.
             "selfplay --seeds 3 --games 600 --white-games 300 --block 300 --threads 1 --name sp "
             "--json"}) {
        const auto r = run_command(rookie_binary() + " " + train + " --quiet" + db);
        INFO(train << ": " << r.err);
        REQUIRE(r.exit_code == 0);
    }
    // Two seeds of one method from `rookie sweep`, each in its own database, merged in.
    const auto sweep =
        run_command(rookie_binary() +
                    " sweep --method model --seeds 1-2 --episodes 100 "
                    "--checkpoint-every 100 --curve-every 100 -j 2 --quiet --db-dir " +
                    (dir / "runs").string());
    INFO(sweep.err);
    REQUIRE(sweep.exit_code == 0);
    // A deep-RL baseline run, as python3 -m rookie.dqn stores one: it reaches 12.07 at its
    // second checkpoint (its first mates from no start), never 10.
    {
        auto writer = rookie::store::open_for_writing(dir / "r.db");
        rookie::store::save_baseline(writer, {.name = "dqn-random-s7",
                                              .method = "dqn",
                                              .defender = "random",
                                              .seed = 7,
                                              .games = 300,
                                              .seconds = 12.5,
                                              .settings = "{}",
                                              .curve = {{150, std::nan(""), 0.99, 6.0, 0, 175168},
                                                        {300, 11.5, 0.0005, 12.5, 175000, 0}}});
    }
    const auto r = run_command(rookie_binary() + " report --strategy tablebase --quiet --out " +
                               out + db + " --db-dir " + (dir / "runs").string() + " --sizes 4-5");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const std::string md = read_file(std::filesystem::path(out) / "report.md");
    REQUIRE_THAT(md, Catch::Contains("from `r.db`, `krk-model-handmade-s1.db`, "
                                     "`krk-model-handmade-s2.db`."));
    // The methods over seeds: the merged runs' checkpoints, with their bootstrap interval.
    REQUIRE_THAT(md, Catch::Contains("## KRK methods over seeds"));
    REQUIRE_THAT(md, Catch::Contains("| krk-model-handmade | model, hand-made prior | 2 |"));
    const std::string methods = read_file(std::filesystem::path(out) / "methods_over_seeds.csv");
    const auto at100 = csv_row(methods, "\"krk-model-handmade\"");  // its one checkpoint
    REQUIRE(at100.size() == 10);
    REQUIRE(at100[3] == "100");
    REQUIRE(at100[4] == "2");
    REQUIRE(std::stod(at100[6]) <= std::stod(at100[5]));  // lo <= mean <= hi
    REQUIRE(std::stod(at100[5]) <= std::stod(at100[7]));
    REQUIRE_THAT(md, Catch::Contains("## The tablebase"));
    // The representation learned from scratch, played on 8x8 as eval plays it.
    REQUIRE_THAT(md, Catch::Contains("## Learned from scratch"));
    const auto scratch =
        run_command(rookie_binary() + " eval --strategy scratch --policy sc --json --quiet" + db);
    REQUIRE(scratch.exit_code == 0);
    REQUIRE_THAT(md, Catch::Contains("| sc | 5x5 | 400 | 3 | "));
    REQUIRE_THAT(md, Catch::Contains(fmt::format(" | {:.3f} | {:.5f} | ",
                                                 json_number(scratch.out, "mean_white_moves"),
                                                 json_number(scratch.out, "draw_probability"))));
    REQUIRE_THAT(md, Catch::Contains("differ from the reference in 0 of 34 bins"));

    // The self-play pair: white bare as eval plays it, and what its defender holds as eval
    // --defender policy:sp-black says.
    REQUIRE_THAT(md, Catch::Contains("## Self-play"));
    const auto white = run_command(rookie_binary() +
                                   " eval --strategy learned --policy sp --shield none --json "
                                   "--quiet --defender policy:sp-black" +
                                   db);
    INFO(white.err);
    REQUIRE(white.exit_code == 0);
    const long held = long(json_number(white.out, "holds"));  // fixed_defender's, the one key
    const auto bare = run_command(
        rookie_binary() + " eval --strategy learned --policy sp --shield none --json --quiet" + db);
    REQUIRE(bare.exit_code == 0);
    REQUIRE_THAT(md,
                 Catch::Contains(fmt::format("| sp-black | relations | 600 | 3 | sp | {:.3f} | ",
                                             json_number(bare.out, "mean_white_moves"))));
    std::string held_text = std::to_string(held);  // grouped by thousands, as the report writes
    for (int at = int(held_text.size()) - 3; at > 0; at -= 3)
        held_text.insert(std::size_t(at), ",");
    REQUIRE_THAT(md, Catch::Contains(" | " + held_text + " |\n"));

    // The deep-RL baseline beside the rQ-learning runs on 8x8 against the random king.
    REQUIRE_THAT(md, Catch::Contains("## Deep-RL baseline"));
    REQUIRE_THAT(md, Catch::Contains("| dqn | 1 | 300 (1 of 1 runs) | not reached (0 of 1 runs) | "
                                     "not reached (0 of 1 runs) | not reached (0 of 1 runs) | "
                                     "175000 | 11.500 | 0.0005 | 12.5 |"));
    REQUIRE_THAT(md, Catch::Contains("| rQ-learning k (model) | 1 |"));
    const std::string baselines = read_file(std::filesystem::path(out) / "baselines.csv");
    REQUIRE(csv_row(baselines, "\"dqn\"").size() == 6);
    REQUIRE_THAT(baselines,
                 Catch::Contains("\"dqn\",\"dqn-random-s7\",300,11.500000,0.000500,175000"));

    // The board sizes: the 5x5 policy on 4x4 and 5x5, the hand-made strategy as eval gives it.
    REQUIRE_THAT(md, Catch::Contains("## KRK board sizes"));
    REQUIRE_THAT(md, Catch::Contains("- `small`: learned on 5x5 in 300 games"));
    const std::string sizes = read_file(std::filesystem::path(out) / "board_sizes.csv");
    const auto on_four = csv_row(sizes, "4");
    REQUIRE(on_four.size() == 13);
    REQUIRE(on_four[1] == "1312");
    const auto manual4 =
        run_command(rookie_binary() + " eval --size 4 --strategy manual --json --quiet" + db);
    REQUIRE(std::abs(json_number(manual4.out, "mean_white_moves") - std::stod(on_four[4])) < 1e-6);
    REQUIRE(on_four[6] == "0");  // the hand-made strategy mates from every start on 4x4
    REQUIRE(csv_row(sizes, "5").size() == 13);

    // Every file the Markdown links exists; every SVG parses.
    int links = 0;
    for (const std::string& target : link_targets(md)) {
        const auto file = std::filesystem::path(out) / target;
        CAPTURE(file);
        REQUIRE(std::filesystem::exists(file));
        if (file.extension() == ".svg") REQUIRE(xml_problem(read_file(file)).empty());
        ++links;
    }
    REQUIRE(links >= 15);
    for (const char* svg :
         {"tablebase_histogram.svg", "by_dtm.svg", "learning_k.svg", "grid_steps.svg",
          "grid_paths.svg", "taxi_learning.svg", "taxi_learning_start.svg", "taxi_transfer.svg",
          "methods_over_seeds.svg", "board_sizes.svg", "baselines.svg", "baselines_draws.svg"})
        REQUIRE(std::filesystem::exists(std::filesystem::path(out) / svg));

    // Runs are grouped by their experiment; a name from the database makes a safe file name
    // and quoted CSV cells.
    REQUIRE_THAT(md, Catch::Contains("| rQ-learning | 3 |"));
    REQUIRE_THAT(md, Catch::Contains("](learning_.._e_x.svg)"));
    const std::string curves = read_file(std::filesystem::path(out) / "learning_curves.csv");
    const auto curve = csv_row(curves, "\"../e\"\"x\"");
    REQUIRE(curve.size() == 5);
    REQUIRE(curve[0] == "../e\"x");
    REQUIRE(curve[1] == "q\"x, y");

    // The strategy table's figures are rookie eval's (under the sanitizers, k's rows only: the
    // other evaluations take the same code paths).
    const std::string csv = read_file(std::filesystem::path(out) / "strategies.csv");
    for (const auto& [row, args] : std::vector<std::pair<std::string, std::string>>{
             {"\"learned: k\"", "--strategy learned --policy k --shield none"},
             {"\"learned: k (shield)\"", "--strategy learned --policy k"},
             {"\"manual\"", "--strategy manual"},
             {"\"learned: q\"\"x, y\"", "--strategy learned --policy 'q\"x, y' --shield none"},
             {"\"tablebase\"", "--strategy tablebase"}}) {
        const auto cells = csv_row(csv, row);
        CAPTURE(row);
        REQUIRE(cells.size() == 10);
        if (fewer && !row.starts_with("\"learned: k")) continue;
        const auto e = run_command(rookie_binary() + " eval --json --quiet " + args + db);
        REQUIRE(e.exit_code == 0);
        CAPTURE(e.out);
        REQUIRE(std::stod(cells[2]) == Approx(json_number(e.out, "mean_white_moves")).margin(1e-6));
        REQUIRE(std::stod(cells[3]) == Approx(json_number(e.out, "draw_probability")).margin(1e-6));
        // Against the optimal defender: the looping starts, and the mean over the others.
        const auto o =
            run_command(rookie_binary() + " eval --json --quiet --defender optimal " + args + db);
        REQUIRE(o.exit_code == 0);
        CAPTURE(o.out);
        REQUIRE(std::stod(cells[6]) == json_number(o.out, "forced_draw_starts"));
        if (!cells[4].empty())
            REQUIRE(std::stod(cells[4]) ==
                    Approx(json_number(o.out, "mean_white_moves")).margin(1e-6));
        if (row == "\"learned: k (shield)\"") REQUIRE(cells[6] == "0");
    }
    // The grid's figure on 25 x 20 and the taxi's transfer are eval --domain's.
    auto four = [](double v) {
        return std::to_string(int(std::lround(v * 1e4)) / 10000) + "." + [&] {
            auto f = std::to_string(int(std::lround(v * 1e4)) % 10000);
            return std::string(4 - f.size(), '0') + f;
        }();
    };
    auto e =
        run_command(rookie_binary() + " eval --domain grid --policy g-1 --size 25x20 --json" + db);
    REQUIRE(e.exit_code == 0);
    REQUIRE_THAT(md, Catch::Contains("**" + four(json_number(e.out, "mean_steps")) + "** steps"));
    e = run_command(rookie_binary() + " eval --domain taxi --policy a --variant modified --json" +
                    db);
    REQUIRE(e.exit_code == 0);
    REQUIRE_THAT(md, Catch::Contains("mean " + four(json_number(e.out, "mean_steps")) + " steps"));
}

TEST_CASE("report refuses what it cannot do with one line", "[report]") {
    const rookie::testing::TempDir dir;
    const std::string db = " --db " + (dir / "r.db").string();
    auto r = run_command(rookie_binary() + " report --policy missing --out " +
                         (dir / "out").string() + db);
    REQUIRE(r.exit_code == 3);
    REQUIRE_THAT(r.err, Catch::Contains("no KRK policy 'missing'"));
    // The output directory cannot be a file.
    {
        std::ofstream f(dir / "file");
        f << "keep";
    }
    r = run_command(rookie_binary() + " report --out " + (dir / "file").string() + db);
    REQUIRE(r.exit_code == 3);
    REQUIRE_THAT(r.err, Catch::Contains("cannot create the directory"));
    for (const char* bad : {"2-5", "5-4", "4,x", "17", ""}) {
        r = run_command(rookie_binary() + " report --sizes '" + bad + "' --out " +
                        (dir / "out").string() + db);
        INFO(bad);
        REQUIRE(r.exit_code == 2);
        REQUIRE_THAT(r.err, Catch::Contains("expected A-B or A,B,C with sizes from 3 to 16"));
    }
    REQUIRE(read_file(dir / "file") == "keep");
    // Merging: a directory without databases, a --db that is not there, one name in two.
    std::filesystem::create_directory(dir / "empty");
    r = run_command(rookie_binary() + " report --out " + (dir / "out").string() + " --db-dir " +
                    (dir / "empty").string());
    REQUIRE(r.exit_code == 3);
    REQUIRE_THAT(r.err, Catch::Contains("no .db files in"));
    for (const char* file : {"a.db", "b.db"}) {
        const auto t = run_command(rookie_binary() +
                                   " train --domain grid --episodes 5 --name same --quiet --db " +
                                   (dir / file).string());
        REQUIRE(t.exit_code == 0);
    }
    r = run_command(rookie_binary() + " report --out " + (dir / "out").string() + " --db " +
                    (dir / "a.db").string() + " --db " + (dir / "nowhere.db").string());
    REQUIRE(r.exit_code == 3);
    REQUIRE_THAT(r.err, Catch::Contains("no database '" + (dir / "nowhere.db").string()));
    r = run_command(rookie_binary() + " report --out " + (dir / "out").string() + " --db " +
                    (dir / "a.db").string() + " --db " + (dir / "b.db").string());
    REQUIRE(r.exit_code == 3);
    REQUIRE_THAT(r.err, Catch::Contains("policy 'same' is in both"));
    REQUIRE(!std::filesystem::exists(dir / "out" / "report.md"));
}
