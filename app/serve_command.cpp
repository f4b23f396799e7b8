// `rookie serve`: the tablebase, explain and the strategies over HTTP (serve/). The command
// checks the database, makes the service and the server, says where it listens, and serves
// until SIGINT or SIGTERM (app/interrupt.hpp), then stops cleanly and exits 0.

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/interrupt.hpp"
#include "serve/server.hpp"
#include "serve/service.hpp"
#include "serve/static_files.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

// The URL of host:port, an IPv6 address in brackets.
std::string url_of(const std::string& host, int port) {
    const bool v6 = host.find(':') != std::string::npos;
    return fmt::format("http://{}{}{}:{}/", v6 ? "[" : "", host, v6 ? "]" : "", port);
}

// Serves on a thread until a signal comes (or the server fails), then stops it.
int serve_until_signal(serve::Server& server) {
    const InterruptGuard guard;
    std::atomic<bool> ended{false}, failed{false};
    std::thread http([&] {
        failed = !server.run();
        ended = true;
    });
    while (!InterruptGuard::interrupted() && !ended)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    server.stop();
    http.join();
    if (!InterruptGuard::interrupted() || failed) {
        fmt::print(stderr, "rookie serve: the server stopped unexpectedly\n");
        return code(ExitCode::Failure);
    }
    fmt::print(stderr, "rookie serve: stopped (signal {})\n", InterruptGuard::signal());
    return code(ExitCode::Success);
}

}  // namespace

int run_serve(const ServeOptions& o) {
    const auto path = store::database_path(o.db);
    if (!std::filesystem::is_regular_file(path)) {
        fmt::print(stderr,
                   "rookie serve: no database '{}' (make one with 'rookie tablebase build --db "
                   "{}')\n",
                   path.string(), path.string());
        return code(ExitCode::Data);
    }
    const auto static_dir =
        o.static_dir ? std::filesystem::path(*o.static_dir) : serve::default_static_dir();
    if (!std::filesystem::is_directory(static_dir)) {
        fmt::print(stderr, "rookie serve: --static '{}' is not a directory\n", static_dir.string());
        return code(ExitCode::Usage);
    }
    serve::Service service(path, o.quiet);
    serve::Server server(service, {o.host, o.port, o.threads, static_dir});
    const auto port = server.bind();
    if (!port) {
        fmt::print(stderr, "rookie serve: {}\n", port.error());
        return code(ExitCode::Failure);
    }
    fmt::print("rookie serve: listening on {}\n", url_of(o.host, *port));
    std::fflush(stdout);
    return serve_until_signal(server);
}

}  // namespace rookie
