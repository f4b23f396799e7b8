#include "serve/service.hpp"

#include <algorithm>
#include <charconv>
#include <optional>
#include <utility>
#include <variant>

#include <fmt/format.h>

#include "board/fen.hpp"
#include "board/sized_notation.hpp"
#include "experiments/explain.hpp"
#include "experiments/tablebase_source.hpp"
#include "experiments/training_json.hpp"
#include "serve/lichess.hpp"
#include "store/rookie_db.hpp"

namespace rookie::serve {

namespace {

using Json = nlohmann::ordered_json;

std::optional<std::string> param(const Params& q, const std::string& name) {
    const auto it = q.find(name);
    if (it == q.end()) return std::nullopt;
    return it->second;
}

// The board's n: absent means 8; else a whole number from sized::MinSize to MaxSize.
std::optional<int> size_of(const Params& q, std::string& error) {
    const auto text = param(q, "size");
    if (!text) return 8;
    int n = 0;
    const char* end = text->data() + text->size();
    const auto [ptr, ec] = std::from_chars(text->data(), end, n);
    if (ec != std::errc{} || ptr != end || n < sized::MinSize || n > sized::MaxSize) {
        error = fmt::format("size '{}': expected a whole number from {} to {}", *text,
                            sized::MinSize, sized::MaxSize);
        return std::nullopt;
    }
    return n;
}

// The FEN, required; Lichess allows underscores for its spaces, and so does this.
std::optional<std::string> fen_of(const Params& q, std::string& error) {
    auto fen = param(q, "fen");
    if (!fen || fen->empty()) {
        error = "missing parameter 'fen'";
        return std::nullopt;
    }
    std::replace(fen->begin(), fen->end(), '_', ' ');
    return fen;
}

}  // namespace

Reply error_reply(int status, std::string message) {
    return {status, Json{{"error", std::move(message)}}};
}

Service::Service(std::filesystem::path db, bool quiet)
    : db_(std::move(db)), quiet_(quiet), tb_(load_tablebase(db_, quiet)), engine_(db_, tb_) {
    if (auto file = store::open_for_reading(db_)) rows_ = store::list_policies(*file);
}

const sized::SizedTablebase& Service::table(int size) {
    auto& slot = sized_[static_cast<std::size_t>(size)];
    if (const auto* tb = slot.load(std::memory_order_acquire)) return *tb;
    const std::lock_guard lock(loading_);
    if (const auto* tb = slot.load(std::memory_order_acquire)) return *tb;
    owned_.push_back(
        std::make_unique<sized::SizedTablebase>(load_sized_tablebase(db_, size, quiet_)));
    slot.store(owned_.back().get(), std::memory_order_release);
    return *owned_.back();
}

Reply Service::health() const {
    return {200, Json{{"status", "ok"},
                      {"database", db_.string()},
                      {"policies", engine_.policy_names().size()}}};
}

Reply Service::standard(const Params& q) {
    std::string error;
    const auto size = size_of(q, error);
    const auto fen = size ? fen_of(q, error) : std::nullopt;
    if (!fen) return error_reply(400, error);
    LichessAnswer a = *size == 8 ? lichess_probe(tb_, *fen) : lichess_probe(table(*size), *fen);
    if (a.error) return error_reply(400, "bad FEN: " + *a.error);
    return {200, std::move(a.body)};
}

Reply Service::explain(const Params& q) {
    std::string error;
    const auto size = size_of(q, error);
    const auto fen = size ? fen_of(q, error) : std::nullopt;
    if (!fen) return error_reply(400, error);
    const Explained x = explain_position(*fen, *size, db_, true);
    if (const auto* refusal = std::get_if<Refusal>(&x)) return error_reply(400, refusal->message);
    Json body = explanation_json(std::get<Explanation>(x));
    if (*size == 8) {
        body["policies"] = engine_.choices(parse_fen_oriented(*fen)->position);
    } else {
        body["size"] = *size;
        body["policies"] = engine_.choices(*sized::parse_fen(*fen, *size), table(*size));
    }
    return {200, std::move(body)};
}

Reply Service::move(const Params& q) {
    std::string error;
    const auto size = size_of(q, error);
    const auto fen = size ? fen_of(q, error) : std::nullopt;
    if (!fen) return error_reply(400, error);
    const MoveRequest r{*fen, *size, param(q, "strategy").value_or(""),
                        param(q, "policy").value_or(""), param(q, "shield")};
    MoveReply m = *size == 8 ? engine_.move(r) : engine_.move(r, table(*size));
    if (m.error) return error_reply(400, *m.error);
    return {200, std::move(m.body)};
}

Reply Service::policies() const {
    const auto& served = engine_.policy_names();
    Json list = Json::array();
    for (const auto& row : rows_) {
        Json j = policy_row_json(row);
        j["served"] = std::find(served.begin(), served.end(), row.name) != served.end();
        list.push_back(std::move(j));
    }
    return {200, Json{{"policies", std::move(list)}}};
}

}  // namespace rookie::serve
