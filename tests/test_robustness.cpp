// Hardening, end to end through the real binary (docs/robustness.md): input at the limits,
// damaged and unwritable database files, kill -9 in the middle of writes, and readers beside a
// writer.

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <thread>
#include <tuple>
#include <vector>

#include "base/child_process.hpp"
#include "store/policy_table.hpp"
#include "store/rookie_db.hpp"
#include "store/tablebase_table.hpp"
#include "tablebase/retrograde.hpp"
#include "tests/run_command.hpp"
#include "tests/skip.hpp"
#include "tests/temp_dir.hpp"

using namespace std::chrono_literals;
using rookie::ChildOptions;
using rookie::ChildProcess;
using rookie::testing::read_file;
using rookie::testing::rookie_binary;
using rookie::testing::run_command;
using rookie::testing::skip_test;
using rookie::testing::TempDir;
using rookie::testing::write_file;
namespace fs = std::filesystem;
namespace store = rookie::store;

namespace {

// A command that hangs fails with exit 124 instead of hanging the suite.
const std::string Rookie = "timeout 300 " + rookie_binary();

bool one_line(const std::string& s) {
    return !s.empty() && s.back() == '\n' && s.find('\n') == s.size() - 1;
}

// A refusal: exit `code` and one line on stderr that names `reason`.
void require_refused(const rookie::CommandResult& r, int code, const std::string& reason) {
    REQUIRE(r.exit_code == code);
    REQUIRE(one_line(r.err));
    REQUIRE_THAT(r.err, Catch::Contains(reason));
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

std::string quoted(const fs::path& p) {
    return "'" + p.string() + "'";
}

const rookie::Tablebase& solved() {
    static const rookie::Tablebase tb = rookie::build_tablebase();
    return tb;
}

// PRAGMA integrity_check through a read-write connection, as the next rookie writer would
// open the file: a kill in rollback-journal mode leaves a hot journal, which only a connection
// that may write can roll back (a read-only one gets SQLITE_READONLY until then).
std::string integrity(const fs::path& db) {
    store::Database d(db, store::OpenMode::ReadWrite);
    auto s = d.prepare("PRAGMA integrity_check");
    return s.step() ? s.column_text(0) : "no answer";
}

// A rookie database holding the tablebase, in rollback-journal mode: one file, no -wal.
void make_database(const fs::path& db) {
    const auto r = run_command(Rookie + " tablebase build --quiet --db " + quoted(db));
    REQUIRE(r.exit_code == 0);
    store::Database d(db, store::OpenMode::ReadWrite);
    d.exec("PRAGMA wal_checkpoint(TRUNCATE); PRAGMA journal_mode = DELETE;");
}

// A rookie process in the background, stdin from /dev/null, stdout and stderr to `log`. With
// `pause_marker`, its environment has ROOKIE_TEST_PAUSE_IN_WRITE=pause_marker: each of its write
// transactions creates that file just before COMMIT and sleeps (store/database.cpp); without,
// the variable is removed from its environment.
std::unique_ptr<ChildProcess> background(
    const std::vector<std::string>& args, const fs::path& log,
    const std::optional<fs::path>& pause_marker = std::nullopt) {
    std::vector<std::string> argv = {ROOKIE_BINARY_PATH};
    argv.insert(argv.end(), args.begin(), args.end());
    const std::string pause = pause_marker ? "ROOKIE_TEST_PAUSE_IN_WRITE=" + pause_marker->string()
                                           : std::string("ROOKIE_TEST_PAUSE_IN_WRITE");
    return std::make_unique<ChildProcess>(argv, ChildOptions{.log = log, .environment = {pause}});
}

// Whether process `pid` has the file `path` open (so it is past parsing and solving).
bool has_open(pid_t pid, const fs::path& path) {
    std::error_code ec;
    const fs::path want = fs::canonical(path, ec);
    if (ec) return false;
    for (fs::directory_iterator it(fs::path("/proc") / std::to_string(pid) / "fd", ec), end;
         !ec && it != end; it.increment(ec))
        if (fs::read_symlink(it->path(), ec) == want) return true;
    return false;
}

// The stored policy `name`, read as any reader reads it; nullopt while there is none.
std::optional<store::StoredPolicy> policy(const fs::path& db, const std::string& name) {
    try {
        auto d = store::open_for_reading(db);
        if (!d) return std::nullopt;
        return store::load_policy(*d, name, "krk");
    } catch (const store::StoreError&) {  // not created yet (an empty file being set up)
        return std::nullopt;
    }
}

// Waits (up to five minutes: tabulating is slow under the sanitizers) until the trainer has
// checkpointed `name` at `episodes` or more.
void wait_for_checkpoint(ChildProcess& trainer, const fs::path& db, const std::string& name,
                         long episodes) {
    for (int i = 0; i < 3000; ++i) {
        const auto p = policy(db, name);
        if (p && p->info.episodes >= episodes) return;
        REQUIRE(trainer.running());
        std::this_thread::sleep_for(100ms);
    }
    FAIL("no checkpoint of " << name << " at " << episodes << " episodes");
}

// A stored policy is one checkpoint: its curve has every point up to its episode count, each
// made when that many episodes were done, and its Q-values were visited.
void require_consistent(const store::StoredPolicy& p, long curve_every) {
    INFO(p.info.name << " at " << p.info.episodes << " episodes");
    REQUIRE(p.curve.size() == std::size_t(p.info.episodes / curve_every));
    for (std::size_t i = 0; i < p.curve.size(); ++i)
        REQUIRE(p.curve[i].episode == long(i + 1) * curve_every);
    REQUIRE_FALSE(p.q.empty());
    std::uint64_t visits = 0;
    for (const auto& q : p.q) visits += q.visits;
    REQUIRE(visits >= std::uint64_t(p.info.episodes));  // at least one white move a game
}

// Waits (up to five minutes, for the sanitizers) until `process`, started with `marker` as its
// pause marker, is paused inside a write transaction: the marker exists, and the database's
// write lock is held (another writer is refused at once with SQLITE_BUSY).
void wait_inside_write_transaction(ChildProcess& process, const fs::path& marker,
                                   const fs::path& db) {
    for (int i = 0; i < 30'000 && !fs::exists(marker); ++i) {
        REQUIRE(process.running());
        std::this_thread::sleep_for(10ms);
    }
    INFO("pause marker " << marker);
    REQUIRE(fs::exists(marker));
    REQUIRE(process.running());
    constexpr int SqliteBusy = 5;  // SQLITE_BUSY, the low byte of an extended result code
    store::Database other(db, store::OpenMode::ReadWrite);
    other.exec("PRAGMA busy_timeout = 0");
    int code = 0;
    try {
        other.exec("BEGIN IMMEDIATE");
        other.exec("ROLLBACK");
    } catch (const store::StoreError& e) {
        code = e.sqlite_code();
    }
    REQUIRE((code & 0xff) == SqliteBusy);
}

// Kills `process` with SIGKILL and requires that the signal, not an exit, ended it.
void kill_9(ChildProcess& process) {
    REQUIRE(process.stop(SIGKILL).signal == SIGKILL);
}

// Two reads of a stored policy are the same checkpoint: every field, Q-value and curve point.
void require_same(const store::StoredPolicy& a, const store::StoredPolicy& b) {
    REQUIRE(a.info.episodes == b.info.episodes);
    REQUIRE(a.info.updated_at == b.info.updated_at);
    REQUIRE(a.info.rng_state == b.info.rng_state);
    REQUIRE(a.q.size() == b.q.size());
    for (std::size_t i = 0; i < a.q.size(); ++i) {
        REQUIRE(a.q[i].rstate == b.q[i].rstate);
        REQUIRE(a.q[i].raction == b.q[i].raction);
        REQUIRE(a.q[i].q == b.q[i].q);
        REQUIRE(a.q[i].visits == b.q[i].visits);
    }
    REQUIRE(a.curve.size() == b.curve.size());
    for (std::size_t i = 0; i < a.curve.size(); ++i) {
        REQUIRE(a.curve[i].episode == b.curve[i].episode);
        REQUIRE(a.curve[i].mean_steps == b.curve[i].mean_steps);
        REQUIRE(a.curve[i].success_rate == b.curve[i].success_rate);
    }
}

std::string shell_quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// Random bytes without a line break, starting with a non-space: never a FEN.
std::string random_line(std::mt19937& rng) {
    std::uniform_int_distribution<int> byte(1, 255), length(1, 120);
    std::string s;
    for (int n = length(rng); int(s.size()) < n;) {
        const char c = static_cast<char>(byte(rng));
        if (c == '\n' || c == '\r' || (s.empty() && (c == ' ' || c == '\t'))) continue;
        s += c;
    }
    return s;
}

}  // namespace

TEST_CASE("uci: a 10 MB line gets an info string, and the engine goes on", "[robustness]") {
    const std::string huge(10'000'000, 'x');
    const auto r = run_command(
        Rookie + " uci", huge + "\nposition fen " + huge + "\nposition fen 8/8/8/" + huge +
                             " w - - 0 1\nisready\nposition fen 8/8/8/8/8/2k5/1R6/K7 w - - 0 1\n"
                             "go\nquit\n");
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.err.empty());
    REQUIRE(count(r.out, "info string unknown command") == 1);
    REQUIRE(count(r.out, "info string cannot play this position") == 2);
    REQUIRE_THAT(r.out, Catch::Contains("\nreadyok\n"));
    REQUIRE_THAT(r.out, Catch::Contains("score mate 16"));
    REQUIRE_THAT(r.out, Catch::EndsWith("\nbestmove a1b1\n"));
}

TEST_CASE("play: a 10 MB line gets one line saying why, and the prompt again", "[robustness]") {
    const std::string huge(10'000'000, 'x');
    const auto r = run_command(Rookie + " play --ascii --fen 'k7/8/1K6/8/8/8/8/7R w - - 0 1'",
                               huge + "\nnew " + huge + "\nRh8\nquit\n");
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("white> move 'xxx"));
    REQUIRE_THAT(r.out, Catch::Contains("white> bad FEN: "));
    REQUIRE_THAT(r.out, Catch::Contains("Rh8# is optimal"));
    REQUIRE_THAT(r.out, Catch::Contains("game over: white mates"));
}

TEST_CASE("uci: a move list of 100,000 moves is played, an illegal one in it reported",
          "[robustness]") {
    std::string shuffle, broken;
    for (int i = 0; i < 25'000; ++i) shuffle += " a1a2 e5e6 a2a1 e6e5";
    for (int i = 0; i < 12'500; ++i) broken += " a1a2 e5e6 a2a1 e6e5";
    broken += " e1e3";  // the king cannot move two squares
    for (int i = 0; i < 49'999; ++i) broken += " a1a2";
    const std::string start = "position fen 8/8/8/4k3/8/8/8/R3K3 w - - 0 1 moves";
    const auto r =
        run_command(Rookie + " uci", start + shuffle + "\ngo\n" + start + broken + "\ngo\nquit\n");
    REQUIRE(r.exit_code == 0);
    // Back where it started after 100,000 plies: the start's DTM.
    REQUIRE_THAT(r.out, Catch::StartsWith("info depth 1 score mate 14 pv "));
    REQUIRE_THAT(r.out, Catch::Contains("info string illegal move 'e1e3' in the move list"));
    REQUIRE(count(r.out, "bestmove ") == 2);
    REQUIRE_THAT(r.out, Catch::EndsWith("bestmove 0000\n"));
}

TEST_CASE("FENs of random bytes get an error each, in probe, uci and play", "[robustness]") {
    std::mt19937 rng(9);
    std::vector<std::string> lines;
    std::string input, session;
    for (int i = 0; i < 100; ++i) {
        lines.push_back(random_line(rng));
        input += lines.back() + "\n";
        session += "position fen " + lines.back() + "\ngo\n";
    }
    auto r = run_command(Rookie + " tablebase probe --quiet", input);
    REQUIRE(r.exit_code == 3);
    REQUIRE(r.out.empty());
    REQUIRE(count(r.err, "\n") == 100);
    REQUIRE(count(r.err, "rookie tablebase probe: line ") == 100);

    r = run_command(Rookie + " tablebase probe --quiet --json", input);
    REQUIRE(r.exit_code == 3);
    REQUIRE(count(r.out, "\n") == 100);
    REQUIRE(count(r.out, "\"error\":") == 100);

    r = run_command(Rookie + " uci", session);
    REQUIRE(r.exit_code == 0);
    REQUIRE(count(r.out, "bestmove 0000\n") == 100);
    REQUIRE(count(r.out, "bestmove ") == 100);

    for (std::size_t i = 0; i < 10; ++i) {
        INFO(i);
        r = run_command(Rookie + " play --fen " + shell_quoted(lines[i]), "quit\n");
        REQUIRE(r.exit_code == 3);
        REQUIRE(one_line(r.err));
        REQUIRE_THAT(r.err, Catch::StartsWith("rookie play: bad FEN: "));
    }
}

TEST_CASE("damaged database files are refused by every command: exit 3, one line, untouched",
          "[robustness]") {
    TempDir dir;
    const fs::path good = dir / "good.db";
    make_database(good);
    const std::string bytes = read_file(good);
    REQUIRE(bytes.size() > 100'000);

    struct Kind {
        std::string name, bytes, reason;
    };
    std::vector<Kind> kinds = {
        {"not SQLite", "these are my notes, not a database\n", "not a SQLite database"},
        {"truncated", bytes.substr(0, bytes.size() / 2), "is corrupt"},
        {"truncated in the header", bytes.substr(0, 60), "is corrupt"},
    };
    std::string middle = bytes;
    for (std::size_t i = bytes.size() / 2; i < bytes.size() / 2 + 16384; ++i) middle[i] = '\x5a';
    kinds.push_back({"corrupt in the middle", middle, "is corrupt"});
    for (const auto& [name, sql, reason] :
         {std::tuple<const char*, const char*, const char*>{
              "another application's", "PRAGMA application_id = 1234",
              "belongs to another application (application_id 0x000004d2"},
          {"a newer schema", "PRAGMA user_version = 99",
           "has schema version 99, newer than this rookie's"},
          {"a negative schema version", "PRAGMA user_version = -5",
           "has schema version -5, which no rookie writes"}}) {
        const fs::path p = dir / "edit.db";
        write_file(p, bytes);
        store::Database(p, store::OpenMode::ReadWrite).exec(sql);
        kinds.push_back({name, read_file(p), reason});
    }

    const std::string fen = " '8/8/8/4k3/8/8/8/R3K3 w - - 0 1'";
    const std::vector<std::pair<std::string, std::string>> commands = {
        {"tablebase build", ""},
        {"tablebase probe" + fen, ""},
        {"tablebase stats", ""},
        {"tablebase verify", ""},
        {"eval --strategy learned", ""},
        {"eval --strategy manual", ""},
        {"train --episodes 10", ""},
        {"policies", ""},
        {"explain" + fen, ""},
        {"rspace optimize --max-iterations 1", ""},
        {"play --fen 'k7/8/1K6/8/8/8/8/7R w - - 0 1'", "quit\n"},
    };
    for (const Kind& kind : kinds) {
        const fs::path db = dir / "damaged.db";
        write_file(db, kind.bytes);
        for (const auto& [command, input] : commands) {
            INFO(kind.name << ": rookie " << command);
            const auto r = run_command(Rookie + " " + command + " --db " + quoted(db), input);
            require_refused(r, 3, kind.reason);
            REQUIRE(read_file(db) == kind.bytes);
            REQUIRE_FALSE(fs::exists(dir / "damaged.db-wal"));
        }
        INFO(kind.name << ": rookie demo");
        const auto demo = run_command("ROOKIE_DB=" + quoted(db) + " " + Rookie + " demo");
        REQUIRE(demo.exit_code == 3);
        REQUIRE(one_line(demo.err));
        REQUIRE(read_file(db) == kind.bytes);
        // The UCI engine names the problem and plays from a tablebase built in memory.
        const auto uci =
            run_command(Rookie + " uci", "setoption name Database value " + db.string() +
                                             "\nposition fen 8/8/8/8/8/2k5/1R6/K7 w "
                                             "- - 0 1\ngo\nquit\n");
        REQUIRE(uci.exit_code == 0);
        REQUIRE_THAT(uci.out, Catch::Contains(kind.reason));
        REQUIRE_THAT(uci.out, Catch::Contains("using a tablebase built in memory"));
        REQUIRE_THAT(uci.out, Catch::Contains("score mate 16"));
        REQUIRE(read_file(db) == kind.bytes);
    }
}

TEST_CASE("a file whose migration fails is refused, byte for byte as it was", "[robustness]") {
    // Schema 1 with a damaged page that PRAGMA quick_check(1) does not reach (a fuzzer found
    // it): the migration fails, and must leave the file exactly as it was.
    const std::string bytes = read_file(fs::path(ROOKIE_SOURCE_DIR) / "fuzz" / "corpus" /
                                        "fuzz_database" / "malformed_v1");
    REQUIRE(bytes.size() == 6144);
    TempDir dir;
    const fs::path db = dir / "old.db";
    write_file(db, bytes);
    for (const char* command : {"tablebase build", "train --episodes 10"}) {
        INFO(command);
        const auto r = run_command(Rookie + " " + command + " --db " + quoted(db));
        require_refused(r, 3, "malformed");
        REQUIRE(read_file(db) == bytes);
    }
}

TEST_CASE("readers read the policies of an older schema without migrating the file",
          "[robustness]") {
    TempDir dir;
    const fs::path db = dir / "old.db";
    REQUIRE(run_command(Rookie +
                        " train --episodes 500 --curve-every 250 --name old --quiet --db " +
                        quoted(db))
                .exit_code == 0);
    {
        // Back to schema 2, as every rookie before the greedy-evaluation columns wrote it:
        // without them, without schema 4's experiment column, and with the environment in
        // `defender` rather than schema 9's one column.
        store::Database d(db, store::OpenMode::ReadWrite);
        d.exec(
            "ALTER TABLE policy_curve DROP COLUMN greedy_mean; ALTER TABLE policy_curve DROP "
            "COLUMN greedy_success; ALTER TABLE policy ADD COLUMN defender TEXT NOT NULL "
            "DEFAULT 'random'; ALTER TABLE policy DROP COLUMN environment; ALTER TABLE policy "
            "DROP COLUMN experiment; PRAGMA user_version = 2; PRAGMA wal_checkpoint(TRUNCATE); "
            "PRAGMA journal_mode = DELETE;");
    }
    std::string bytes = read_file(db);
    auto r = run_command(Rookie + " eval --strategy learned --policy old --json --quiet --db " +
                         quoted(db));
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("\"policy\":\"old\""));
    r = run_command(Rookie + " policies --db " + quoted(db));
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("old"));
    REQUIRE(read_file(db) == bytes);
    {
        // Schema 1: the tablebase only.
        store::Database d(db, store::OpenMode::ReadWrite);
        d.exec(
            "DROP TABLE policy_curve; DROP TABLE policy_q; DROP TABLE policy; PRAGMA user_version "
            "= 1;");
    }
    bytes = read_file(db);
    r = run_command(Rookie + " policies --db " + quoted(db));
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::StartsWith("no policies in"));
    r = run_command(Rookie + " eval --strategy learned --quiet --db " + quoted(db));
    require_refused(r, 3, "no KRK policy in");
    REQUIRE(read_file(db) == bytes);
}

TEST_CASE("a read-only database is read, and writers refuse it with exit 3, untouched",
          "[robustness]") {
    TempDir dir;
    // Only the file is read-only; the directory is open to all (to nobody's processes below).
    fs::permissions(dir.path(), fs::perms::all);
    const fs::path db = dir / "ro.db";
    make_database(db);
    fs::permissions(db, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    const std::string bytes = read_file(db);
    // Root writes to any file whatever its mode: run the commands as nobody then, if we can.
    // The build tree may sit in a directory nobody cannot enter (a checkout under mktemp -d is
    // 0700): then nobody runs a copy of the binary from the open test directory.
    std::string as = "", rookie = Rookie;
    if (geteuid() == 0) {
        as = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
        if (run_command(as + "test -x " + rookie_binary()).exit_code != 0) {
            const std::string quoted_binary = rookie_binary();  // '/path/to/rookie'
            fs::copy_file(quoted_binary.substr(1, quoted_binary.size() - 2), dir / "rookie");
            rookie = "timeout 300 " + quoted(dir / "rookie");
        }
        if (run_command(as + "test ! -w " + quoted(db)).exit_code != 0 ||
            run_command(as + rookie + " --version").exit_code != 0)
            skip_test("running as root, and cannot run rookie as an unprivileged user");
    }
    auto r = run_command(as + rookie + " eval --strategy manual --json --db " + quoted(db));
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.err.empty());  // the stored tablebase, read
    r = run_command(as + rookie + " tablebase probe --db " + quoted(db) +
                    " '8/8/8/8/8/2k5/1R6/K7 w - - 0 1'");
    REQUIRE(r.exit_code == 0);
    for (const char* command :
         {"tablebase build", "train --episodes 10", "rspace optimize --max-iterations 1", "demo"}) {
        INFO(command);
        r = run_command(as + (std::string(command) == "demo" ? "env ROOKIE_DB=" + quoted(db) : "") +
                        " " + rookie + " " + command +
                        (std::string(command) == "demo" ? "" : " --db " + quoted(db)));
        require_refused(r, 3, "is read-only");
        REQUIRE(read_file(db) == bytes);
    }
}

TEST_CASE("a missing directory: writers refuse with exit 3 and create nothing", "[robustness]") {
    TempDir dir;
    const fs::path db = dir / "no" / "such" / "r.db";
    for (const char* command :
         {"tablebase build", "train --episodes 10", "rspace optimize --max-iterations 1"}) {
        INFO(command);
        const auto r = run_command(Rookie + " " + command + " --db " + quoted(db));
        require_refused(r, 3, "does not exist");
        REQUIRE_FALSE(fs::exists(dir / "no"));
    }
}

TEST_CASE("kill -9 during tablebase build leaves the old or the new tablebase, never a mix",
          "[robustness]") {
    TempDir dir;
    const fs::path db = dir / "tb.db";
    make_database(db);
    // The last committed state, recognisable: block 0 zeroed, a build time of 12345 s.
    const auto mark_old = [&] {
        store::Database d(db, store::OpenMode::ReadWrite);
        d.exec(
            "UPDATE tablebase SET build_seconds = 12345; UPDATE tablebase_block SET data = "
            "zeroblob(64) WHERE block = 0");
    };
    // Whole and one of the two; returns whether it is the old one.
    const auto old_or_new = [&] {
        REQUIRE(integrity(db) == "ok");
        auto d = store::open_for_reading(db);
        REQUIRE(d.has_value());
        const auto stored = store::read_tablebase(*d);
        REQUIRE(stored.has_value());
        std::vector<std::uint8_t> expected(solved().values().begin(), solved().values().end());
        const bool old = stored->build_seconds == 12345;
        if (old) std::fill(expected.begin(), expected.begin() + 64, std::uint8_t{0});
        REQUIRE(stored->values == expected);
        return old;
    };

    SECTION("killed inside the write transaction, just before COMMIT: the old one") {
        mark_old();
        const fs::path marker = dir / "paused";
        const auto build =
            background({"tablebase", "build", "--db", db.string()}, dir / "log", marker);
        wait_inside_write_transaction(*build, marker, db);
        kill_9(*build);
        REQUIRE(old_or_new());
    }

    SECTION("killed at eight moments after it opened the database: whole, old or new") {
        for (const int delay_us : {0, 500, 1000, 2000, 4000, 8000, 16000, 32000}) {
            INFO("killed " << delay_us << " us after it opened the database");
            mark_old();
            const auto build = background({"tablebase", "build", "--db", db.string()}, dir / "log");
            while (build->running() && !has_open(build->pid(), db)) std::this_thread::yield();
            std::this_thread::sleep_for(std::chrono::microseconds(delay_us));
            build->stop(SIGKILL);
            old_or_new();  // which of the two depends on the timing; either is whole
        }
    }
}

TEST_CASE("kill -9 during train leaves the last checkpoint, and --resume finishes from it",
          "[robustness]") {
    TempDir dir;
    const fs::path db = dir / "t.db";
    const auto trainer = background(
        {"train", "--method", "qlambda", "--episodes", "1000000000", "--checkpoint-every", "500",
         "--curve-every", "500", "--name", "k", "--no-progress", "--db", db.string()},
        dir / "log");  // Q(lambda): the model-based default does not resume
    wait_for_checkpoint(*trainer, db, "k", 2000);
    REQUIRE(trainer->stop(SIGKILL).signal == SIGKILL);

    REQUIRE(integrity(db) == "ok");
    const auto killed = policy(db, "k");
    REQUIRE(killed.has_value());
    REQUIRE(killed->info.episodes % 500 == 0);
    require_consistent(*killed, 500);

    // Killed provably inside a checkpoint's write transaction, just before its COMMIT: the
    // file is whole and holds the checkpoint before it, to the last Q-value.
    {
        const fs::path marker = dir / "paused";
        const auto paused = background(
            {"train", "--resume", "--episodes", "1000000000", "--checkpoint-every", "500",
             "--curve-every", "500", "--name", "k", "--no-progress", "--db", db.string()},
            dir / "log", marker);
        wait_inside_write_transaction(*paused, marker, db);
        kill_9(*paused);
        REQUIRE(integrity(db) == "ok");
        const auto after = policy(db, "k");
        REQUIRE(after.has_value());
        require_same(*after, *killed);
    }

    const long target = killed->info.episodes + 1000;
    const auto r = run_command(Rookie + " train --resume --name k --quiet --json --episodes " +
                               std::to_string(target) + " --db " + quoted(db));
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("\"episodes\":" + std::to_string(target) + ","));
    const auto resumed = policy(db, "k");
    REQUIRE(resumed->info.episodes == target);
    REQUIRE(resumed->info.created_at == killed->info.created_at);
    require_consistent(*resumed, 500);
    REQUIRE(integrity(db) == "ok");
}

TEST_CASE("uci, eval and policies read a database while train writes checkpoints to it",
          "[robustness]") {
    TempDir dir;
    const fs::path db = dir / "c.db";
    REQUIRE(run_command(Rookie + " tablebase build --quiet --db " + quoted(db)).exit_code == 0);
    const auto trainer = background(
        {"train", "--method", "qlambda", "--episodes", "1000000000", "--checkpoint-every", "200",
         "--curve-every", "200", "--name", "c", "--no-progress", "--db", db.string()},
        dir / "log");
    wait_for_checkpoint(*trainer, db, "c", 200);

    // Readers in this process: each read is one checkpoint, and checkpoints only move on.
    long last = 0;
    for (int i = 0; i < 20; ++i) {
        const auto p = policy(db, "c");
        REQUIRE(p.has_value());
        require_consistent(*p, 200);
        REQUIRE(p->info.episodes >= last);
        last = p->info.episodes;
        std::this_thread::sleep_for(10ms);
    }

    std::string session = "setoption name Strategy value learned\nsetoption name Database value " +
                          db.string() + "\nsetoption name Policy value c\n";
    for (const char* fen : {"8/8/8/4k3/8/8/8/R3K3 w - - 0 1", "8/8/8/8/8/2k5/1R6/K7 w - - 0 1",
                            "7k/8/8/8/8/8/8/R3K3 w - - 0 1", "8/8/3k4/8/8/8/8/R3K3 w - - 0 1"})
        for (int i = 0; i < 5; ++i)
            session += std::string("ucinewgame\nposition fen ") + fen + "\ngo\nisready\n";
    auto r = run_command(Rookie + " uci", session + "quit\n");
    REQUIRE(r.exit_code == 0);
    INFO(r.out);
    REQUIRE(count(r.out, "info string rstate ") == 20);
    REQUIRE(count(r.out, "bestmove ") == 20);
    REQUIRE(count(r.out, "bestmove 0000") == 0);
    REQUIRE(count(r.out, "readyok") == 20);
    REQUIRE_FALSE(r.out.find("manual strategy") != std::string::npos);
    REQUIRE_FALSE(r.out.find("locked") != std::string::npos);

    r = run_command(Rookie + " eval --strategy learned --policy c --json --db " + quoted(db));
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.err.empty());
    REQUIRE_THAT(r.out, Catch::Contains("\"starts\":175168"));
    REQUIRE_THAT(r.out, Catch::Contains("\"policy\":\"c\""));

    r = run_command(Rookie + " policies --json --db " + quoted(db));
    REQUIRE(r.exit_code == 0);
    REQUIRE_THAT(r.out, Catch::Contains("\"name\":\"c\""));

    // The writer was writing all along, and stops cleanly.
    REQUIRE(trainer->running());
    REQUIRE(policy(db, "c")->info.episodes > last);
    REQUIRE(trainer->stop(SIGINT).code == 130);
    require_consistent(*policy(db, "c"), 200);
    REQUIRE(integrity(db) == "ok");
}

// The processes whose command line contains `text` (read from /proc), this one left out.
std::vector<std::string> processes_naming(const std::string& text) {
    std::vector<std::string> out;
    std::error_code ec;
    for (fs::directory_iterator it("/proc", ec), end; !ec && it != end; it.increment(ec)) {
        const fs::directory_entry& entry = *it;
        const std::string pid = entry.path().filename().string();
        if (pid.find_first_not_of("0123456789") != std::string::npos ||
            pid == std::to_string(getpid()))
            continue;
        std::string cmdline = read_file(entry.path() / "cmdline");  // empty if it ended meanwhile
        std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
        if (cmdline.find(text) != std::string::npos) out.push_back(pid + ": " + cmdline);
    }
    return out;
}

TEST_CASE("a stopped sweep stops its training children, which checkpoint first", "[robustness]") {
    TempDir dir;
    const fs::path runs = dir / "runs";
    const auto sweep = background(
        {"sweep", "--domain", "grid", "--method", "qlambda", "--seeds", "1-2", "--episodes",
         "1000000000", "--checkpoint-every", "100", "-j", "2", "--db-dir", runs.string()},
        dir / "log");
    for (const char* run : {"grid-qlambda-handmade-s1", "grid-qlambda-handmade-s2"})
        wait_for_checkpoint(*sweep, runs / (std::string(run) + ".db"), run, 100);
    REQUIRE(sweep->stop(SIGTERM).code == 128 + SIGTERM);
    // No child of it is left running (no process names the runs' folder), and every database
    // is whole, with a checkpoint.
    REQUIRE(processes_naming(runs.string()).empty());
    for (const char* run : {"grid-qlambda-handmade-s1", "grid-qlambda-handmade-s2"}) {
        const fs::path db = runs / (std::string(run) + ".db");
        REQUIRE(integrity(db) == "ok");
        REQUIRE(policy(db, run)->info.episodes >= 100);
    }
    REQUIRE_THAT(read_file(dir / "log"), Catch::Contains("rookie sweep: interrupted"));
}

TEST_CASE("signal_children stops the children a process started, their groups included",
          "[robustness]") {
    rookie::CommandResult result;
    std::atomic<bool> done{false};
    std::thread waiting([&] {
        result = rookie::run_shell("sleep 60 & sleep 60; echo never", {}, 30s);
        done = true;
    });
    // Until the child has started and ended (signalling no child at all is harmless).
    while (!done) {
        std::this_thread::sleep_for(100ms);
        rookie::signal_children(SIGTERM);
    }
    waiting.join();
    REQUIRE_FALSE(result.timed_out);
    REQUIRE(result.signal == SIGTERM);
    REQUIRE(result.out.empty());
}
