// The demo's summary as text: each figure beside the paper's, one aligned line each.

#include <algorithm>
#include <iterator>

#include <fmt/format.h>

#include "experiments/analysis.hpp"
#include "experiments/demo.hpp"

namespace rookie {

namespace {

using paper::Marks;

// The summary's lines: what, rookie's figure, the paper's.
class Lines {
  public:
    void operator()(std::string_view what, std::string_view rookie, std::string_view paper) {
        fmt::format_to(std::back_inserter(text_), "  {:<58} {:>24} {:>8}\n", what, rookie, paper);
    }
    void heading(std::string_view what) { (*this)(what, "", ""); }
    [[nodiscard]] const std::string& text() const { return text_; }

  private:
    std::string text_;
};

std::string four(double x) {
    return fmt::format("{:.4f}", x);
}

// "9.305 [9.220, 9.405]": a mean over seeds with its 95% bootstrap interval.
std::string with_ci(const SeedSummary& s) {
    return fmt::format("{:.3f} [{:.3f}, {:.3f}]", s.mean, s.lo, s.hi);
}

std::string settle_text(const std::vector<std::optional<long>>& near) {
    return to_text(summarize(near));
}

// "500 / 1500 / - / -": the median games to each mark over the runs (base/statistics.hpp's
// `reaching`: a run that never got there is the slowest; "-" when half of them never did).
std::string marks_text(const MarkGames& games) {
    std::string out;
    for (const auto& g : games) {
        const Reaching r = reaching(g);
        out += fmt::format("{}{}", out.empty() ? "" : " / ",
                           r.median ? fmt::format("{:.0f}", *r.median) : "-");
    }
    return out;
}

// The learned policies against the random king, and the loss split.
void render_krk_random(const DemoSummary& f, Lines& line) {
    const std::string learned = fmt::format("{}", paper::Learned);
    line("", "rookie", "paper");
    line.heading(fmt::format("KRK, white moves against the random king ({} seeds: mean [95% CI]):",
                             DemoKrkSeeds));
    line("  hand-made strategy", four(f.manual), fmt::format("{}", paper::HandMade));
    line("  hand-made strategy, worst case against perfect defence",
         fmt::format("{:.0f}", f.manual_worst_optimal), "-");
    line("  model-based (the default), 5,000 games", with_ci(f.model), learned);
    line("  ... interquartile mean / worst seed",
         fmt::format("{:.3f} / {:.3f}", f.model.iqm, f.model.worst), "-");
    line("  Q(lambda), 5,000 games, alpha 0.1 (the paper's)",
         with_ci(f.krk.at(learn::AlphaSchedule::Constant)), learned);
    line("  Q(lambda), 5,000 games, alpha 1/n", with_ci(f.krk.at(learn::AlphaSchedule::Visits)),
         learned);
    line("  the same under the shield (as rookie plays it)", with_ci(f.shielded_random), "-");
    line("  best r-space policy found (policy iteration)", four(f.best_rspace), "-");
    line("  learned from scratch (pool, afterstates), 5,000 games", with_ci(f.scratch), "-");
    line("  ... its largest draw probability of a seed / CPU a run",
         fmt::format("{:.5f} / {:.2f} s", f.scratch_draw, f.scratch_seconds), "-");
    line("  tablebase (DTM-optimal moves)", four(f.tablebase), "-");
    line("  the optimum (expectimax)", four(f.optimum), "-");
    const LossSplit split{f.optimum, f.best_rspace, f.model.mean};
    line("  representation loss: best r-space found - optimum", four(split.representation()), "-");
    line("  learning loss: model-based - best r-space found", four(split.learning()), "-");
    line("  learning loss: Q(lambda) (1/n) - best r-space found",
         four(f.krk.at(learn::AlphaSchedule::Visits).mean - f.best_rspace), "-");
}

// Against a defender that resists, and the policies learned on 6x6.
void render_krk_elsewhere(const DemoSummary& f, Lines& line) {
    line.heading("KRK, against a defender that resists (exact, the worst for each policy):");
    line(fmt::format("  Q(lambda) (1/n), bare: starts it can be made to loop, mean of {}",
                     DemoKrkSeeds),
         fmt::format("{:.0f}", f.bare_looping), "-");
    line("  the same under the shield: looping starts / mean / worst case",
         fmt::format("{:.0f} / {:.2f} / {:.0f}", f.shielded_looping, f.shielded_optimal,
                     f.shielded_worst),
         "-");
    line("  self-play, repaired, 100,000 games, bare: most looping starts of a seed",
         fmt::format("{}", f.selfplay_holds), "-");
    line("  ... against the random king", with_ci(f.selfplay), "-");
    line("  ... against the optimal defender (mean of the seeds' means)",
         fmt::format("{:.2f}", f.selfplay_optimal), "-");
    line.heading(
        fmt::format("KRK learned on 6x6 (model-based, 5,000 games, {:.1f} s for the {} runs):",
                    f.small_learning_seconds, DemoKrkSeeds));
    line("  on 6x6, against the random king", with_ci(f.small_on_own), "-");
    line("  on 8x8, no further learning (bare)", with_ci(f.small_on_8), "-");
    line("  on 12x12, no further learning (seed 101) / hand-made there",
         fmt::format("{:.3f} / {:.3f}", f.small_on_12, f.manual_12), "-");
}

void render_dqn(const DemoSummary& f, Lines& line) {
    const DqnFigures& d = f.dqn;
    line.heading(fmt::format("KRK deep-RL baseline: DQN on the board, {} games, seeds 101-{}:",
                             DqnGames, 100 + DqnSeeds));
    if (!d.skipped.empty()) return line.heading(fmt::format("  not run: {}", d.skipped));
    std::vector<double> mean, draw, seconds, looping, mates;
    MarkGames reached;
    for (const auto& r : d.runs) {
        mean.push_back(r.mean);
        draw.push_back(r.draw);
        seconds.push_back(r.seconds);
        looping.push_back(double(r.looping));
        mates.push_back(double(r.mates));
        for (std::size_t k = 0; k < Marks.size(); ++k) reached[k].push_back(r.reached[k]);
    }
    line("  starts mated with certainty / looping starts (mean of 5)",
         fmt::format("{:.0f} / {:.0f}", mean_of(mates), mean_of(looping)), "-");
    line("  draw probability / moves over the mated starts (mean of 5)",
         fmt::format("{:.3f} / {:.2f}", mean_of(draw), mean_of(mean)), "-");
    line("  learning time per run, s (exact evaluations left out)",
         fmt::format("{:.1f}", mean_of(seconds)), "-");
    line("  games to 12.07 / 10 / 9 / 8 moves: DQN (median of the runs)", marks_text(reached), "-");
    line(fmt::format("  ... model-based rQ-learning ({} seeds, checked every 500)", DemoKrkSeeds),
         marks_text(f.model_runs.reached), "-");
}

void render_small(const DemoSummary& f, Lines& line) {
    line.heading("Grid, 35 runs on 5 x 5:");
    line("  r-states / pairs", fmt::format("{} / {}", f.grid.rstates, f.grid.pairs), "2 / 3");
    line("  first trial from which the greedy policy is optimal", settle_text(f.grid.near), "-");
    line("  5 x 5 policy on 25 x 20: mean steps (optimum 15.0)", four(f.grid_big), "optimal");
    line.heading("Taxi (classic, Taxi-v3's 300 starts), 10 runs each:");
    line("  r-states / pairs", fmt::format("{} / {}", f.taxi.rstates, f.taxi.pairs), "32 / 80");
    line(fmt::format("  rQ-learning after 500 episodes (optimum {:.2f})", f.taxi.optimum),
         four(mean_of(f.taxi.final_greedy)), "-");
    line("  rQ-learning: episodes until within 2% for good", settle_text(f.taxi.near), "-");
    line("  flat Q-learning after 6,000 episodes", four(mean_of(f.flat.final_greedy)), "-");
    line("  flat Q-learning: episodes until within 2% for good", settle_text(f.flat.near), "-");
    std::vector<double> means;
    double worst_success = 1;
    for (const auto& a : f.transfer) {
        means.push_back(a.mean);
        worst_success = std::min(worst_success, a.success);
    }
    line(fmt::format("  augmented -> modified, no further learning (optimum {:.2f})",
                     f.modified_optimum),
         four(mean_of(means)), "solved");
    line("  ... its worst success rate over the 10 policies", four(worst_success), "-");
}

}  // namespace

std::string render_demo_summary(const DemoSummary& s) {
    Lines lines;
    render_krk_random(s, lines);
    render_krk_elsewhere(s, lines);
    render_dqn(s, lines);
    render_small(s, lines);
    return fmt::format(
        "\nrookie demo: the paper's experiments, exact figures (KRK: all 175,168 starts)\n\n{}"
        "\nThe report (Markdown, SVG plots, CSV): {}/report.md. The policies are in '{}': "
        "rookie policies, rookie eval --strategy learned --policy {}, rookie eval --domain taxi "
        "--policy demo-taxi-augmented-101 --variant modified.\n",
        lines.text(), DemoReportDir, s.db.string(), BestRandomPolicy);
}

}  // namespace rookie
