#include "experiments/rspace_front.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <utility>

#include <fmt/format.h>

#include "base/parallel.hpp"
#include "domains/krk/learned.hpp"
#include "experiments/policies.hpp"
#include "experiments/registry.hpp"
#include "experiments/rspace.hpp"  // ending_name
#include "experiments/tablebase_source.hpp"
#include "plot/svg.hpp"

namespace rookie {

namespace {

using Json = nlohmann::ordered_json;
using krk::FrontPoint;

std::optional<Refusal> check(const RSpaceFrontOptions& o) {
    if (o.size < 3 || o.size > 16) return Refusal::usage("a board size must be 3..16");
    if (o.weights.empty()) return Refusal::usage("no weights to run");
    for (double w : o.weights)
        if (!(w >= 0 && w <= 1)) return Refusal::usage(fmt::format("weight {} is not in 0..1", w));
    for (double t : o.temperatures)
        if (!(t > 0 && std::isfinite(t)))
            return Refusal::usage(fmt::format("temperature {} is not positive", t));
    for (double e : o.mixtures)
        if (!(e >= 0 && e <= 1)) return Refusal::usage(fmt::format("share {} is not in 0..1", e));
    if (o.max_iterations < 1) return Refusal::usage("--max-iterations must be at least 1");
    if (o.patience < 0) return Refusal::usage("--patience must be at least 0");
    if (o.random_starts < 0) return Refusal::usage("--random-starts must be at least 0");
    return std::nullopt;
}

// A move policy's two exact means.
template <class Graph, class MovePolicy>
FrontPoint point_of(const Graph& g, const MovePolicy& policy) {
    const ExactEvaluation r = evaluate_exact(g, policy, Defender::Random);
    const ExactEvaluation o = evaluate_exact(g, policy, Defender::Optimal);
    return {r.mean_white_moves, o.mean_white_moves, o.forced_draw_starts};
}

// Every weight in turn from one start, each from the policy the last one kept.
template <class Tables>
RSpaceFrontStart run_start(const Tables& tables, const std::string& label,
                           const krk::RSpacePolicy& start, const RSpaceFrontOptions& o,
                           const FrontProgress& progress, std::mutex& report) {
    RSpaceFrontStart out{label, {}};
    krk::RSpacePolicy from = start;
    for (double weight : o.weights) {
        out.runs.push_back(
            krk::front_iteration(tables, from, weight, o.max_iterations, o.patience));
        from = out.runs.back().result.best;
        const std::lock_guard lock(report);
        if (progress) progress(label, out.runs.back());
    }
    return out;
}

// A learned policy's figures, bare and stochastic; `robust` the mixtures' partner.
template <class Graph, class Tables>
LearnedFrontRow learned_row(const Graph& g, const Tables& tables, const std::string& name,
                            const RSpaceFrontOptions& o, const krk::RSpacePolicy& robust) {
    const store::StoredPolicy stored = load_policy(o.database, name, spec_of(DomainId::Krk));
    const learn::QTable q = from_policy(stored);
    LearnedFrontRow row{name, point_of(g, krk::learned_policy(q, tables)), {}, {}};
    for (double t : o.temperatures)
        row.boltzmann.push_back({t, point_of(g, krk::stochastic_move_policy(
                                                    tables, krk::boltzmann_choice(tables, q, t)))});
    const auto learned = [&](std::uint32_t w) { return krk::learned_choice(q, tables, w); };
    const auto partner = [&](std::uint32_t w) { return krk::rspace_choice(tables, robust, w); };
    for (double e : o.mixtures)
        row.mixture.push_back(
            {e, point_of(g, krk::stochastic_move_policy(
                                tables, krk::mixture_choice(learned, partner, e)))});
    return row;
}

// The robust optimum: the hand-made start's run at weight 1 when there is one, else found.
template <class Tables>
krk::RSpacePolicy robust_of(const Tables& tables, const RSpaceFrontReport& r) {
    for (const auto& run : r.starts.front().runs)
        if (run.weight == 1) return run.result.best;
    return krk::optimize_rspace(tables, Defender::Optimal).best;
}

template <class P, class Graph, class Tablebase>
void run_on(const Graph& g, const Tablebase& tb, const RSpaceFrontOptions& o,
            const FrontProgress& progress, RSpaceFrontReport& out) {
    const krk::BasicKrkTables<P> tables(g, tb);
    const auto starts = rspace_starts(o.database, o.from, o.random_starts, o.seed, tables);
    out.starts.resize(starts.size());
    std::mutex report;
    parallel_for(starts.size(), o.threads, [&](std::size_t i) {
        out.starts[i] = run_start(tables, starts[i].first, starts[i].second, o, progress, report);
    });
    for (const auto& s : out.starts)
        for (const auto& run : s.runs)
            for (std::size_t k = 0; k < run.visited.size(); ++k)
                out.visited.push_back({s.start, run.weight, int(k + 1), run.visited[k]});
    std::vector<FrontPoint> points;
    for (const auto& v : out.visited) points.push_back(v.point);
    out.front = krk::pareto_front(points);
    const krk::RSpacePolicy robust = robust_of(tables, out);
    out.robust = point_of(g, krk::rspace_move_policy(tables, robust));
    out.learned.resize(o.learned.size());
    parallel_for(o.learned.size(), o.threads, [&](std::size_t i) {
        out.learned[i] = learned_row(g, tables, o.learned[i], o, robust);
    });
}

Json point_json(const FrontPoint& p) {
    return {{"random_mean", p.random_mean},
            {"optimal_mean", p.held ? Json(nullptr) : Json(p.optimal_mean)},
            {"held", p.held}};
}

// head's members, then the point's.
Json with_point(Json head, const FrontPoint& p) {
    head.update(point_json(p));
    return head;
}

Json visit_json(const FrontVisit& v) {
    return with_point({{"start", v.start}, {"weight", v.weight}, {"iteration", v.iteration}},
                      v.point);
}

std::string point_text(const FrontPoint& p) {
    return p.held ? fmt::format("{:>8.3f}  held on {} starts", p.random_mean, p.held)
                  : fmt::format("{:>8.3f}  {:>8.3f}", p.random_mean, p.optimal_mean);
}

// The points no defender holds as a series of markers (and a line), those above `cap` left out
// and counted in its label (a series with every point above it is only its legend entry).
void add_series(plot::LineChart& chart, std::string label, const std::vector<FrontPoint>& points,
                std::string color, bool line, double cap) {
    plot::Series s{.color = std::move(color), .markers = true, .line = line};
    int above = 0;
    for (const auto& p : points) {
        if (p.held) continue;
        if (p.optimal_mean > cap) {
            ++above;
            continue;
        }
        s.x.push_back(p.random_mean);
        s.y.push_back(p.optimal_mean);
    }
    s.label = above ? fmt::format("{} ({} above {:.0f})", label, above, cap) : std::move(label);
    if (!s.x.empty() || above) chart.series.push_back(std::move(s));
}

}  // namespace

std::optional<Refusal> rspace_front(const RSpaceFrontOptions& o, const FrontProgress& progress,
                                    RSpaceFrontReport& out) {
    if (auto refused = check(o)) return refused;
    out = {};
    out.size = o.size;
    out.weights = o.weights;
    const auto begun = std::chrono::steady_clock::now();
    try {
        out.handmade_random =
            on_board(o.database, o.size, o.quiet, [&](auto p, const auto& g, const auto& tb) {
                run_on<decltype(p)>(g, tb, o, progress, out);
            });
    } catch (const std::runtime_error& e) {
        return Refusal::data(e.what());
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begun).count();
    return std::nullopt;
}

std::string front_text(const RSpaceFrontReport& r) {
    std::string s = fmt::format(
        "the front of r-space policies that no defender holds, {}x{} board (exact, over every "
        "start; the hand-made strategy: {:.3f} against the random king)\n\n",
        r.size, r.size, r.handmade_random);
    s += fmt::format("  {:<34} {:>8}  {:>8}\n", "policy", "random", "optimal");
    for (std::size_t i : r.front) {
        const FrontVisit& v = r.visited[i];
        s += fmt::format("  {:<34} {}\n",
                         fmt::format("{}, weight {}, step {}", v.start, v.weight, v.iteration),
                         point_text(v.point));
    }
    s += fmt::format("  {:<34} {}\n\n", "the robust optimum", point_text(r.robust));
    for (const auto& l : r.learned) {
        s += fmt::format("  {:<34} {}\n", "learned " + l.name, point_text(l.point));
        for (const auto& b : l.boltzmann)
            s += fmt::format("  {:<34} {}\n",
                             fmt::format("  Boltzmann, temperature {}", b.parameter),
                             point_text(b.point));
        for (const auto& m : l.mixture)
            s +=
                fmt::format("  {:<34} {}\n", fmt::format("  {} of the robust optimum", m.parameter),
                            point_text(m.point));
    }
    s += fmt::format("\n{} policies evaluated from {} starts, {} on the front ({:.0f} s)\n",
                     r.visited.size(), r.starts.size(), r.front.size(), r.seconds);
    return s;
}

std::string front_svg(const RSpaceFrontReport& r) {
    plot::LineChart chart{
        .title = fmt::format("r-space policies no defender holds, {}x{}", r.size, r.size),
        .x_label = "expected white moves against the random king",
        .y_label = "against the optimal defender"};
    std::vector<FrontPoint> visited, front, learned, boltzmann, mixture;
    for (const auto& v : r.visited) visited.push_back(v.point);
    for (std::size_t i : r.front) front.push_back(r.visited[i].point);
    for (const auto& l : r.learned) {
        learned.push_back(l.point);
        for (const auto& b : l.boltzmann) boltzmann.push_back(b.point);
        for (const auto& m : l.mixture) mixture.push_back(m.point);
    }
    // Above three times the largest mean against the optimal defender of the front, the
    // robust optimum and the bare learned policies, points are left out (a stochastic policy's
    // can be in the thousands); their series says how many.
    double top = r.robust.held ? 0 : r.robust.optimal_mean;
    for (const auto* points : {&front, &learned})
        for (const auto& p : *points)
            if (!p.held) top = std::max(top, p.optimal_mean);
    const double cap = top > 0 ? 3 * top : Infinite;
    add_series(chart, "every policy evaluated", visited, "#bbbbbb", false, cap);
    add_series(chart, "the front", front, plot::colour(0), true, cap);
    add_series(chart, "learned, bare (held ones left out)", learned, plot::colour(1), false, cap);
    add_series(chart, "learned, Boltzmann", boltzmann, plot::colour(2), false, cap);
    add_series(chart, "learned, mixed (robust optimum)", mixture, plot::colour(4), false, cap);
    add_series(chart, "the robust optimum", {r.robust}, plot::colour(3), false, cap);
    // Axes from a little below the lowest point drawn, so that none sits on an axis.
    double low_x = Infinite, low_y = Infinite;
    for (const auto& s : chart.series)
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            low_x = std::min(low_x, s.x[i]);
            low_y = std::min(low_y, s.y[i]);
        }
    if (std::isfinite(low_x)) {
        chart.x_min = std::floor(low_x * 4 - 1) / 4;
        chart.y_min = std::floor(low_y - 1);
    }
    return plot::render(chart);
}

Json front_json(const RSpaceFrontReport& r) {
    Json starts = Json::array(), front = Json::array(), visited = Json::array(),
         learned = Json::array();
    for (const auto& s : r.starts) {
        Json runs = Json::array();
        for (const auto& run : s.runs)
            runs.push_back(with_point({{"weight", run.weight},
                                       {"iterations", run.result.steps.size()},
                                       {"ending", std::string(ending_name(run.result.ending))}},
                                      run.best));
        starts.push_back({{"start", s.start}, {"runs", std::move(runs)}});
    }
    for (std::size_t i : r.front) front.push_back(visit_json(r.visited[i]));
    for (const auto& v : r.visited) visited.push_back(visit_json(v));
    for (const auto& l : r.learned) {
        Json b = Json::array(), m = Json::array();
        for (const auto& x : l.boltzmann)
            b.push_back(with_point({{"temperature", x.parameter}}, x.point));
        for (const auto& x : l.mixture)
            m.push_back(with_point({{"epsilon", x.parameter}}, x.point));
        Json j = with_point({{"name", l.name}}, l.point);
        j["boltzmann"] = std::move(b);
        j["mixture"] = std::move(m);
        learned.push_back(std::move(j));
    }
    return {{"size", r.size},
            {"weights", r.weights},
            {"handmade_random", r.handmade_random},
            {"robust", point_json(r.robust)},
            {"starts", std::move(starts)},
            {"front", std::move(front)},
            {"visited", std::move(visited)},
            {"learned", std::move(learned)},
            {"seconds", r.seconds}};
}

}  // namespace rookie
