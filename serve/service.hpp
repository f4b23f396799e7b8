#pragma once
// What `rookie serve` answers, without HTTP: each endpoint a call from the request's query
// parameters to a status and a JSON body, over the services of experiments/ (the tablebase
// probe, explain, the strategies) and the Lichess form of serve/lichess.hpp. serve/server.hpp
// puts these behind HTTP; tests may call them directly.
//
//   GET /standard?fen=FEN[&size=N]        the Lichess tablebase answer (serve/lichess.hpp)
//   GET /api/explain?fen=FEN[&size=N]     relations, r-state, r-actions, each stored policy's
//                                         choice and the shield's verdict on it
//   GET /api/move?fen=FEN[&size=N][&strategy=S][&policy=P][&shield=M]
//                                         the engine's move with its "why"
//   GET /api/policies                     the stored policies
//   GET /health                           {"status": "ok", ...}
//
// Every refusal is a 4xx with one line of JSON, {"error": "..."}. Nothing is written: the
// database is opened read-only, once at start for the 8x8 table and the policies, and again
// (read-only) the first time an n x n table or an explanation needs it.

#include <array>
#include <atomic>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "board/sized.hpp"
#include "serve/engine.hpp"
#include "store/policy_table.hpp"
#include "tablebase/sized_tablebase.hpp"
#include "tablebase/tablebase.hpp"

namespace rookie::serve {

/// A request's query parameters (httplib::Params is this type).
using Params = std::multimap<std::string, std::string>;

/// An answer: an HTTP status and its JSON body.
struct Reply {
    int status = 200;
    nlohmann::ordered_json body;
};

/// {"error": message} with a 4xx status.
[[nodiscard]] Reply error_reply(int status, std::string message);

class Service {
  public:
    /// Reads the 8x8 table (or builds it in memory, saying so on stderr unless `quiet`) and the
    /// stored policies from the database at `db`. Throws store::StoreError for a file that is
    /// not a rookie database.
    Service(std::filesystem::path db, bool quiet);

    [[nodiscard]] Reply health() const;
    [[nodiscard]] Reply standard(const Params& q);
    [[nodiscard]] Reply explain(const Params& q);
    [[nodiscard]] Reply move(const Params& q);
    [[nodiscard]] Reply policies() const;

  private:
    /// The n x n table (n != 8), read or built on first use; thread-safe.
    const sized::SizedTablebase& table(int size);

    std::filesystem::path db_;
    bool quiet_;
    Tablebase tb_;
    std::vector<store::PolicyRow> rows_;
    Engine engine_;
    std::array<std::atomic<const sized::SizedTablebase*>, sized::MaxSize + 1> sized_{};
    std::vector<std::unique_ptr<sized::SizedTablebase>> owned_;
    std::mutex loading_;
};

}  // namespace rookie::serve
