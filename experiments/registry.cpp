#include "experiments/registry.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "domains/grid/grid.hpp"
#include "domains/taxi/taxi.hpp"
#include "experiments/krk_task.hpp"
#include "experiments/policies.hpp"
#include "experiments/report_sections.hpp"
#include "experiments/small_task.hpp"
#include "experiments/strategies.hpp"
#include "experiments/tablebase_source.hpp"
#include "ractions/ractions.hpp"

namespace rookie {

namespace {

// The choices of KRK's size option: every n x n board, sized::MinSize..sized::MaxSize (the parser
// below also takes "NxN").
constexpr std::array<std::string_view, 14> KrkSizes{"3",  "4",  "5",  "6",  "7",  "8",  "9",
                                                    "10", "11", "12", "13", "14", "15", "16"};
static_assert(KrkSizes.size() == sized::MaxSize - sized::MinSize + 1 && KrkSizes[0] == "3");

Result<Environment> parse_krk(const EnvironmentOptions& o) {
    Environment env;
    env.domain = DomainId::Krk;
    if (o.defender) {
        // "policy" only as stored: a white that learned against a learned defender (self-play).
        const auto d = *o.defender == to_string(Defender::Policy) ? Defender::Policy
                                                                  : parse_defender(*o.defender);
        if (!d) return Error{fmt::format("unknown defender '{}' (random or optimal)", *o.defender)};
        env.defender = *d;
    }
    if (o.size) {
        // "12" or "12x12": the n x n board.
        const std::string& text = *o.size;
        const std::size_t x = text.find('x');
        const std::string n = text.substr(0, x);
        int size = 0;
        const auto [end, ec] = std::from_chars(n.data(), n.data() + n.size(), size);
        const bool square = x == std::string::npos || text.substr(x + 1) == n;
        if (ec != std::errc{} || end != n.data() + n.size() || !square || n.empty() ||
            size < sized::MinSize || size > sized::MaxSize)
            return Error{fmt::format("KRK board size '{}' is not N or NxN with N from {} to {}",
                                     text, sized::MinSize, sized::MaxSize)};
        env.board_size = size;
    }
    return env;
}

Result<Environment> parse_grid(const EnvironmentOptions& o) {
    std::string error;
    const auto size = grid::parse_size(o.size.value_or("5x5"), error);
    if (!size) return Error{error};
    Environment env;
    env.domain = DomainId::Grid;
    env.width = size->first;
    env.height = size->second;
    env.flat = o.flat;
    if (auto refused = grid_refusal(env)) return Error{*refused};
    return env;
}

Result<Environment> parse_taxi(const EnvironmentOptions& o) {
    const std::string variant = o.variant.value_or("classic");
    if (!taxi::layout_named(variant))
        return Error{
            fmt::format("unknown taxi variant '{}' (classic, augmented or modified)", variant)};
    Environment env;
    env.domain = DomainId::Taxi;
    env.variant = variant;
    env.flat = o.flat;
    return env;
}

DomainSpec krk_spec() {
    return {
        .id = DomainId::Krk,
        .name = "krk",
        .title = "KRK",
        .description = "King+Rook vs King (the paper's section 5)",
        .gym_id = "KRK-v0",
        .train_command = "rookie train",
        .unit = "white moves",
        .train = {.episodes = 5000,
                  .curve_every = 500,
                  .gamma = 0.9,
                  .schedule = learn::AlphaSchedule::Visits,
                  .method = learn::Method::Model,
                  .paper_figure = 9},
        .parameters =
            {{"defender",
              "random",
              "black's play: random (the paper) or optimal (the longest resistance)",
              {"random", "optimal"}},
             {"size", "8", "n of the n x n board, 3..16", {KrkSizes.begin(), KrkSizes.end()}}},
        .flat_baseline = false,
        .parse_environment = parse_krk,
        .make_task =
            [](const Environment& env, TaskContext& ctx) {
                return env.board_size == 8
                           ? make_krk_task(env, ctx.krk())
                           : make_sized_krk_task(env, ctx.sized_krk(env.board_size).tb,
                                                 ctx.sized_krk(env.board_size).graph);
            },
        .rspace_hash = [](const Environment&) { return krk::rspace_hash(); },
        .tables = krk_tables,
        .report_sections = {krk_report, sizes_report, scratch_report, self_play_report,
                            baselines_report, ladder_report, compare_report},
    };
}

DomainSpec grid_spec() {
    return {
        .id = DomainId::Grid,
        .name = "grid",
        .title = "grid",
        .description = "the grid world (the paper's section 4)",
        .gym_id = "Grid-v0",
        .train_command = "rookie train --domain grid",
        .unit = "steps",
        .train = {.episodes = 100,
                  .curve_every = 1,
                  .gamma = 0.99,
                  .schedule = learn::AlphaSchedule::Constant,
                  .paper_figure = 3},
        .parameters = {{"size", "5x5", "the grid's width and height, WxH", {}}},
        .flat_baseline = true,
        .parse_environment = parse_grid,
        .make_task = [](const Environment& env, TaskContext&) { return make_grid_task(env); },
        .rspace_hash =
            [](const Environment& env) {
                return env.flat ? flat_rspace_hash("grid", env.label()) : grid::rspace_hash();
            },
        .tables = grid_tables,
        .report_sections = {grid_report},
    };
}

DomainSpec taxi_spec() {
    return {
        .id = DomainId::Taxi,
        .name = "taxi",
        .title = "taxi",
        .description = "the taxi (the paper's section 4.1, Gymnasium's Taxi-v3)",
        .gym_id = "Taxi-v0",
        .train_command = "rookie train --domain taxi",
        .unit = "steps",
        .train = {.episodes = 500,
                  .curve_every = 10,
                  .gamma = 0.99,
                  .schedule = learn::AlphaSchedule::Constant,
                  .paper_figure = 6},
        .parameters = {{"variant",
                        "classic",
                        "classic (Taxi-v3), augmented (a row on top) or modified (augmented, "
                        "two more walls, a fifth rank)",
                        {"classic", "augmented", "modified"}}},
        .flat_baseline = true,
        .parse_environment = parse_taxi,
        .make_task = [](const Environment& env, TaskContext&) { return make_taxi_task(env); },
        .rspace_hash =
            [](const Environment& env) {
                return env.flat ? flat_rspace_hash("taxi", env.label()) : taxi::rspace_hash();
            },
        .tables = taxi_tables,
        .report_sections = {taxi_report},
    };
}

std::vector<DomainSpec> make_registry() {
    return {krk_spec(), grid_spec(), taxi_spec()};
}

}  // namespace

std::string Environment::label() const {
    switch (domain) {
        case DomainId::Krk:
            return board_size == 8
                       ? std::string(to_string(defender))
                       : fmt::format("{}-{}x{}", to_string(defender), board_size, board_size);
        case DomainId::Grid:
            return fmt::format("{}x{}", width, height);
        case DomainId::Taxi:
            return variant;
    }
    return {};
}

struct TaskContext::Krk {
    Tablebase tb;
    StrategyContext ctx;
    explicit Krk(Tablebase t) : tb(std::move(t)), ctx(tb) {}
};

TaskContext::TaskContext(std::filesystem::path db, bool quiet)
    : db_(std::move(db)), quiet_(quiet) {}
TaskContext::~TaskContext() = default;

StrategyContext& TaskContext::krk() {
    if (!krk_) krk_ = std::make_unique<Krk>(load_tablebase(db_, quiet_));
    return krk_->ctx;
}

const TaskContext::Sized& TaskContext::sized_krk(int n) {
    auto& slot = sized_[n];
    if (!slot) slot = std::make_unique<Sized>(load_sized_tablebase(db_, n, quiet_));
    return *slot;
}

const std::vector<DomainSpec>& domains() {
    static const std::vector<DomainSpec> all = make_registry();
    return all;
}

std::vector<std::string> domain_names() {
    std::vector<std::string> out;
    for (const auto& d : domains()) out.emplace_back(d.name);
    return out;
}

const DomainSpec* find_domain(std::string_view name) {
    for (const auto& d : domains())
        if (d.name == name) return &d;
    return nullptr;
}

const DomainSpec& spec_of(DomainId id) {
    for (const auto& d : domains())
        if (d.id == id) return d;
    throw std::logic_error("a domain without a spec");
}

std::optional<std::string> misplaced_option(const DomainSpec& domain,
                                            const std::vector<std::string>& given) {
    auto accepts = [](const DomainSpec& d, std::string_view flag) {
        return std::any_of(d.parameters.begin(), d.parameters.end(),
                           [&](const Parameter& p) { return flag == fmt::format("--{}", p.name); });
    };
    for (const std::string& flag : given) {
        if (flag == "--baseline" || accepts(domain, flag)) continue;
        std::vector<std::string_view> owners;
        for (const auto& other : domains())
            if (accepts(other, flag)) owners.push_back(other.name);
        if (owners.empty()) return fmt::format("{} applies to no domain", flag);
        return fmt::format("{} applies to --domain {}", flag, fmt::join(owners, " or "));
    }
    return std::nullopt;
}

std::optional<Defender> parse_defender(std::string_view name) {
    for (const Defender d : {Defender::Random, Defender::Optimal})
        if (to_string(d) == name) return d;
    return std::nullopt;
}

std::vector<std::string> defender_names() {
    return {std::string(to_string(Defender::Random)), std::string(to_string(Defender::Optimal))};
}

std::vector<std::pair<std::string, std::string>> parameters_of(const Environment& env) {
    switch (env.domain) {
        case DomainId::Krk:
            return {{"defender", std::string(to_string(env.defender))},
                    {"size", std::to_string(env.board_size)}};
        case DomainId::Grid:
            return {{"size", env.label()}};
        case DomainId::Taxi:
            return {{"variant", env.label()}};
    }
    return {};
}

Result<Environment> environment_from(
    const DomainSpec& domain, const std::vector<std::pair<std::string, std::string>>& options,
    bool flat) {
    EnvironmentOptions o;
    o.flat = flat;
    for (const auto& [name, value] : options) {
        const auto& all = domain.parameters;
        // (clang 14 cannot capture a structured binding: the lambda takes a copy's reference)
        const std::string& key = name;
        if (std::none_of(all.begin(), all.end(), [&](const Parameter& p) { return p.name == key; }))
            return Error{fmt::format("the {} domain has no option '{}'", domain.name, name)};
        (name == "defender" ? o.defender : name == "size" ? o.size : o.variant) = value;
    }
    return domain.parse_environment(o);
}

namespace {

// The stored environment column: a JSON object of strings.
std::optional<std::vector<std::pair<std::string, std::string>>> stored_options(
    const std::string& text) {
    const auto j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (!j.is_object()) return std::nullopt;
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& [key, value] : j.items()) {
        if (!value.is_string()) return std::nullopt;
        out.emplace_back(key, value.get<std::string>());
    }
    return out;
}

}  // namespace

Result<Environment> environment_of(const store::PolicyRow& row) {
    const DomainSpec* spec = find_domain(row.domain);
    if (!spec)
        return Error{
            fmt::format("policy '{}' is of domain '{}', which this rookie does "
                        "not know (krk, grid or taxi)",
                        row.name, row.domain)};
    const auto options = stored_options(row.environment);
    if (!options)
        return Error{
            fmt::format("policy '{}': its environment '{}' is not a JSON object of "
                        "strings",
                        row.name, row.environment)};
    auto env = environment_from(*spec, *options, is_flat(row));
    if (!env) return Error{fmt::format("policy '{}': {}", row.name, env.error())};
    return env;
}

void set_environment(store::PolicyRow& row, const Environment& env) {
    row.domain = std::string(spec_of(env.domain).name);
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const auto& [name, value] : parameters_of(env)) j[name] = value;
    row.environment = j.dump();
}

std::string default_policy_name(const Environment& env, std::uint64_t seed) {
    return fmt::format("{}-{}{}-s{}", spec_of(env.domain).name, env.label(),
                       env.flat ? "-flat" : "", seed);
}

std::string current_rspace_hash(const store::PolicyRow& row) {
    const auto env = environment_of(row);
    return env ? spec_of(env->domain).rspace_hash(*env) : std::string();
}

bool current_rspace(const store::PolicyRow& row) {
    const std::string current = current_rspace_hash(row);
    if (current.empty()) return false;
    if (row.rspace_hash == current) return true;
    const auto& earlier = krk::equivalent_rspace_hashes();
    return row.domain == "krk" &&
           std::find(earlier.begin(), earlier.end(), row.rspace_hash) != earlier.end();
}

}  // namespace rookie
