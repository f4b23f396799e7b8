#include "bench/serve_bench.hpp"

#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include <fmt/format.h>
#include <httplib.h>

#include "base/child_process.hpp"
#include "base/statistics.hpp"
#include "board/fen.hpp"
#include "board/random_position.hpp"

namespace rookie {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int Clients = 8;
constexpr int ProbesPerClient = 5'000;
constexpr int HostileTotal = 100'000;

std::string read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Query paths of random legal positions, half of them black to move, spaces as underscores.
std::vector<std::string> probe_paths(int count) {
    std::mt19937_64 rng(2026);
    std::vector<std::string> out;
    for (int i = 0; i < count; ++i) {
        std::string fen = to_fen(random_position(rng, i % 2 ? Color::Black : Color::White));
        std::replace(fen.begin(), fen.end(), ' ', '_');
        out.push_back("/standard?fen=" + fen);
    }
    return out;
}

// A running `rookie serve` on a scratch database of its own, removed at the end.
class BenchServer {
  public:
    BenchServer()
        : dir_(fs::temp_directory_path() / fmt::format("rookie-bench-serve-{}", getpid())) {
        fs::create_directories(dir_);
        const std::string self = fs::read_symlink("/proc/self/exe").string();
        const auto built = run_program({self, "tablebase", "build", "--db", db().string()});
        if (built.exit_code != 0) throw std::runtime_error("serve bench: tablebase build failed");
        before_ = read_bytes(db());
        child_ = std::make_unique<ChildProcess>(
            std::vector<std::string>{self, "serve", "--port", "0", "--threads",
                                     std::to_string(Clients), "--quiet", "--db", db().string()});
        const auto line = child_->read_line(std::chrono::seconds(60));
        if (!line || line->rfind(':') == std::string::npos)
            throw std::runtime_error("serve bench: rookie serve did not start");
        port_ = std::stoi(line->substr(line->rfind(':') + 1));
    }
    ~BenchServer() {
        child_.reset();
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    BenchServer(const BenchServer&) = delete;
    BenchServer& operator=(const BenchServer&) = delete;

    [[nodiscard]] fs::path db() const { return dir_ / "bench.db"; }
    [[nodiscard]] int port() const { return port_; }
    [[nodiscard]] bool running() { return child_->running(); }
    [[nodiscard]] bool unchanged() const { return read_bytes(db()) == before_; }
    int stop() { return child_->stop(SIGTERM).code; }

  private:
    fs::path dir_;
    std::string before_;
    std::unique_ptr<ChildProcess> child_;
    int port_ = 0;
};

struct Load {
    double seconds = 0;
    std::vector<double> latencies_us;
    long failures = 0;  // no answer, or a status other than expected
};

// `Clients` keep-alive clients, client c sending requests(c, i) for i < per_client; `wanted`
// says whether a status is the one expected for that request.
template <class Request, class Wanted>
Load run_load(int port, int per_client, const Request& request, const Wanted& wanted) {
    std::vector<std::vector<double>> lat(Clients);
    std::atomic<long> failures{0};
    const auto start = Clock::now();
    std::vector<std::thread> threads;
    for (int c = 0; c < Clients; ++c)
        threads.emplace_back([&, c] {
            httplib::Client client("127.0.0.1", port);
            client.set_keep_alive(true);
            client.set_tcp_nodelay(true);
            lat[static_cast<std::size_t>(c)].reserve(static_cast<std::size_t>(per_client));
            for (int i = 0; i < per_client; ++i) {
                const auto t = Clock::now();
                const auto [path, post] = request(c, i);
                const auto res =
                    post ? client.Post(path.c_str(), "x", "text/plain") : client.Get(path.c_str());
                lat[static_cast<std::size_t>(c)].push_back(
                    std::chrono::duration<double, std::micro>(Clock::now() - t).count());
                if (!res || !wanted(c, i, res->status)) ++failures;
            }
        });
    for (auto& t : threads) t.join();
    Load load;
    load.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    for (auto& l : lat) load.latencies_us.insert(load.latencies_us.end(), l.begin(), l.end());
    load.failures = failures;
    return load;
}

double percentile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// The hostile requests, cycled through; every one must get a 4xx.
std::vector<std::pair<std::string, bool>> hostile_requests() {
    return {{"/standard?fen=nonsense", false},
            {"/standard?fen=8/8/8/8/8/8/8/Kk5R_w_-_-_0_1", false},
            {"/standard?fen=8/8/8/8/8/2k5/1R6/K7_w_-_-_0_1&size=abc", false},
            {"/api/move?fen=8/8/8/8/8/2k5/1R6/K7_w_-_-_0_1&strategy=bogus", false},
            {"/api/explain?fen=%ff%00", false},
            {"/../../etc/passwd", false},
            {"/api/nothing", false},
            {"/" + std::string(9000, 'a'), false},
            {"/standard", true}};
}

}  // namespace

std::vector<BenchFigure> run_serve_bench(int repeat) {
    BenchServer server;
    const auto paths = probe_paths(4096);
    const auto probe = [&](int c, int i) {
        return std::pair{paths[static_cast<std::size_t>(c * ProbesPerClient + i) % paths.size()],
                         false};
    };
    std::vector<double> rates, p50, p99, failed;
    for (int r = 0; r < repeat; ++r) {
        const Load load = run_load(server.port(), ProbesPerClient, probe,
                                   [](int, int, int status) { return status == 200; });
        rates.push_back(static_cast<double>(load.latencies_us.size()) / load.seconds);
        p50.push_back(percentile(load.latencies_us, 0.50));
        p99.push_back(percentile(load.latencies_us, 0.99));
        failed.push_back(static_cast<double>(load.failures));
    }
    const auto hostile = hostile_requests();
    const auto is_hostile = [](int, int i) { return i % 4 == 3; };
    const auto mixed = [&](int c, int i) {
        if (!is_hostile(c, i)) return probe(c, i);
        return hostile[static_cast<std::size_t>(c + i / 4) % hostile.size()];
    };
    const Load mix =
        run_load(server.port(), HostileTotal / Clients, mixed, [&](int c, int i, int status) {
            return is_hostile(c, i) ? status >= 400 && status < 500 : status == 200;
        });
    const bool alive = server.running();
    const int stopped = server.stop();
    return {
        {"/standard probes per second, 8 keep-alive clients", median(rates), "/s",
         ">= 10000 on 2 cores"},
        {"/standard latency p50", median(p50), "us", ""},
        {"/standard latency p99", median(p99), "us", ""},
        {"/standard probes without a 200", median(failed), "", "0"},
        {"hostile mix: 100000 requests (1 in 4 hostile), seconds", mix.seconds, "s", ""},
        {"hostile mix: wrong status or no answer", static_cast<double>(mix.failures), "", "0"},
        {"hostile mix: server running after (1 yes)", alive ? 1.0 : 0.0, "", "1"},
        {"hostile mix: exit code on SIGTERM", static_cast<double>(stopped), "", "0"},
        {"hostile mix: database byte-identical (1 yes)", server.unchanged() ? 1.0 : 0.0, "", "1"},
    };
}

}  // namespace rookie
