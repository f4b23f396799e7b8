#include "app/policy_source.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "app/small_domains.hpp"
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

store::PolicyRow krk_policy_row(const std::string& name, const learn::LearnerSettings& set,
                                const std::string& defender, std::uint64_t seed,
                                std::int64_t episodes) {
    return policy_row(name, "krk", krk::rspace_names(), krk::rspace_hash(), set, defender, seed,
                      episodes);
}

store::PolicyRow policy_row(const std::string& name, const std::string& domain,
                            const std::string& rspace, const std::string& rspace_hash,
                            const learn::LearnerSettings& set, const std::string& environment,
                            std::uint64_t seed, std::int64_t episodes) {
    store::PolicyRow row;
    row.name = name;
    row.domain = domain;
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
    row.defender = environment;
    row.seed = seed;
    row.episodes = episodes;
    return row;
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

store::StoredPolicy load_krk_policy(const std::filesystem::path& path, const std::string& name) {
    auto db = store::open_for_reading(path);
    if (!db)
        throw std::runtime_error(
            fmt::format("no database '{}'; train a policy with 'rookie train'", path.string()));
    auto policy = store::load_policy(*db, name, "krk");
    if (!policy)
        throw std::runtime_error(
            name.empty()
                ? fmt::format("no KRK policy in '{}'; train one with 'rookie train'", path.string())
                : fmt::format("no policy '{}' in '{}'", name, path.string()));
    if (policy->info.domain != "krk")
        throw std::runtime_error(fmt::format("policy '{}' is a {} policy, not KRK",
                                             policy->info.name, policy->info.domain));
    if (policy->info.rspace_hash != krk::rspace_hash())
        throw std::runtime_error(fmt::format(
            "policy '{}' was learned over another r-space (version {}, this rookie's is {}); "
            "retrain it",
            policy->info.name, policy->info.rspace_hash, krk::rspace_hash()));
    return *policy;
}

bool is_flat(const store::PolicyRow& row) {
    return row.rspace.starts_with("flat:");
}

store::StoredPolicy load_small_policy(const std::filesystem::path& path, const std::string& name,
                                      const std::string& domain) {
    auto db = store::open_for_reading(path);
    if (!db)
        throw std::runtime_error(
            fmt::format("no database '{}'; train a policy with 'rookie train --domain {}'",
                        path.string(), domain));
    auto policy = store::load_policy(*db, name, domain);
    if (!policy)
        throw std::runtime_error(
            name.empty() ? fmt::format("no {} policy in '{}'; train one with 'rookie train "
                                       "--domain {}'",
                                       domain, path.string(), domain)
                         : fmt::format("no policy '{}' in '{}'", name, path.string()));
    if (policy->info.domain != domain)
        throw std::runtime_error(fmt::format("policy '{}' is a {} policy, not {}",
                                             policy->info.name, policy->info.domain, domain));
    const auto learned = SmallDomain::make(domain, policy->info.defender, is_flat(policy->info));
    if (policy->info.rspace_hash != learned->rspace_hash())
        throw std::runtime_error(fmt::format(
            "policy '{}' was learned over another r-space (version {}, this rookie's is {}); "
            "retrain it",
            policy->info.name, policy->info.rspace_hash, learned->rspace_hash()));
    return *policy;
}

std::string current_rspace_hash(const store::PolicyRow& row) {
    if (row.domain == "krk") return krk::rspace_hash();
    try {
        return SmallDomain::make(row.domain, row.defender, is_flat(row))->rspace_hash();
    } catch (const std::invalid_argument&) {
        return {};
    }
}

}  // namespace rookie
