#include "experiments/self_play.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

#include <fmt/format.h>

#include "base/parallel.hpp"
#include "base/stopwatch.hpp"
#include "board/movegen.hpp"
#include "domains/krk/domain.hpp"
#include "domains/krk/learned.hpp"
#include "domains/krk/planning_defender.hpp"
#include "domains/krk/policies.hpp"
#include "experiments/policies.hpp"
#include "experiments/tablebase_source.hpp"
#include "experiments/training.hpp"
#include "learner/train.hpp"
#include "store/defender_table.hpp"
#include "store/rookie_db.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/graph.hpp"
#include "tablebase/sized_graph.hpp"

namespace rookie {

namespace {

using Json = nlohmann::ordered_json;

}  // namespace

learn::LearnerSettings white_settings(learn::Method method) {
    if (method == learn::Method::Model) return learn::model_settings();
    learn::LearnerSettings s;
    s.method = method;
    if (method == learn::Method::OneStep) s.lambda = 0;
    return s;
}

namespace {

// White's settings: train's (`white`), else the method's defaults, with `gamma` if given.
learn::LearnerSettings settings_of(const SelfPlayOptions& o) {
    learn::LearnerSettings s = o.white ? *o.white : white_settings(o.method);
    if (o.gamma) s.gamma = *o.gamma;
    return s;
}

// White's rewards as moves: -1 a move, -draw_cost more for a draw (the paper's +1 mate, -1
// draw replaced), so that a loop, which the fifty-move rule ends in a draw, costs what it
// costs against a defender that holds.
template <learn::Domain D>
class MoveCosts {
  public:
    using State = typename D::State;
    MoveCosts(D& inner, double draw_cost) : d_(inner), draw_(draw_cost) {}
    [[nodiscard]] int action_count() const { return d_.action_count(); }
    [[nodiscard]] State start(learn::Rng& rng) const { return d_.start(rng); }
    [[nodiscard]] learn::RStateKey rstate(const State& s) const { return d_.rstate(s); }
    [[nodiscard]] learn::ActionMask applicable(const State& s) const { return d_.applicable(s); }
    [[nodiscard]] learn::Step<State> step(const State& s, int a, learn::Rng& rng) const {
        learn::Step<State> out = d_.step(s, a, rng);
        out.reward = -1 - (out.done && !out.success ? draw_ : 0.0);
        return out;
    }

  private:
    D& d_;
    double draw_;
};

// The two sides of one run, and the games they play.
template <class P>
struct Sides {
    const krk::BasicKrkTables<P>& tables;
    krk::BasicKrkTableDomain<P> domain;
    krk::LearnedDefender black;
    learn::LearnerSettings set;
    learn::QTable q;
    std::optional<learn::RModel> model;
    krk::PlanningDefender<P> planner;  // `repair`: the defender that plans on its model
    MoveCosts<krk::BasicKrkTableDomain<P>> costs;
    bool cost_rewards;
    learn::Rng rng;
    long white_done = 0;  // games white has learned from

    Sides(const krk::BasicKrkTables<P>& t, const krk::DefenderTables& dt, const SelfPlayOptions& o,
          std::uint64_t seed)
        : tables(t),
          domain(Defender::Random, t),
          black(dt, o.black),
          set(settings_of(o)),
          q(set.q0, learn::ActionOrder(set.order)),
          planner(t, o.black.epsilon),
          costs(domain, o.draw_cost),
          cost_rewards(o.draw_cost > 0),
          rng(seed) {}

    void learn_white(long games) {
        if (cost_rewards)
            (void)learn::train(costs, q, set, rng, white_done, white_done + games, {}, &model);
        else
            (void)learn::train(domain, q, set, rng, white_done, white_done + games, {}, &model);
        white_done += games;
    }

    // White learns `games` more games against the learned defender (learning or frozen).
    void white_learns(long games, bool black_learns) {
        domain.set_learned_defender(&black);
        black.set_learning(black_learns);
        learn_white(games);
    }
    // White learns against the random king.
    void white_learns_alone(long games) {
        domain.set_learned_defender(nullptr);
        learn_white(games);
    }
    // The hand-made strategy's r-action in start w: the first offered (any_move only alone).
    int handmade_choice(std::uint32_t w) const {
        learn::ActionMask offered = tables.applicable(w);
        const learn::ActionMask any = learn::ActionMask{1} << (krk::RActionCount - 1);
        if (offered & ~any) offered &= ~any;
        return std::countr_zero(offered);
    }

    // `repair` games: the planning defender plays white's frozen greedy policy (planning once
    // first, on what it has seen so far), and for every cycle (a start seen twice in a game)
    // or lost rook, one r-state whose learned choice (not the hand-made strategy's) took part
    // goes back to the hand-made order. Returns how many r-states went back.
    long repair(long games) {
        planner.plan();
        domain.set_learned_defender(&planner);

        std::set<learn::RStateKey> back;
        std::vector<std::pair<std::uint32_t, int>> path;  // (start, r-action) this game
        std::unordered_map<std::uint32_t, std::size_t> seen;
        // A cycle (or a lost rook) from step `from` on: one of its learned choices goes back,
        // the r-state's most often played in it (the first in key order on a tie), unless one
        // already did this round.
        const auto mark = [&](std::size_t from) {
            std::map<learn::RStateKey, int> count;
            for (std::size_t k = from; k < path.size(); ++k)
                if (path[k].second != handmade_choice(path[k].first))
                    ++count[tables.rstate(path[k].first)];
            if (count.empty() || std::any_of(count.begin(), count.end(), [&](const auto& c) {
                    return back.count(c.first) > 0;
                }))
                return;
            back.insert(
                std::max_element(count.begin(), count.end(), [](const auto& a, const auto& b) {
                    return a.second < b.second;
                })->first);
        };
        for (long g = 0; g < games; ++g) {
            krk::KrkTableState s = domain.start(rng);
            path.clear();
            seen.clear();
            for (;;) {
                const auto [it, fresh] = seen.try_emplace(s.w, path.size());
                if (!fresh) {  // a cycle: from the first visit to here
                    mark(it->second);
                    it->second = path.size();
                }
                const int a = krk::learned_choice(q, tables, s.w);
                path.emplace_back(s.w, a);
                const auto step = domain.step(s, a, rng);
                if (step.done) {
                    if (!step.success && !step.truncated) mark(path.size() - 1);
                    break;
                }
                s = step.next;
            }
        }
        for (const learn::RStateKey r : back)
            if (reverted.insert(r).second)
                for (int a = 0; a < krk::RActionCount; ++a) q.at(r, a).q = 0;
        // White plays otherwise there now: what the defender saw there is out of date.
        planner.forget([&](std::uint32_t w) { return back.count(tables.rstate(w)) > 0; });
        return long(back.size());
    }
    std::set<learn::RStateKey> reverted;  // r-states sent back to the hand-made order

    // The defender learns `games` games against white's frozen greedy policy.
    void black_learns(long games) {
        domain.set_learned_defender(&black);
        black.set_learning(true);
        for (long g = 0; g < games; ++g) {
            krk::KrkTableState s = domain.start(rng);
            for (;;) {
                const auto step = domain.step(s, krk::learned_choice(q, tables, s.w), rng);
                if (step.done) break;
                s = step.next;
            }
        }
    }
};

// The figures of a checkpoint.
template <class P>
SelfPlayPoint assess(const Sides<P>& s) {
    const auto& g = s.tables.graph();
    const auto white = krk::learned_policy(s.q, s.tables);
    const DefenderChoice black = s.black.greedy(g);
    SelfPlayPoint p;
    const ExactEvaluation r = evaluate_exact(g, white, Defender::Random);
    p.white_random = r.forced_draw_starts ? Infinite : r.mean_white_moves;
    p.white_random_draw = r.draw_probability_mean;
    p.white_random_forced = long(r.forced_draw_starts);
    const ExactEvaluation o = evaluate_exact(g, white, Defender::Optimal);
    p.optimal_holds = long(o.forced_draw_starts);
    p.white_optimal = o.mean_white_moves;
    const ExactEvaluation b = evaluate_exact(g, white, black);
    p.black_holds = long(b.forced_draw_starts);
    p.white_against_black = b.mean_white_moves;
    if (s.planner.starts_seen() > 0)
        p.planner_holds = long(evaluate_exact(g, white, s.planner.greedy()).forced_draw_starts);
    return p;
}

// One run; the first one (`report` given) also leaves its pair and its speed there.
template <class P>
SelfPlayRun run_one(const krk::BasicKrkTables<P>& tables, const krk::DefenderTables& dt,
                    const SelfPlayOptions& o, std::uint64_t seed, SelfPlayReport* report) {
    SelfPlayRun out{.seed = seed};
    Sides<P> s(tables, dt, o, seed);
    double cpu = 0;
    if (o.schedule == SelfPlaySchedule::Defender) {
        const double begun = thread_cpu_seconds();
        s.white_learns_alone(o.white_games);
        cpu += thread_cpu_seconds() - begun;
    }
    long done = 0;
    for (const long mark : o.games) {
        const double begun = thread_cpu_seconds();
        switch (o.schedule) {
            case SelfPlaySchedule::Simultaneous:
                s.white_learns(mark - done, true);
                break;
            case SelfPlaySchedule::Defender:
                s.black_learns(mark - done);
                break;
            case SelfPlaySchedule::Repair:
                if (done < o.white_games)
                    s.white_learns(std::min(mark, o.white_games) - done, true);
                for (long g = std::max(done, o.white_games); g < mark; g += o.block)
                    (void)s.repair(o.block);  // whole rounds (check)
                break;
            case SelfPlaySchedule::Alternating:
                for (long g = done; g < mark; g += 2 * o.block) {  // whole rounds (check)
                    s.white_learns(o.block, false);
                    s.black_learns(o.block);
                }
                break;
        }
        const double spent = thread_cpu_seconds() - begun;
        cpu += spent;
        if (report && spent > 0) report->games_per_second = double(mark - done) / spent;
        done = mark;
        SelfPlayPoint p = assess(s);
        p.games = mark;
        p.cpu_seconds = cpu;
        p.reverted = long(s.reverted.size());
        out.points.push_back(p);
    }
    out.white_games = s.white_done;
    if (report) {
        report->first_white = s.q;
        report->first_black = s.black.values();
    }
    return out;
}

template <class P, class Graph>
void run_all(const Graph& g, const typename BoardTypes<P>::Tablebase& tb, const SelfPlayOptions& o,
             SelfPlayReport& out) {
    const krk::BasicKrkTables<P> tables(g, tb);
    const krk::DefenderTables dt = krk::defender_tables(g);
    out.runs.resize(o.seeds.size());
    parallel_for(o.seeds.size(), o.threads, [&](std::size_t i) {
        out.runs[i] = run_one<P>(tables, dt, o, o.seeds[i], i == 0 ? &out : nullptr);
    });
}

std::optional<Refusal> check(const SelfPlayOptions& o) {
    if (o.size < 3 || o.size > 16) return Refusal::usage("a board size must be 3..16");
    if (o.seeds.empty()) return Refusal::usage("no seeds to learn on");
    if (o.games.empty() || o.games.front() < 1 ||
        std::adjacent_find(o.games.begin(), o.games.end(), std::greater_equal<>()) != o.games.end())
        return Refusal::usage("the game counts must be positive and strictly ascending");
    if (o.white_games < 1) return Refusal::usage("--white-games must be at least 1");
    if (o.block < 1) return Refusal::usage("--block must be at least 1");
    // A round split by a checkpoint would learn otherwise: checkpoints fall between rounds.
    const long round = o.schedule == SelfPlaySchedule::Alternating ? 2 * o.block : o.block;
    const long from = o.schedule == SelfPlaySchedule::Repair ? o.white_games : 0;
    if (o.schedule == SelfPlaySchedule::Repair || o.schedule == SelfPlaySchedule::Alternating)
        for (const long g : o.games)
            if (g > from && (g - from) % round != 0)
                return Refusal::usage(fmt::format(
                    "--games: with --schedule {}, a count past {} must end a round of {} games "
                    "({} does not)",
                    to_string(o.schedule), from, round, g));
    const auto unit = [](double x) { return x >= 0 && x <= 1; };
    if (!unit(o.black.alpha) || o.black.alpha == 0)
        return Refusal::usage("--black-alpha must be in (0, 1]");
    if (!unit(o.black.epsilon)) return Refusal::usage("--black-epsilon must be in [0, 1]");
    if (o.gamma && !unit(*o.gamma)) return Refusal::usage("--gamma must be in [0, 1]");
    if (!(o.draw_cost >= 0)) return Refusal::usage("--draw-cost must be at least 0");
    return std::nullopt;
}

Json settings_json(const SelfPlayOptions& o) {
    return {{"view", krk::to_string(o.black.view)},
            {"alpha", o.black.alpha},
            {"epsilon", o.black.epsilon},
            {"discount", krk::BlackDiscount},
            {"schedule", to_string(o.schedule)}};
}

std::string defender_name(const std::string& name) {
    return name + "-black";
}

// Refused when a name the run would store is taken (without --force).
std::optional<Refusal> check_names(store::Database& db, const SelfPlayOptions& o) {
    if (o.force) return std::nullopt;
    if (store::load_policy(db, o.name, "krk"))
        return Refusal::data(fmt::format(
            "policy '{}' exists; choose another --name (rookie selfplay --force replaces it)",
            o.name));
    if (store::load_defender_policy(db, defender_name(o.name)))
        return Refusal::data(fmt::format(
            "defender '{}' exists; choose another --name (rookie selfplay --force replaces it)",
            defender_name(o.name)));
    return std::nullopt;
}

// The first seed's pair: white as a policy (its environment's defender "policy": it learned
// against a learned defender), black as a defender.
void store_pair(store::Database& db, const SelfPlayOptions& o, const SelfPlayReport& r) {
    const SelfPlayRun& run = r.runs.front();
    const SelfPlayPoint& last = run.points.back();
    Environment env;
    env.defender = o.schedule == SelfPlaySchedule::Defender ? Defender::Random : Defender::Policy;
    env.board_size = o.size;
    const PolicyIdentity who{o.name, "", run.seed, run.white_games};
    store::PolicyRow row =
        policy_row(who, env, krk::rspace_names(), krk::rspace_hash(), settings_of(o));
    row.learning_seconds = last.cpu_seconds;
    store::save_policy(db, row, to_rows(r.first_white), {});
    store::save_defender_policy(
        db, {.name = defender_name(o.name),
             .size = o.size,
             .view = std::string(krk::to_string(o.black.view)),
             .view_hash = krk::black_view_hash(),
             .seed = static_cast<long long>(run.seed),
             .games = o.games.back(),
             .opponent = o.schedule == SelfPlaySchedule::Defender
                             ? fmt::format("{} frozen after {} games", o.name, o.white_games)
                             : fmt::format("{} ({} self-play)", o.name, to_string(o.schedule)),
             .settings = settings_json(o).dump(),
             .values = defender_values_text(r.first_black),
             .holds = last.black_holds,
             .optimal_holds = last.optimal_holds,
             .learning_seconds = last.cpu_seconds});
}

Json number(double x) {
    return std::isfinite(x) ? Json(x) : Json(nullptr);
}

Json summary_json(const SeedSummary& s) {
    return {{"mean", number(s.mean)}, {"lo", number(s.lo)}, {"hi", number(s.hi)}, {"n", s.n}};
}

}  // namespace

std::string_view to_string(SelfPlaySchedule s) {
    switch (s) {
        case SelfPlaySchedule::Simultaneous:
            return "simultaneous";
        case SelfPlaySchedule::Defender:
            return "defender";
        case SelfPlaySchedule::Alternating:
            return "alternating";
        case SelfPlaySchedule::Repair:
            return "repair";
    }
    return "?";
}

std::optional<SelfPlaySchedule> parse_schedule_name(std::string_view name) {
    for (const auto s : {SelfPlaySchedule::Simultaneous, SelfPlaySchedule::Defender,
                         SelfPlaySchedule::Alternating, SelfPlaySchedule::Repair})
        if (to_string(s) == name) return s;
    return std::nullopt;
}

std::optional<Refusal> self_play(const SelfPlayOptions& o, SelfPlayReport& out) {
    if (auto refused = check(o)) return refused;
    std::optional<store::Database> db;
    if (!o.name.empty()) {  // refused files and taken names fail before the long part
        db = store::open_for_writing(o.database);
        if (auto taken = check_names(*db, o)) return taken;
    }
    const auto start = std::chrono::steady_clock::now();
    out.options = o;
    out.handmade = on_board(
        o.database, o.size, o.quiet,
        [&](auto p, const auto& g, const auto& tb) { run_all<decltype(p)>(g, tb, o, out); });
    for (std::size_t c = 0; c < o.games.size(); ++c) {
        std::vector<double> white, holds, share;
        for (const auto& r : out.runs) {
            const SelfPlayPoint& p = r.points[c];
            white.push_back(p.white_random);
            holds.push_back(double(p.optimal_holds));
            share.push_back(p.optimal_holds ? double(p.black_holds) / double(p.optimal_holds)
                                            : 1.0);
        }
        out.white_random.push_back(summarize_seeds(white));
        out.optimal_holds.push_back(summarize_seeds(holds));
        out.black_share.push_back(summarize_seeds(share));
    }
    if (db) store_pair(*db, o, out);
    out.seconds = seconds_since(start);
    return std::nullopt;
}

std::optional<Refusal> train_self_play_request(const TrainingOptions& o,
                                               const std::filesystem::path& db,
                                               SelfPlayOptions& out) {
    if (o.domain != "krk") return Refusal::usage("--self-play is KRK's (--domain krk)");
    for (const std::string& flag : o.given)
        if (flag == "--defender" || flag == "--baseline" || flag == "--variant")
            return Refusal::usage(fmt::format("{} does not go with --self-play", flag));
    if (o.runs != 1) return Refusal::usage("--self-play learns one run (rookie selfplay: seeds)");
    if (o.resume) return Refusal::usage("--self-play does not resume yet");
    const DomainSpec& spec = *find_domain("krk");
    const auto env = spec.parse_environment(o.environment);
    if (!env) return Refusal::usage(env.error());
    out = {.database = db,
           .size = env->board_size,
           .seeds = {o.seed},
           .games = {o.episodes.value_or(spec.train.episodes)},
           .white = settings_from(o, spec, false, o.seed),
           .threads = 1,
           .name = !o.name.empty()        ? o.name
                   : env->board_size == 8 ? fmt::format("krk-selfplay-s{}", o.seed)
                                          : fmt::format("krk-selfplay-{}x{}-s{}", env->board_size,
                                                        env->board_size, o.seed)};
    out.method = out.white->method;
    return std::nullopt;
}

std::string defender_values_text(const std::vector<std::pair<std::uint32_t, double>>& values) {
    Json out = Json::array();
    for (const auto& [k, v] : values) out.push_back({k, v});
    return out.dump();
}

std::optional<std::vector<std::pair<std::uint32_t, double>>> parse_defender_values(
    const std::string& text) {
    const Json j = Json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_array()) return std::nullopt;
    std::vector<std::pair<std::uint32_t, double>> out;
    for (const Json& e : j) {
        if (!e.is_array() || e.size() != 2 || !e[0].is_number_unsigned() || !e[1].is_number())
            return std::nullopt;
        const auto k = e[0].get<std::uint64_t>();
        const double v = e[1].get<double>();
        if (k > 0xFFFFFFFFu || !(v >= 0 && v <= krk::DefenderDrawValue)) return std::nullopt;
        out.emplace_back(std::uint32_t(k), v);
    }
    return out;
}

StoredDefender load_defender(const std::filesystem::path& path, const std::string& name) {
    auto db = store::open_for_reading(path);
    const auto row = db ? store::load_defender_policy(*db, name) : std::nullopt;
    if (!row)
        throw std::runtime_error(fmt::format("no defender '{}' in '{}'", name, path.string()));
    if (row->view_hash != krk::black_view_hash())
        throw std::runtime_error(
            fmt::format("defender '{}' learned over another view of black's relations", name));
    auto values = parse_defender_values(row->values);
    if (!values || (row->view != "relations" && row->view != "positions"))
        throw std::runtime_error(fmt::format("defender '{}' is damaged", name));
    return {.name = row->name,
            .size = row->size,
            .view = row->view == "positions" ? krk::DefenderView::Positions
                                             : krk::DefenderView::Relations,
            .values = std::move(*values),
            .holds = row->holds,
            .optimal_holds = row->optimal_holds,
            .opponent = row->opponent};
}

template <class Graph>
DefenderChoice defender_choice(const Graph& g, const StoredDefender& d) {
    if (g.size() != d.size)
        throw std::runtime_error(fmt::format("defender '{}' learned on {}x{}, not {}x{}", d.name,
                                             d.size, d.size, g.size(), g.size()));
    const krk::DefenderTables tables = krk::defender_tables(g);
    krk::LearnedDefender black(tables, {.view = d.view});
    try {
        black.set_values(d.values);
    } catch (const std::invalid_argument&) {
        throw std::runtime_error(fmt::format("defender '{}' is damaged", d.name));
    }
    return black.greedy(g);
}

template <class Graph, class P>
std::vector<typename BoardTypes<P>::Move> defender_moves(const Graph& g, const DefenderChoice& d,
                                                         const P& p) {
    const std::uint16_t chosen = d.chosen[g.id(p)];
    std::vector<typename BoardTypes<P>::Move> out;
    std::size_t step = 0;
    for (const auto m : legal_moves(p)) {
        if (m.to() == p.white_rook) {
            if (chosen & DefenderChoice::Capture) out.push_back(m);
        } else if (chosen >> step++ & 1) {
            out.push_back(m);
        }
    }
    return out;
}

template std::vector<Move> defender_moves(const PositionGraph&, const DefenderChoice&,
                                          const Position&);
template std::vector<sized::Move> defender_moves(const sized::SizedGraph&, const DefenderChoice&,
                                                 const sized::Position&);
template DefenderChoice defender_choice(const PositionGraph&, const StoredDefender&);
template DefenderChoice defender_choice(const sized::SizedGraph&, const StoredDefender&);

Json self_play_json(const SelfPlayReport& r) {
    const SelfPlayOptions& o = r.options;
    Json checkpoints = Json::array();
    for (std::size_t c = 0; c < o.games.size(); ++c) {
        Json per = Json::object();
        for (const char* k : {"white_random_draw", "white_random_forced", "optimal_holds",
                              "black_holds", "white_against_black", "cpu_seconds", "reverted",
                              "planner_holds", "white_random_means", "white_optimal"})
            per[k] = Json::array();
        for (const auto& run : r.runs) {
            const SelfPlayPoint& p = run.points[c];
            per["white_random_means"].push_back(number(p.white_random));
            per["white_random_draw"].push_back(p.white_random_draw);
            per["white_optimal"].push_back(number(p.white_optimal));
            per["white_random_forced"].push_back(p.white_random_forced);
            per["optimal_holds"].push_back(p.optimal_holds);
            per["black_holds"].push_back(p.black_holds);
            per["white_against_black"].push_back(number(p.white_against_black));
            per["cpu_seconds"].push_back(p.cpu_seconds);
            per["reverted"].push_back(p.reverted);
            per["planner_holds"].push_back(p.planner_holds);
        }
        Json point = {{"games", o.games[c]},
                      {"white_random", summary_json(r.white_random[c])},
                      {"optimal_holds_summary", summary_json(r.optimal_holds[c])},
                      {"black_share", summary_json(r.black_share[c])}};
        point.update(per);
        checkpoints.push_back(std::move(point));
    }
    Json seeds = Json::array();
    for (const auto& run : r.runs) seeds.push_back(run.seed);
    return {{"size", o.size},
            {"schedule", to_string(o.schedule)},
            {"method", learn::to_string(o.method)},
            {"white_games", o.white_games},
            {"block", o.block},
            {"defender",
             {{"view", krk::to_string(o.black.view)},
              {"alpha", o.black.alpha},
              {"epsilon", o.black.epsilon}}},
            {"seeds", std::move(seeds)},
            {"checkpoints", std::move(checkpoints)},
            {"handmade", r.handmade},
            {"games_per_second", r.games_per_second},
            {"seconds", r.seconds}};
}

}  // namespace rookie
