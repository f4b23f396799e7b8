#include "serve/server.hpp"

#include <cerrno>
#include <cstring>
#include <exception>
#include <utility>
#include <variant>

#include <fmt/format.h>
#include <httplib.h>
#include <sys/socket.h>

#include "serve/static_files.hpp"

namespace rookie::serve {

namespace {

using Json = nlohmann::ordered_json;

void write_json(httplib::Response& res, const Reply& reply) {
    res.status = reply.status;
    res.set_content(reply.body.dump(), "application/json");
}

// A message for a status the library set itself (the request never reached a route).
std::string library_error(int status) {
    switch (status) {
        case 400:
            return "malformed HTTP request";
        case 404:
            return "unknown path";
        case 405:
            return "method not allowed: only GET, HEAD and OPTIONS";
        case 413:
            return "request too large";
        case 414:
            return "request line too long (over 8192 bytes)";
        default:
            return fmt::format("HTTP error {}", status);
    }
}

}  // namespace

struct Server::Impl {
    Service& service;
    ServerOptions options;
    httplib::Server http;

    Impl(Service& s, ServerOptions o) : service(s), options(std::move(o)) {}

    void route(const std::string& path, Reply (Service::*call)(const Params&)) {
        http.Get(path, [this, call](const httplib::Request& req, httplib::Response& res) {
            write_json(res, (service.*call)(req.params));
        });
    }

    void serve_file(const httplib::Request& req, httplib::Response& res) const {
        if (req.path.starts_with("/api/")) return write_json(res, error_reply(404, "unknown path"));
        auto file = static_file(options.static_dir, req.path);
        if (auto* reply = std::get_if<Reply>(&file)) return write_json(res, *reply);
        auto& f = std::get<StaticFile>(file);
        res.set_content(std::move(f.body), f.content_type.c_str());
    }

    // Only reads are served: preflight requests are answered, other methods refused once
    // their body is read (so that a kept-alive connection stays in step).
    void refuse_writes() {
        const auto refuse = [](const httplib::Request&, httplib::Response& res) {
            write_json(res, error_reply(405, library_error(405)));
        };
        http.Post(".*", refuse);
        http.Put(".*", refuse);
        http.Patch(".*", refuse);
        http.Delete(".*", refuse);
        http.Options(".*", [](const httplib::Request&, httplib::Response& res) {
            res.status = 204;
            res.set_header("Access-Control-Allow-Methods", "GET, HEAD, OPTIONS");
        });
    }

    void set_up() {
        http.set_default_headers({{"Access-Control-Allow-Origin", "*"}});
        // SO_REUSEADDR only: the library's default adds SO_REUSEPORT, which would let a second
        // server bind the same port and share its connections instead of being refused. No
        // Nagle delay: a response's header and body go out in two writes, and a client's delayed
        // ACK would hold the second 40 ms.
        http.set_tcp_nodelay(true);
        http.set_socket_options([](auto sock) {
            const int yes = 1;
            setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
        });
        http.set_keep_alive_max_count(1'000'000);
        http.set_payload_max_length(8192);
        const auto threads = static_cast<std::size_t>(options.threads);
        http.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
        refuse_writes();
        route("/standard", &Service::standard);
        route("/api/explain", &Service::explain);
        route("/api/move", &Service::move);
        http.Get("/api/policies", [this](const httplib::Request&, httplib::Response& res) {
            write_json(res, service.policies());
        });
        http.Get("/health", [this](const httplib::Request&, httplib::Response& res) {
            write_json(res, service.health());
        });
        http.Get(".*", [this](const httplib::Request& req, httplib::Response& res) {
            serve_file(req, res);
        });
        http.set_error_handler([](const httplib::Request&, httplib::Response& res) {
            if (res.body.empty())
                write_json(res, error_reply(res.status, library_error(res.status)));
        });
        http.set_exception_handler(
            [](const httplib::Request&, httplib::Response& res, std::exception_ptr e) {
                std::string what = "internal error";
                try {
                    std::rethrow_exception(std::move(e));
                } catch (const std::exception& x) {
                    what += std::string(": ") + x.what();
                } catch (...) {
                }
                write_json(res, error_reply(500, what));
            });
    }
};

Server::Server(Service& service, ServerOptions options)
    : impl_(std::make_unique<Impl>(service, std::move(options))) {
    impl_->set_up();
}

Server::~Server() = default;

Result<int> Server::bind() {
    const auto& o = impl_->options;
    errno = 0;
    const int port = o.port == 0 ? impl_->http.bind_to_any_port(o.host)
                                 : (impl_->http.bind_to_port(o.host, o.port) ? o.port : -1);
    if (port > 0) return port;
    const int err = errno;
    return Error{fmt::format("cannot listen on {}:{}: {}", o.host, o.port,
                             err ? std::strerror(err) : "bad host or port")};
}

bool Server::run() {
    return impl_->http.listen_after_bind();
}

void Server::stop() {
    impl_->http.stop();
}

}  // namespace rookie::serve
