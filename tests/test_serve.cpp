// `rookie serve` end to end: the real binary on a scratch database, asked over HTTP by
// cpp-httplib's client, its answers held against `rookie tablebase probe --json`, `rookie
// explain --json` and `rookie policies --json` for the same input; hostile requests; the
// static files' guard; the command's own refusals.

#include <httplib.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <csignal>
#include <filesystem>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "base/child_process.hpp"
#include "board/fen.hpp"
#include "board/sized.hpp"
#include "board/sized_notation.hpp"
#include "serve/static_files.hpp"
#include "tests/random_positions.hpp"
#include "tests/run_command.hpp"
#include "tests/temp_dir.hpp"

using nlohmann::json;
using rookie::testing::rookie_binary;
using rookie::testing::run_command;
using rookie::testing::TempDir;

namespace {

// A `rookie serve --port 0` running on `db`, and a keep-alive client to it.
class RunningServer {
  public:
    explicit RunningServer(const std::filesystem::path& db, std::vector<std::string> extra = {})
        : child_(arguments(db, std::move(extra))) {
        const auto line = child_.read_line(std::chrono::seconds(60));
        REQUIRE(line);
        const auto colon = line->rfind(':');
        REQUIRE(line->starts_with("rookie serve: listening on http://127.0.0.1:"));
        port_ = std::stoi(line->substr(colon + 1));
        client_ = std::make_unique<httplib::Client>("127.0.0.1", port_);
        client_->set_keep_alive(true);
        client_->set_tcp_nodelay(true);
        client_->set_read_timeout(120);
    }

    [[nodiscard]] int port() const { return port_; }

    /// GET `path`: its status and body (the request must get an answer).
    std::pair<int, std::string> get(const std::string& path) {
        const auto res = client_->Get(path.c_str());
        REQUIRE(res);
        return {res->status, res->body};
    }
    json get_json(const std::string& path) {
        const auto [status, body] = get(path);
        INFO(path << " -> " << body);
        REQUIRE(status == 200);
        return json::parse(body);
    }
    [[nodiscard]] httplib::Client& client() { return *client_; }
    [[nodiscard]] bool running() { return child_.running(); }
    rookie::ExitStatus stop(int signal) { return child_.stop(signal); }

  private:
    static std::vector<std::string> arguments(const std::filesystem::path& db,
                                              std::vector<std::string> extra) {
        std::vector<std::string> argv{ROOKIE_BINARY_PATH, "serve",  "--port", "0", "--db",
                                      db.string(),        "--quiet"};
        argv.insert(argv.end(), extra.begin(), extra.end());
        return argv;
    }

    rookie::ChildProcess child_;
    int port_ = 0;
    std::unique_ptr<httplib::Client> client_;
};

std::string db_flag(const std::filesystem::path& db) {
    return " --db '" + db.string() + "'";
}

// A scratch database with the 8x8 table (and the n x n ones asked for).
void build_tables(const std::filesystem::path& db, const std::vector<int>& sizes) {
    REQUIRE(run_command(rookie_binary() + " tablebase build" + db_flag(db)).exit_code == 0);
    for (int n : sizes)
        REQUIRE(run_command(rookie_binary() + " tablebase build --size " + std::to_string(n) +
                            db_flag(db))
                    .exit_code == 0);
}

// A FEN as a query value: its spaces as Lichess's underscores, or escaped.
std::string query_fen(const std::string& fen, bool underscores) {
    std::string out;
    for (char c : fen) out += c != ' ' ? std::string(1, c) : underscores ? "_" : "%20";
    return out;
}

// The moves tied first in a Lichess answer (best first): the table's best moves.
std::set<std::string> best_of(const json& answer) {
    std::set<std::string> out;
    const json& moves = answer["moves"];
    for (const auto& m : moves)
        if (m["category"] == moves[0]["category"] && m["dtm"] == moves[0]["dtm"])
            out.insert(m["uci"].get<std::string>());
    return out;
}

// `probe --json`'s value (the rook side's result, its moves to mate) in Lichess's terms for
// the side to move: category and signed plies.
std::pair<std::string, json> lichess_value(const json& probe, char rook_side) {
    const std::string result = probe["result"];
    if (result == "mated") return {"loss", 0};
    if (result == "draw") return {"draw", nullptr};
    const int d = probe["dtm"];
    return probe["stm"] == std::string(1, rook_side)
               ? std::pair<std::string, json>{"win", 2 * d - 1}
               : std::pair<std::string, json>{"loss", -2 * d};
}

// Every FEN asked of the server and of `tablebase probe --json` (one run, FENs on stdin):
// the same value and the same best moves.
void require_same_answers(RunningServer& server, const std::filesystem::path& db,
                          const std::vector<std::string>& fens, int size) {
    std::string input;
    for (const auto& f : fens) input += f + "\n";
    const std::string size_flag = size == 8 ? "" : " --size " + std::to_string(size);
    const auto probe = run_command(
        rookie_binary() + " tablebase probe --json --quiet" + size_flag + db_flag(db), input);
    REQUIRE(probe.exit_code == 0);
    std::istringstream lines(probe.out);
    std::string line;
    for (std::size_t i = 0; i < fens.size(); ++i) {
        REQUIRE(std::getline(lines, line));
        const json expected = json::parse(line);
        const std::string fen = fens[i];
        const char rook_side =
            fen.substr(0, fen.find(' ')).find('r') != std::string::npos ? 'b' : 'w';
        std::string path = "/standard?fen=" + query_fen(fen, i % 2 == 0);
        if (size != 8) path += "&size=" + std::to_string(size);
        const json got = server.get_json(path);
        INFO(fen << "\n" << got.dump() << "\n" << line);
        const auto [category, dtm] = lichess_value(expected, rook_side);
        REQUIRE(got["category"] == category);
        REQUIRE(got["dtm"] == dtm);
        REQUIRE(got["checkmate"] == (expected["result"] == "mated"));
        const auto best = expected["best"].get<std::vector<std::string>>();
        REQUIRE(best_of(got) == std::set<std::string>(best.begin(), best.end()));
    }
}

bool one_line_error(const std::string& body) {
    if (body.find('\n') != std::string::npos) return false;
    const json j = json::parse(body, nullptr, false);
    return j.is_object() && j.size() == 1 && j.contains("error") && j["error"].is_string() &&
           !j["error"].get<std::string>().empty();
}

}  // namespace

TEST_CASE("serve answers 1000 8x8 and 200 12x12 probes as tablebase probe --json does", "[serve]") {
    TempDir dir;
    const auto db = dir / "scratch.db";
    build_tables(db, {12});
    RunningServer server(db);

    std::vector<std::string> fens;
    const auto positions = rookie::testing::random_positions(30, 1000);
    for (std::size_t i = 0; i < positions.size(); ++i)
        fens.push_back(rookie::to_fen(positions[i], i % 4 >= 2));  // half with the black rook
    require_same_answers(server, db, fens, 8);

    std::mt19937_64 rng(12);
    fens.clear();
    for (int i = 0; i < 200; ++i)
        fens.push_back(rookie::sized::to_fen(rookie::sized::random_position(
            rng, 12, i % 2 ? rookie::Color::Black : rookie::Color::White)));
    require_same_answers(server, db, fens, 12);
}

TEST_CASE("serve refuses hostile requests with one-line JSON 4xx and leaves the database as it was",
          "[serve]") {
    TempDir dir;
    const auto db = dir / "scratch.db";
    build_tables(db, {});
    const std::string before = rookie::testing::read_file(db);
    RunningServer server(db);
    const std::string good = "8/8/8/8/8/2k5/1R6/K7_w_-_-_0_1";
    const std::vector<std::pair<std::string, int>> hostile = {
        {"/standard", 400},
        {"/standard?fen=", 400},
        {"/standard?fen=nonsense", 400},
        {"/standard?fen=8/8/8/8/8/8/8/8_w_-_-_0_1", 400},       // no kings
        {"/standard?fen=8/8/8/8/8/8/8/Kk5R_w_-_-_0_1", 400},    // kings side by side
        {"/standard?fen=8/8/8/8/8/2k5/1R6/K7_z_-_-_0_1", 400},  // a bad side to move
        {"/standard?fen=%ff%fe%00_w_-_-_0_1", 400},             // bytes that are not a FEN
        {"/standard?fen=" + good + "&size=abc", 400},
        {"/standard?fen=" + good + "&size=2", 400},
        {"/standard?fen=" + good + "&size=17", 400},
        {"/standard?fen=" + good + "&size=12", 400},  // an 8x8 FEN on 12x12
        {"/api/move?fen=" + good + "&strategy=bogus", 400},
        {"/api/move?fen=" + good + "&strategy=learned", 400},  // no policy stored
        {"/api/move?fen=" + good + "&strategy=learned&policy=nobody", 400},
        {"/api/move?fen=8/8/8/8/8/2k5/1R6/K7_b_-_-_0_1&strategy=manual", 400},
        {"/api/move?fen=k6R/8/1K6/8/8/8/8/8_b_-_-_0_1", 400},      // checkmated: no move
        {"/api/explain?fen=8/8/8/8/8/2k5/1R6/K7_b_-_-_0_1", 400},  // the rook's side not to move
        {"/api/nothing", 404},
        {"/nothing.html", 404},
        {"/../CMakeLists.txt", 403},
        {"/%2e%2e/%2e%2e/etc/passwd", 403},
        {"/static/..%2f..%2fCMakeLists.txt", 403},
        {"/" + std::string(9000, 'a'), 414},  // over 8 KB
    };
    for (const auto& [path, status] : hostile) {
        const auto [got, body] = server.get(path);
        INFO(path.substr(0, 80) << " -> " << got << " " << body);
        REQUIRE(got == status);
        REQUIRE(one_line_error(body));
    }
    const auto post = server.client().Post("/standard", "fen=x", "text/plain");
    REQUIRE(post);
    REQUIRE(post->status == 405);
    REQUIRE(one_line_error(post->body));
    // The server still answers, stops cleanly on SIGTERM, and wrote nothing.
    REQUIRE(server.get_json("/health")["status"] == "ok");
    REQUIRE(server.get("/standard?fen=" + good).second.find("\"category\":\"win\"") !=
            std::string::npos);
    REQUIRE(server.stop(SIGTERM).code == 0);
    REQUIRE(rookie::testing::read_file(db) == before);
}

TEST_CASE("serve's static files stay inside their directory", "[serve]") {
    TempDir dir;
    const auto root = dir / "static";
    std::filesystem::create_directories(root / "css");
    rookie::testing::write_file(root / "index.html", "<p>page</p>");
    rookie::testing::write_file(root / "css" / "page.css", "p {}");
    rookie::testing::write_file(dir / "secret.txt", "secret");
    std::filesystem::create_symlink(dir / "secret.txt", root / "leak.txt");
    const auto file = [&](const std::string& path) {
        return rookie::serve::static_file(root, path);
    };
    const auto status = [&](const std::string& path) {
        const auto f = file(path);
        return std::holds_alternative<rookie::serve::Reply>(f)
                   ? std::get<rookie::serve::Reply>(f).status
                   : 200;
    };
    REQUIRE(std::get<rookie::serve::StaticFile>(file("/")).body == "<p>page</p>");
    REQUIRE(std::get<rookie::serve::StaticFile>(file("/")).content_type.starts_with("text/html"));
    REQUIRE(std::get<rookie::serve::StaticFile>(file("/css/page.css"))
                .content_type.starts_with("text/css"));
    for (const char* outside :
         {"/..", "/../secret.txt", "/css/../index.html", "/./index.html", "//index.html",
          "/leak.txt", "/css\\..\\index.html", "index.html", "/a b", "/%2e%2e"})
        CHECK(status(outside) == 403);
    CHECK(status("/nothing.html") == 404);
    CHECK(status("/css") == 404);  // a directory without an index.html
    // The repository's own directory has its page.
    REQUIRE(std::holds_alternative<rookie::serve::StaticFile>(
        rookie::serve::static_file(rookie::serve::default_static_dir(), "/")));
}

TEST_CASE("serve refuses a missing or bad database and a busy port in one line", "[serve]") {
    TempDir dir;
    auto r = run_command(rookie_binary() + " serve --port 0" + db_flag(dir / "missing.db"));
    CHECK(r.exit_code == 3);
    CHECK(r.err.find("no database") != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    rookie::testing::write_file(dir / "bad.db", "not a database at all");
    r = run_command(rookie_binary() + " serve --port 0" + db_flag(dir / "bad.db"));
    CHECK(r.exit_code == 3);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(rookie::testing::read_file(dir / "bad.db") == "not a database at all");

    const auto db = dir / "scratch.db";
    build_tables(db, {});
    RunningServer first(db);
    r = run_command(rookie_binary() + " serve --quiet --port " + std::to_string(first.port()) +
                    db_flag(db));
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("cannot listen on 127.0.0.1:" + std::to_string(first.port())) !=
          std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(first.running());
}

TEST_CASE("serve's explain, policies and engine moves agree with the commands and the table",
          "[serve]") {
    TempDir dir;
    const auto db = dir / "scratch.db";
    build_tables(db, {});
    REQUIRE(run_command(rookie_binary() + " train --episodes 300 --seed 5 --name p1 --quiet" +
                        db_flag(db))
                .exit_code == 0);
    RunningServer server(db);

    const json policies =
        json::parse(run_command(rookie_binary() + " policies --json" + db_flag(db)).out);
    const json served = server.get_json("/api/policies")["policies"];
    REQUIRE(served.size() == policies.size());
    REQUIRE(served[0]["name"] == "p1");
    REQUIRE(served[0]["served"] == true);

    // On n x n the budget shield is not served (its tables would take minutes): a 400, said.
    const auto [status, body] =
        server.get("/api/move?size=6&shield=budget&fen=6/6/2k3/6/6/K4R_w_-_-_0_1");
    REQUIRE(status == 400);
    REQUIRE_THAT(body, Catch::Contains("served on 8x8 only"));

    const auto positions = rookie::testing::random_positions(7, 40);
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const std::string fen = rookie::to_fen(positions[i], i % 4 >= 2);
        const std::string q = query_fen(fen, true);
        const json lichess = server.get_json("/standard?fen=" + q);
        if (lichess["moves"].empty()) continue;
        INFO(fen);
        const bool rook_to_move = positions[i].side_to_move == rookie::Color::White;
        // The tablebase strategy plays a best move, for either side.
        const json reply = server.get_json("/api/move?strategy=tablebase&fen=" + q);
        REQUIRE(best_of(lichess).count(reply["uci"].get<std::string>()) == 1);
        if (!rook_to_move) continue;
        // The default strategy is the stored policy, under the progress shield, with its why.
        const json learned = server.get_json("/api/move?fen=" + q);
        REQUIRE(learned["strategy"] == "learned");
        REQUIRE(learned["policy"] == "p1");
        REQUIRE(learned["shield"] == "progress");
        REQUIRE(!learned["why"].get<std::string>().empty());
        // Explain is `rookie explain --json`'s object with each policy's choice beside it.
        json explained = server.get_json("/api/explain?fen=" + q);
        const auto cli =
            run_command(rookie_binary() + " explain --json --quiet '" + fen + "'" + db_flag(db));
        REQUIRE(cli.exit_code == 0);
        REQUIRE(explained["policies"].size() == 1);
        REQUIRE(explained["policies"][0]["policy"] == "p1");
        explained.erase("policies");
        REQUIRE(explained == json::parse(cli.out));
    }
}
