#include "experiments/training.hpp"

#include <algorithm>
#include <exception>
#include <thread>

#include <fmt/format.h>

#include "base/stopwatch.hpp"

namespace rookie {

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

learn::LearnerSettings settings_from(const TrainingOptions& o, const DomainSpec& spec, bool flat,
                                     std::uint64_t seed) {
    learn::LearnerSettings s;
    s.alpha = o.alpha;
    s.alpha_min = o.alpha_min;
    s.schedule = o.schedule ? learn::parse_schedule(*o.schedule).value() : spec.train.schedule;
    s.gamma = o.gamma.value_or(spec.train.gamma);
    // The flat baseline is ordinary one-step Q-learning unless a method is asked for.
    s.method = o.method     ? learn::parse_method(*o.method).value()
               : o.one_step ? learn::Method::OneStep
               : flat       ? learn::Method::OneStep
                            : spec.train.method;
    s.epsilon = o.epsilon.value_or(s.method == learn::Method::Model ? learn::ModelEpsilon : 0.1);
    s.lambda = o.lambda;
    s.q0 = o.q0;
    if (o.prior == "shuffled") s.order = shuffled_order(learn::MaxActions, seed);
    return s;
}

namespace {

// A stored run to continue: refused when it learned elsewhere or over another r-space, or
// when what it stored cannot be resumed.
std::optional<Refusal> resume_run(const TrainingOptions& o, const DomainSpec& spec,
                                  const Environment& asked, const store::StoredPolicy& stored,
                                  TrainingRun& run) {
    const auto env = environment_of(stored.info);
    if (!env) return Refusal::data(env.error());
    if (env->domain == DomainId::Krk && env->defender == Defender::Policy)
        return Refusal{fmt::format(
            "policy '{}' learned by self-play, which does not resume yet (train another --name)",
            run.who.name)};
    if (env->domain != asked.domain)
        return Refusal{fmt::format("policy '{}' is a {} policy, not {}", run.who.name,
                                   stored.info.domain, spec.name)};
    // A resumed run keeps where it learned; asking for another place is a mistake.
    if (!o.given.empty() && !(*env == asked))
        return Refusal{fmt::format(
            "policy '{}' learned in {}{}; --resume keeps that (drop the option or train another "
            "--name)",
            run.who.name, env->label(), env->flat ? " (flat)" : "")};
    if (!current_rspace(stored.info))
        return Refusal::data(
            fmt::format("policy '{}' was learned over another r-space (version {}, "
                        "this rookie's is {})",
                        run.who.name, stored.info.rspace_hash, current_rspace_hash(stored.info)));
    if (!restore_rng(stored.info.rng_state, run.rng))
        return Refusal::data(
            fmt::format("policy '{}' has no generator state to resume from", run.who.name));
    if (!o.experiment.empty() && o.experiment != stored.info.experiment)
        return Refusal{fmt::format("policy '{}' belongs to experiment '{}'; --resume keeps that",
                                   run.who.name, stored.info.experiment)};
    run.environment = *env;
    run.who.seed = stored.info.seed;
    run.who.experiment = stored.info.experiment;
    run.settings = settings_of(stored.info);
    run.q = from_policy(stored);
    if (run.settings.method == learn::Method::Model) {
        if (!stored.model)
            return Refusal::data(
                fmt::format("policy '{}' learned with --method model before rookie "
                            "stored its model (schema 8): train a new policy",
                            run.who.name));
        run.model = learn::RModel::from_bytes(*stored.model, run.q.order());
        if (!run.model)
            return Refusal::data(
                fmt::format("policy '{}' has a damaged model; it cannot be resumed", run.who.name));
    }
    run.first = stored.info.episodes;
    run.earlier_learning_seconds = stored.info.learning_seconds;
    for (const auto& c : stored.curve) run.curve.push_back(to_point(c));
    return std::nullopt;
}

}  // namespace

double TrainingRun::learning_seconds() const {
    return earlier_learning_seconds + thread_cpu_seconds() - started_cpu - assess_seconds;
}

Training::Training(const DomainSpec& spec, long episodes, long curve_every, long checkpoint_every,
                   std::optional<long> assess_every, store::Database& db)
    : spec_(&spec),
      episodes_(episodes),
      curve_every_(curve_every),
      checkpoint_every_(checkpoint_every),
      assess_every_(assess_every),
      db_(db) {}

Training::~Training() = default;

std::optional<Refusal> Training::add(std::unique_ptr<TrainingRun> run) {
    // One task trains every run: resumed runs must have learned in one place.
    if (!runs_.empty() && !(run->environment == runs_[0]->environment))
        return Refusal{
            fmt::format("policies '{}' and '{}' learned in different places; "
                        "resume them one at a time",
                        runs_[0]->who.name, run->who.name)};
    run->done = run->first;
    runs_.push_back(std::move(run));
    return std::nullopt;
}

void Training::make_task(TaskContext& context) {
    task_ = spec_->make_task(runs_.at(0)->environment, context);
}

void Training::checkpoint(TrainingRun& r) {
    const std::lock_guard lock(db_mutex_);
    PolicyIdentity who = r.who;
    who.episodes = r.done.load();
    store::PolicyRow row =
        policy_row(who, r.environment, task_->rspace(), task_->rspace_hash(), r.settings);
    row.rng_state = rng_state(r.rng);
    row.learning_seconds = r.learning_seconds();
    store::save_policy(db_, row, to_rows(r.q), r.unsaved_curve,
                       r.model ? std::optional(r.model->to_bytes()) : std::nullopt);
    r.unsaved_curve.clear();
}

void Training::train(TrainingRun& r, const std::function<bool()>& should_stop) {
    learn::TrainHooks hooks;
    hooks.curve_every = curve_every_;
    // The greedy policy's evaluation: at every curve point where it is cheap, else at
    // checkpoints (a KRK evaluation costs about a second).
    hooks.assess_every =
        assess_every_.value_or(task_->cheap_assessment() ? curve_every_ : checkpoint_every_);
    hooks.assess = [&](learn::CurvePoint& c) {
        const double begun = thread_cpu_seconds();
        const Assessment a = task_->assess(r.q);
        r.assess_seconds += thread_cpu_seconds() - begun;
        c.greedy_mean = a.mean;
        c.greedy_success = a.success;
    };
    hooks.on_curve = [&](const learn::CurvePoint& c) {
        r.curve.push_back(c);
        r.unsaved_curve.push_back(to_row(c));
        r.recent_mean = c.mean_steps;
    };
    hooks.on_episode = [&](long done, const learn::EpisodeResult&) {
        r.done = done;
        r.rstates = r.model ? r.model->rstates() : r.q.rstates();
    };
    hooks.checkpoint_every = checkpoint_every_;
    hooks.on_checkpoint = [&](long) { checkpoint(r); };
    hooks.should_stop = [&] { return stop_all_.load() || (should_stop && should_stop()); };
    r.started = Clock::now();
    r.started_cpu = thread_cpu_seconds();
    const auto result = task_->train(r.q, r.settings, r.rng, r.first, episodes_, hooks, &r.model);
    r.seconds = seconds_since(r.started);
    r.done = result.episodes_done;
    checkpoint(r);
}

TrainingProgress Training::progress(Clock::time_point started) const {
    TrainingProgress p;
    for (const auto& r : runs_) {
        p.done += r->done.load() - r->first;
        p.target += std::max(0L, episodes_ - r->first);
        p.first += r->first;
    }
    p.seconds = seconds_since(started);
    p.recent_mean = runs_[0]->recent_mean.load();
    p.rstates = runs_[0]->rstates.load();
    return p;
}

void Training::run(const std::function<bool()>& should_stop,
                   const std::function<void(const TrainingProgress&)>& on_progress) {
    // A failure in a run (a database error at a checkpoint, say) stops every run; it is
    // rethrown after the join.
    auto guarded = [&](TrainingRun& r) {
        try {
            train(r, should_stop);
        } catch (...) {
            const std::lock_guard lock(failure_mutex_);
            if (!failure_) failure_ = std::current_exception();
            stop_all_ = true;
        }
    };
    const auto started = Clock::now();
    std::vector<std::thread> threads;
    for (auto& r : runs_) threads.emplace_back([&guarded, &r] { guarded(*r); });
    for (bool running = true; running;) {
        running = false;
        for (const auto& r : runs_)
            running |= r->done.load() < episodes_ && !stop_all_ && !(should_stop && should_stop());
        if (on_progress) on_progress(progress(started));
        if (running) std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    for (auto& t : threads) t.join();
    if (failure_) std::rethrow_exception(failure_);
}

CurveAcross Training::curve_across() const {
    if (runs_.size() < 2) return {};
    Experiment all;
    for (const auto& r : runs_) all.runs.push_back({{}, {}, to_rows(r->curve), {}});
    return across(all, CurveValue::Exploring);
}

std::vector<RunResult> Training::results() const {
    std::vector<RunResult> out;
    for (const auto& r : runs_) {
        const long trained = r->done.load() - r->first;
        out.push_back({r->who.name, r->environment, r->who.seed, r->done.load(), r->seconds,
                       r->seconds > 0 ? double(trained) / r->seconds : 0, r->q.rstates(),
                       r->q.pairs(),
                       r->curve.empty() ? std::nullopt : std::optional(r->curve.back().mean_steps),
                       task_->assess(r->q)});
    }
    return out;
}

namespace {

// The domain and environment `o` asks for, or why not.
std::optional<Refusal> resolve(const TrainingOptions& o, const DomainSpec*& spec,
                               std::optional<Environment>& environment) {
    spec = find_domain(o.domain);
    if (!spec) return Refusal{fmt::format("unknown domain '{}'", o.domain)};
    if (auto misplaced = misplaced_option(*spec, o.given)) return Refusal{*misplaced};
    if (o.method && !learn::parse_method(*o.method))
        return Refusal{fmt::format("unknown method '{}' (qlambda, q or model)", *o.method)};
    if (o.schedule && !learn::parse_schedule(*o.schedule))
        return Refusal{
            fmt::format("unknown alpha schedule '{}' (constant or visits)", *o.schedule)};
    if (const auto priors = prior_names();
        std::find(priors.begin(), priors.end(), o.prior) == priors.end())
        return Refusal{fmt::format("unknown prior '{}' (handmade or shuffled)", o.prior)};
    if (o.one_step && o.method && *o.method != "q")
        return Refusal{
            fmt::format("--one-step is --method q; it contradicts --method {}", *o.method)};
    if (o.environment.flat && !spec->flat_baseline)
        return Refusal{
            fmt::format("--baseline flat is for the grid and taxi domains, not {}", spec->name)};
    const auto env = spec->parse_environment(o.environment);
    if (!env) return Refusal{env.error()};
    environment = *env;
    return std::nullopt;
}

}  // namespace

std::optional<Refusal> check_training(const TrainingOptions& o) {
    const DomainSpec* spec = nullptr;
    std::optional<Environment> env;
    return resolve(o, spec, env);
}

std::optional<Refusal> prepare_training(const TrainingOptions& o, store::Database& db,
                                        std::unique_ptr<Training>& out) {
    const DomainSpec* spec = nullptr;
    std::optional<Environment> env;
    if (auto refused = resolve(o, spec, env)) return refused;
    auto training = std::make_unique<Training>(*spec, o.episodes.value_or(spec->train.episodes),
                                               o.curve_every.value_or(spec->train.curve_every),
                                               o.checkpoint_every, o.assess_every, db);
    const std::string base = !o.name.empty() ? o.name : default_policy_name(*env, o.seed);
    for (int i = 0; i < o.runs; ++i) {
        auto run = std::make_unique<TrainingRun>();
        run->who.name = o.runs == 1 ? base : fmt::format("{}-{}", base, i + 1);
        run->who.seed = o.seed + static_cast<std::uint64_t>(i);
        run->who.experiment = !o.experiment.empty() ? o.experiment
                              : o.runs > 1          ? base
                                                    : default_experiment(base);
        const auto existing = store::load_policy(db, run->who.name, std::string(spec->name));
        if (existing && !o.resume)
            return Refusal{
                fmt::format("policy '{}' exists; use --resume to continue it or another --name",
                            run->who.name)};
        if (!existing && o.resume)
            return Refusal{fmt::format("no policy '{}' to resume", run->who.name)};
        if (existing) {
            if (auto refused = resume_run(o, *spec, *env, *existing, *run)) return refused;
        } else {
            run->environment = *env;
            run->settings = settings_from(o, *spec, env->flat, run->who.seed);
            run->q = learn::QTable(run->settings.q0, learn::ActionOrder(run->settings.order));
            run->rng.seed(run->who.seed);
        }
        if (auto refused = training->add(std::move(run))) return refused;
    }
    out = std::move(training);
    return std::nullopt;
}

}  // namespace rookie
