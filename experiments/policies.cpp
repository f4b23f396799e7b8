#include "experiments/policies.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "experiments/analysis.hpp"
#include "experiments/registry.hpp"
#include "ractions/ractions.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

std::vector<store::QRow> to_rows(const learn::QTable& q) {
    std::vector<store::QRow> rows;
    for (const auto& [key, e] : q.sorted()) rows.push_back({key.first, key.second, e.q, e.visits});
    return rows;
}

learn::QTable from_rows(const std::vector<store::QRow>& rows, double q0) {
    learn::QTable q(q0);
    for (const auto& r : rows) q.set(r.rstate, r.raction, {r.q, r.visits});
    return q;
}

store::PolicyRow policy_row(const PolicyIdentity& who, const Environment& env,
                            const std::string& rspace, const std::string& rspace_hash,
                            const learn::LearnerSettings& set) {
    store::PolicyRow row;
    row.name = who.name;
    row.experiment = who.experiment.empty() ? default_experiment(who.name) : who.experiment;
    set_environment(row, env);
    row.rspace = rspace;
    row.rspace_hash = rspace_hash;
    row.alpha = set.alpha;
    row.alpha_min = set.alpha_min;
    row.gamma = set.gamma;
    row.epsilon = set.epsilon;
    row.lambda = set.lambda;
    row.q0 = set.q0;
    row.traces = set.traces;
    row.schedule = std::string(learn::to_string(set.schedule));
    row.seed = who.seed;
    row.episodes = who.episodes;
    return row;
}

store::PolicyRow krk_policy_row(const PolicyIdentity& who, Defender defender,
                                const learn::LearnerSettings& set) {
    Environment env;
    env.defender = defender;
    return policy_row(who, env, krk::rspace_names(), krk::rspace_hash(), set);
}

store::PolicyRow rspace_policy_row(const PolicyIdentity& who, Defender defender) {
    store::PolicyRow row = krk_policy_row(who, defender, learn::LearnerSettings{});
    row.schedule = std::string(PolicyIterationSchedule);
    return row;
}

bool is_flat(const store::PolicyRow& row) {
    return row.rspace.starts_with("flat:");
}

learn::LearnerSettings settings_of(const store::PolicyRow& r) {
    learn::LearnerSettings s;
    s.alpha = r.alpha;
    s.alpha_min = r.alpha_min;
    s.schedule =
        r.schedule == "visits" ? learn::AlphaSchedule::Visits : learn::AlphaSchedule::Constant;
    s.gamma = r.gamma;
    s.epsilon = r.epsilon;
    s.lambda = r.lambda;
    s.traces = r.traces;
    s.q0 = r.q0;
    return s;
}

learn::QTable rspace_policy_table(const krk::RSpacePolicy& policy) {
    learn::QTable q;
    for (const auto& [s, a] : policy) q.set(s, a, {1.0, 1});
    return q;
}

krk::RSpacePolicy rspace_policy_of(const store::StoredPolicy& policy) {
    krk::RSpacePolicy out;
    for (const auto& row : policy.q) out[static_cast<krk::RState>(row.rstate)] = row.raction;
    return out;
}

store::StoredPolicy load_policy(const std::filesystem::path& path, const std::string& name,
                                const DomainSpec& domain) {
    const std::string train_hint = fmt::format("'{}'", domain.train_command);
    auto db = store::open_for_reading(path);
    if (!db)
        throw std::runtime_error(
            fmt::format("no database '{}'; train a policy with {}", path.string(), train_hint));
    auto policy = store::load_policy(*db, name, std::string(domain.name));
    if (!policy)
        throw std::runtime_error(name.empty()
                                     ? fmt::format("no {} policy in '{}'; train one with {}",
                                                   domain.title, path.string(), train_hint)
                                     : fmt::format("no policy '{}' in '{}'", name, path.string()));
    if (policy->info.domain != domain.name)
        throw std::runtime_error(fmt::format("policy '{}' is a {} policy, not {}",
                                             policy->info.name, policy->info.domain, domain.title));
    const auto env = environment_of(policy->info);
    if (!env) throw std::runtime_error(env.error());
    const std::string hash = domain.rspace_hash(*env);
    if (policy->info.rspace_hash != hash)
        throw std::runtime_error(fmt::format(
            "policy '{}' was learned over another r-space (version {}, this rookie's is {}); "
            "retrain it",
            policy->info.name, policy->info.rspace_hash, hash));
    return *policy;
}

store::StoredPolicy load_krk_policy(const std::filesystem::path& path, const std::string& name) {
    return load_policy(path, name, spec_of(DomainId::Krk));
}

}  // namespace rookie
