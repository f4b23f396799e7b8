#include "experiments/analysis.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <random>
#include <sstream>

#include <fmt/format.h>

#include "experiments/paper.hpp"

namespace rookie {

store::CurveRow to_row(const learn::CurvePoint& c) {
    return {c.episode,   c.mean_steps,   c.sd_steps,    c.min_steps,
            c.max_steps, c.success_rate, c.greedy_mean, c.greedy_success};
}

std::vector<store::CurveRow> to_rows(const std::vector<learn::CurvePoint>& curve) {
    std::vector<store::CurveRow> out;
    out.reserve(curve.size());
    for (const auto& c : curve) out.push_back(to_row(c));
    return out;
}

learn::CurvePoint to_point(const store::CurveRow& c) {
    return {c.episode,   c.mean_steps,   c.sd_steps,    c.min_steps,
            c.max_steps, c.success_rate, c.greedy_mean, c.greedy_success};
}

std::string rng_state(const learn::Rng& rng) {
    std::ostringstream s;
    s << rng;
    return s.str();
}

bool restore_rng(const std::string& text, learn::Rng& rng) {
    std::istringstream s(text);
    learn::Rng read;
    s >> read;
    if (!s) return false;
    rng = read;
    return true;
}

void SettleTracker::add(long episode, double greedy_mean) {
    // 1e-9: a policy exactly at the target settles despite rounding in the evaluation.
    if (greedy_mean <= target_ * (1 + tolerance_) + 1e-9) {
        if (!first_) first_ = episode;
    } else {
        first_.reset();
    }
}

std::optional<long> settles_within(const std::vector<store::CurveRow>& curve, double target,
                                   double tolerance) {
    SettleTracker t(target, tolerance);
    for (const auto& c : curve)
        if (c.greedy_mean) t.add(long(c.episode), *c.greedy_mean);
    return t.first();
}

std::optional<long> games_to_mark(const std::vector<store::CurveRow>& curve, double mark) {
    for (const auto& c : curve)
        if (c.greedy_mean && c.greedy_success && *c.greedy_mean <= mark &&
            1 - *c.greedy_success <= paper::MarkMaxDraw)
            return long(c.episode);
    return std::nullopt;
}

SettleSummary summarize(const std::vector<std::optional<long>>& firsts) {
    SettleSummary s;
    s.runs = firsts.size();
    const Reaching r = reaching(firsts);
    s.never = r.runs - r.reached;
    s.median = r.median;
    for (const auto& f : firsts)
        if (f) s.max = std::max(s.max.value_or(*f), *f);
    return s;
}

std::string to_text(const SettleSummary& s) {
    if (!s.median || !s.max) return "not reached";
    std::string out = fmt::format("median {}, at most {}", *s.median, *s.max);
    if (s.never) out += fmt::format(" ({} of {} runs never)", s.never, s.runs);
    return out;
}

std::string to_text(const Reaching& r) {
    return fmt::format("{} ({} of {} runs)",
                       r.median ? fmt::format("{:.0f}", *r.median) : "not reached", r.reached,
                       r.runs);
}

std::string default_experiment(std::string_view name) {
    auto end = name.size();
    while (end > 0 && std::isdigit(static_cast<unsigned char>(name[end - 1]))) --end;
    if (end == name.size() || end == 0) return std::string(name);
    if (name[end - 1] == '-') return std::string(name.substr(0, end - 1));
    if (end >= 2 && name[end - 1] == 's' && name[end - 2] == '-')
        return std::string(name.substr(0, end - 2));
    return std::string(name);
}

std::vector<Experiment> group_by_experiment(std::vector<store::StoredPolicy> policies) {
    std::map<std::string, Experiment> by;
    for (auto& p : policies) {
        const std::string key =
            p.info.experiment.empty() ? default_experiment(p.info.name) : p.info.experiment;
        Experiment& e = by[key];
        e.name = key;
        e.runs.push_back(std::move(p));
    }
    std::vector<Experiment> out;
    for (auto& [name, e] : by) {
        std::sort(e.runs.begin(), e.runs.end(),
                  [](const auto& a, const auto& b) { return a.info.seed < b.info.seed; });
        out.push_back(std::move(e));
    }
    return out;
}

CurveAcross across(const Experiment& e, CurveValue value) {
    std::map<long, std::vector<double>> at;
    for (const auto& r : e.runs)
        for (const auto& c : r.curve) {
            const std::optional<double> v = value == CurveValue::Exploring
                                                ? std::optional<double>(c.mean_steps)
                                                : c.greedy_mean;
            if (v) at[long(c.episode)].push_back(*v);
        }
    CurveAcross out;
    for (const auto& [episode, vs] : at) {
        if (vs.size() < e.runs.size()) continue;  // every run must have the point
        double sum = 0, lo = vs[0], hi = vs[0];
        for (double v : vs) sum += v, lo = std::min(lo, v), hi = std::max(hi, v);
        out.x.push_back(double(episode));
        out.mean.push_back(sum / double(vs.size()));
        out.lo.push_back(lo);
        out.hi.push_back(hi);
    }
    return out;
}

std::optional<double> final_greedy_mean(const Experiment& e) {
    std::vector<double> finals;
    for (const auto& r : e.runs) {
        std::optional<double> last;
        for (const auto& c : r.curve)
            if (c.greedy_mean) last = c.greedy_mean;
        if (!last) return std::nullopt;
        finals.push_back(*last);
    }
    if (finals.empty()) return std::nullopt;
    return mean_of(finals);
}

}  // namespace rookie
