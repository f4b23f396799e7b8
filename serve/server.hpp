#pragma once
// `rookie serve`'s HTTP layer: cpp-httplib (Debian's libcpp-httplib-dev 0.11) in front of
// serve::Service. Each GET route parses nothing itself: it hands the query parameters to the
// service and writes the reply as JSON, with `Access-Control-Allow-Origin: *` so that a page
// served elsewhere may call it. Every other path is a file of the static directory
// (serve/static_files.hpp). Every error, the library's own included (a request line over 8 KB:
// 414; a method other than GET, HEAD or OPTIONS: 405), is a 4xx with one line of JSON.
//
// Each connection is served by one thread of a fixed pool (`threads`) for as long as it is kept
// alive (at most 5 s idle), so the pool should be at least the number of concurrent clients.

#include <filesystem>
#include <memory>
#include <string>

#include "base/result.hpp"
#include "serve/service.hpp"

namespace rookie::serve {

struct ServerOptions {
    std::string host = "127.0.0.1";
    int port = 8080;  // 0: any free port (bind() says which)
    int threads = 8;
    std::filesystem::path static_dir;
};

class Server {
  public:
    Server(Service& service, ServerOptions options);
    ~Server();
    Server(const Server&) = delete;
    Server& operator=(const Server&) = delete;

    /// Binds the socket: the port it listens on, or why it cannot (busy, bad host).
    [[nodiscard]] Result<int> bind();
    /// Serves until stop() is called (from any thread); false if it failed.
    bool run();
    void stop();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rookie::serve
