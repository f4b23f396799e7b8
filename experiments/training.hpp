#pragma once
// The training service: runs of a learner in one environment, new or resumed from the
// database, learned on a thread each, checkpointed, stoppable between episodes. `rookie train`,
// `rookie demo` and any other caller go through it; they parse, call, and render.
//
//   Training t = ...;                            // from prepare_training (nothing written yet)
//   t.make_task(context);                        // KRK: tabulates every position (about 1 s)
//   t.run(should_stop, on_progress);             // learns; checkpoints every checkpoint_every
//   t.results();                                 // each run's figures and greedy assessment
//
// Every learner resumes exactly: a checkpoint stores the Q-table, the generator and, for the
// model-based learner, its model (the counts), so a run stopped at a checkpoint and resumed
// learns what it would have learned without stopping. A stop between checkpoints (SIGINT)
// writes one more checkpoint where it stopped; kill -9 loses only what followed the last one.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "experiments/analysis.hpp"
#include "experiments/policies.hpp"
#include "experiments/refusal.hpp"
#include "experiments/registry.hpp"
#include "learner/model_learning.hpp"
#include "store/database.hpp"

namespace rookie {

/// What a caller asks of the trainer (`rookie train`'s options, `rookie demo`'s experiments).
struct TrainingOptions {
    std::string domain = "krk";      // a name of the registry (experiments/registry.hpp)
    EnvironmentOptions environment;  // --defender, --size, --variant, --baseline flat
    std::vector<std::string> given;  // the environment options given, as flags
    std::optional<long> episodes;    // default: the domain's
    std::uint64_t seed = 1;
    std::string name;        // default: default_policy_name; with runs R: NAME-1 .. NAME-R
    std::string experiment;  // default: the name without its seed or run number
    double alpha = 0.1, alpha_min = 0.0, lambda = 0.9, q0 = 0.0;
    std::optional<double> gamma;          // default: the domain's
    std::optional<double> epsilon;        // default: the method's (ModelEpsilon or 0.1)
    std::optional<std::string> schedule;  // constant | visits; default: the domain's
    std::optional<std::string> method;    // qlambda | q | model; default: the domain's
    std::string prior = "handmade";       // handmade | shuffled
    bool one_step = false;                // --method q
    int runs = 1;
    long checkpoint_every = 1000;
    std::optional<long> curve_every;   // default: the domain's
    std::optional<long> assess_every;  // default: every curve point where cheap, else checkpoints
    bool resume = false;
};

/// One training run's state. The progress fields may be read while it learns.
struct TrainingRun {
    PolicyIdentity who;
    Environment environment;  // a resumed run keeps the stored one
    learn::LearnerSettings settings;
    learn::QTable q;
    std::optional<learn::RModel> model;  // the model-based learner's counts
    learn::Rng rng;
    long first = 0;  // episodes already trained (resume)
    std::atomic<long> done{0};
    std::atomic<double> recent_mean{0};
    std::atomic<std::size_t> rstates{0};
    std::vector<learn::CurvePoint> curve;  // the stored curve and this session's
    std::vector<store::CurveRow> unsaved_curve;
    double seconds = 0;  // this session's wall time, evaluations included
    // Learning time, in CPU seconds of the run's thread (so that runs learning side by side
    // are timed as if alone), the exact evaluations at checkpoints left out: before this
    // session (a resumed run's stored figure), and this session's start and evaluations.
    double earlier_learning_seconds = 0;
    std::chrono::steady_clock::time_point started;
    double started_cpu = 0, assess_seconds = 0;

    /// Learning seconds so far, this session's and the earlier ones (on the run's thread).
    [[nodiscard]] double learning_seconds() const;
};

/// A run's figures at the end of a session.
struct RunResult {
    std::string name;
    Environment environment;
    std::uint64_t seed = 0;
    long episodes = 0;
    double seconds = 0, episodes_per_second = 0;
    std::size_t rstates = 0, pairs = 0;
    std::optional<double> final_mean;  // the last curve point's steps (exploring)
    Assessment greedy;
};

/// Progress over every run, for a monitor.
struct TrainingProgress {
    long done = 0, target = 0;  // episodes this session, and to do this session
    long first = 0;             // episodes before this session, over the runs
    double seconds = 0;
    double recent_mean = 0;  // the first run's last curve point
    std::size_t rstates = 0;
};

class Training {
  public:
    Training(const DomainSpec& spec, long episodes, long curve_every, long checkpoint_every,
             std::optional<long> assess_every, store::Database& db);
    ~Training();
    Training(const Training&) = delete;
    Training& operator=(const Training&) = delete;

    [[nodiscard]] const DomainSpec& spec() const { return *spec_; }
    [[nodiscard]] long episodes() const { return episodes_; }
    [[nodiscard]] long curve_every() const { return curve_every_; }
    [[nodiscard]] const std::vector<std::unique_ptr<TrainingRun>>& runs() const { return runs_; }
    [[nodiscard]] const Task& task() const { return *task_; }

    /// Adds a new run (first) or a resumed one; every run must learn in one environment.
    std::optional<Refusal> add(std::unique_ptr<TrainingRun> run);
    /// Makes the task every run learns in (throws std::invalid_argument with a one-line reason
    /// for an environment this rookie cannot make).
    void make_task(TaskContext& context);
    /// Learns every run on its own thread up to episodes(), until `should_stop` says so
    /// (checked between episodes); `on_progress` is called about every 200 ms on the calling
    /// thread. Rethrows a run's failure (a database error at a checkpoint, say) after every
    /// run has stopped.
    void run(const std::function<bool()>& should_stop,
             const std::function<void(const TrainingProgress&)>& on_progress = {});
    /// Each run's figures, with its greedy policy assessed by the task.
    [[nodiscard]] std::vector<RunResult> results() const;
    /// With several runs, the paper's figures 3, 6 and 9: per block of episodes, the mean over
    /// the runs of the steps per episode, and the smallest and largest run (empty for one run).
    [[nodiscard]] CurveAcross curve_across() const;

  private:
    void train(TrainingRun& r, const std::function<bool()>& should_stop);
    void checkpoint(TrainingRun& r);
    [[nodiscard]] TrainingProgress progress(std::chrono::steady_clock::time_point started) const;

    const DomainSpec* spec_;
    long episodes_, curve_every_, checkpoint_every_;
    std::optional<long> assess_every_;
    store::Database& db_;
    std::unique_ptr<Task> task_;
    std::vector<std::unique_ptr<TrainingRun>> runs_;
    std::mutex db_mutex_, failure_mutex_;
    std::exception_ptr failure_;
    std::atomic<bool> stop_all_{false};
};

/// The learner's settings `o` asks for in the domain (its defaults where `o` names none; the
/// flat baseline's method one-step unless one is named; a shuffled prior fixed by `seed`).
[[nodiscard]] learn::LearnerSettings settings_from(const TrainingOptions& o, const DomainSpec& spec,
                                                   bool flat, std::uint64_t seed);

/// Whether the domain and environment `o` asks for exist, before any file is opened; the
/// refusal when not (prepare_training checks the same, and the stored runs).
[[nodiscard]] std::optional<Refusal> check_training(const TrainingOptions& o);

/// The training `o` asks for, into `out`: the domain, the environment, and every run, new or
/// resumed from `db`. Refused when a name is taken without resume, or a resumed run learned
/// elsewhere or over another r-space, or its stored state cannot be resumed. Nothing is
/// written.
[[nodiscard]] std::optional<Refusal> prepare_training(const TrainingOptions& o, store::Database& db,
                                                      std::unique_ptr<Training>& out);

}  // namespace rookie
