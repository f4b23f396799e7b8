#include "experiments/policies.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <map>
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

learn::QTable from_rows(const std::vector<store::QRow>& rows, double q0,
                        const learn::ActionOrder& order) {
    learn::QTable q(q0, order);
    for (const auto& r : rows) q.set(r.rstate, r.raction, {r.q, r.visits});
    return q;
}

learn::QTable from_policy(const store::StoredPolicy& policy) {
    const auto order = parse_prior(policy.info.prior);
    return from_rows(policy.q, policy.info.q0,
                     learn::ActionOrder(order ? *order : std::vector<int>{}));
}

std::string prior_text(const std::vector<int>& order) {
    if (order.empty()) return "handmade";
    std::string out = "shuffled:";
    for (std::size_t i = 0; i < order.size(); ++i)
        out += fmt::format("{}{}", i ? "," : "", order[i]);
    return out;
}

std::optional<std::vector<int>> parse_prior(std::string_view text) {
    if (text == "handmade" || text.empty()) return std::vector<int>{};
    if (!text.starts_with("shuffled:")) return std::nullopt;
    std::vector<int> out;
    std::array<bool, learn::MaxActions> seen{};
    text.remove_prefix(9);
    while (!text.empty()) {
        const auto comma = text.find(',');
        const auto item = text.substr(0, comma);
        int a = -1;
        const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), a);
        if (ec != std::errc{} || end != item.data() + item.size() || a < 0 ||
            a >= learn::MaxActions || seen[std::size_t(a)])
            return std::nullopt;
        seen[std::size_t(a)] = true;
        out.push_back(a);
        if (comma == std::string_view::npos) break;
        text.remove_prefix(comma + 1);
    }
    if (out.empty()) return std::nullopt;
    return out;
}

std::vector<int> shuffled_order(int actions, std::uint64_t seed) {
    std::vector<int> out(static_cast<std::size_t>(actions));
    for (int a = 0; a < actions; ++a) out[std::size_t(a)] = a;
    // A generator of its own, so that the learner's draws are those of the same seed's run
    // with the hand-made prior.
    learn::Rng rng(seed ^ 0x9e3779b97f4a7c15ULL);
    std::shuffle(out.begin(), out.end(), rng);
    return out;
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
    row.traces = set.method == learn::Method::QLambda;
    row.method = std::string(learn::to_string(set.method));
    row.prior = prior_text(set.order);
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

store::PolicyRow rspace_policy_row(const PolicyIdentity& who, Defender defender, int board_size) {
    Environment env;
    env.defender = defender;
    env.board_size = board_size;
    store::PolicyRow row =
        policy_row(who, env, krk::rspace_names(), krk::rspace_hash(), learn::LearnerSettings{});
    row.schedule = std::string(PolicyIterationSchedule);
    row.method = std::string(PolicyIterationSchedule);
    return row;
}

bool is_flat(const store::PolicyRow& row) {
    return row.rspace.starts_with("flat:");
}

learn::LearnerSettings settings_of(const store::PolicyRow& r) {
    learn::LearnerSettings s;
    s.alpha = r.alpha;
    s.alpha_min = r.alpha_min;
    s.schedule = learn::parse_schedule(r.schedule).value_or(learn::AlphaSchedule::Constant);
    s.gamma = r.gamma;
    s.epsilon = r.epsilon;
    s.lambda = r.lambda;
    s.method = learn::parse_method(r.method).value_or(r.traces ? learn::Method::QLambda
                                                               : learn::Method::OneStep);
    s.order = parse_prior(r.prior).value_or(std::vector<int>{});
    s.q0 = r.q0;
    return s;
}

learn::QTable rspace_policy_table(const krk::RSpacePolicy& policy) {
    learn::QTable q;
    for (const auto& [s, a] : policy) q.set(s, a, {1.0, 1});
    return q;
}

krk::RSpacePolicy rspace_policy_of(const store::StoredPolicy& policy) {
    // The largest Q among the pairs tried (visited), ties to the first in the policy's order.
    const learn::QTable q = from_policy(policy);
    std::map<krk::RState, learn::ActionMask> tried;
    for (const auto& row : policy.q)
        if (row.visits)
            tried[static_cast<krk::RState>(row.rstate)] |= learn::ActionMask{1} << row.raction;
    krk::RSpacePolicy out;
    for (const auto& [s, mask] : tried) out[s] = q.greedy(s, mask);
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
    if (!current_rspace(policy->info))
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
