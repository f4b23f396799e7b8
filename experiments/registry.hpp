#pragma once
// The registry of learning domains: one declarative spec per domain (krk, grid, taxi), as
// Gymnasium's EnvSpec is per environment. A spec holds the domain's defaults, the environment
// options it accepts and their parsing, how to make a task (its trainer and evaluator, with
// its r-space identity), and the report sections that show it. Commands look domains up here
// and never compare domain or defender names themselves; adding a domain means adding a spec
// here and the domain's own folder.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "base/result.hpp"
#include "experiments/domain_docs.hpp"
#include "experiments/environment.hpp"
#include "experiments/task.hpp"
#include "store/policy_table.hpp"

namespace rookie {

class StrategyContext;
struct ReportInput;
struct ReportOutput;

/// One environment option of a domain, as data (OpenSpiel's GameParameters, Gymnasium's
/// kwargs): its name is the key of the stored environment (schema 9), the flag --NAME and the
/// Python keyword; the Python package reads these specs (rookie._rookie.domains()).
struct Parameter {
    std::string_view name;                  // "defender", "size", "variant"
    std::string_view default_value;         // as text: "random", "8", "5x5", "classic"
    std::string_view help;                  // one line
    std::vector<std::string_view> choices;  // empty: any text the domain's parser takes
};

/// Environment options as given on the command line; nullopt: the domain's default.
struct EnvironmentOptions {
    std::optional<std::string> defender;  // krk
    std::optional<std::string> size;      // grid: WxH
    std::optional<std::string> variant;   // taxi
    bool flat = false;                    // grid, taxi: --baseline flat
};

/// Training defaults of a domain (the command line overrides each).
struct TrainDefaults {
    long episodes = 0;
    long curve_every = 0;  // episodes per learning-curve point
    double gamma = 0;
    learn::AlphaSchedule schedule = learn::AlphaSchedule::Constant;
    learn::Method method = learn::Method::QLambda;  // the flat baseline's is one-step
    int paper_figure = 0;  // the paper's figure of its learning curve over runs
};

/// What making a task may need, built on first use: the KRK tablebase and its tables come
/// from the database (or are built in memory, with a note unless quiet).
class TaskContext {
  public:
    TaskContext(std::filesystem::path db, bool quiet);
    ~TaskContext();
    [[nodiscard]] StrategyContext& krk();
    /// The n x n tablebase (stored, or built in memory) and its game graph, for n != 8.
    struct Sized {
        sized::SizedTablebase tb;
        sized::SizedGraph graph;
        explicit Sized(sized::SizedTablebase t) : tb(std::move(t)), graph(tb) {}
    };
    [[nodiscard]] const Sized& sized_krk(int n);

  private:
    std::filesystem::path db_;
    bool quiet_;
    struct Krk;
    std::unique_ptr<Krk> krk_;
    std::map<int, std::unique_ptr<Sized>> sized_;
};

using ReportSection = void (*)(ReportInput&, ReportOutput&);

struct DomainSpec {
    DomainId id = DomainId::Krk;
    std::string_view name;           // as on the command line and in the database: "krk"
    std::string_view title;          // in messages: "KRK", "grid", "taxi"
    std::string_view description;    // one line, for help texts
    std::string_view gym_id;         // its Python environment's Gymnasium id: "KRK-v0"
    std::string_view train_command;  // how to learn a policy of it, for messages
    std::string_view unit;           // what an episode's length is counted in
    TrainDefaults train;
    /// The environment options this domain accepts, in order (the flag of each is --NAME).
    std::vector<Parameter> parameters;
    bool flat_baseline = false;  // whether --baseline flat applies
    /// The environment from the options (defaults where absent), or a one-line reason.
    std::function<Result<Environment>(const EnvironmentOptions&)> parse_environment;
    /// A task; throws std::invalid_argument with a one-line reason for an environment this
    /// rookie cannot make (a flat grid too large to tabulate, say).
    std::function<std::unique_ptr<Task>(const Environment&, TaskContext&)> make_task;
    /// The version hash of the r-space a task of this environment learns over, without
    /// making one (Task::rspace_hash gives the same).
    std::function<std::string(const Environment&)> rspace_hash;
    /// Its relations and r-actions as `rookie explain --list` prints them (experiments/
    /// domain_docs.hpp): text, or the Markdown of its generated docs page.
    std::function<std::string(DocFormat)> tables;
    /// The report's sections about this domain, in order.
    std::vector<ReportSection> report_sections;
};

/// Every domain, in the order help texts list them.
[[nodiscard]] const std::vector<DomainSpec>& domains();
[[nodiscard]] std::vector<std::string> domain_names();
/// The named domain; nullptr for a name no domain has.
[[nodiscard]] const DomainSpec* find_domain(std::string_view name);
[[nodiscard]] const DomainSpec& spec_of(DomainId id);

/// Why environment options given as flags ("--size") do not fit the domain ("--size applies
/// to --domain grid"); nullopt when they all do. --baseline is checked by flat_baseline.
[[nodiscard]] std::optional<std::string> misplaced_option(const DomainSpec& domain,
                                                          const std::vector<std::string>& given);

/// "random" or "optimal"; nullopt for anything else.
[[nodiscard]] std::optional<Defender> parse_defender(std::string_view name);
[[nodiscard]] std::vector<std::string> defender_names();

/// An environment's options by name, in its domain's order, as text ({"defender": "random",
/// "size": "8"}); the flat view is not among them (the r-space says it).
[[nodiscard]] std::vector<std::pair<std::string, std::string>> parameters_of(
    const Environment& environment);
/// The environment of `domain` with these options (its defaults for the others), or a
/// one-line reason: an option the domain does not have, or a value it refuses.
[[nodiscard]] Result<Environment> environment_from(
    const DomainSpec& domain, const std::vector<std::pair<std::string, std::string>>& options,
    bool flat = false);

/// The environment a stored policy learned in, from its environment column; a one-line reason
/// when this rookie knows no such domain or environment.
[[nodiscard]] Result<Environment> environment_of(const store::PolicyRow& row);
/// Writes the environment (and the domain) into a policy row.
void set_environment(store::PolicyRow& row, const Environment& environment);

/// The default name of a run: krk-<defender>-s<seed>, grid-<size>[-flat]-s<seed>,
/// taxi-<variant>[-flat]-s<seed>.
[[nodiscard]] std::string default_policy_name(const Environment& environment, std::uint64_t seed);

/// The r-space hash this rookie has for the row's domain (and environment, for a flat
/// policy); empty when rookie knows no such domain or environment.
[[nodiscard]] std::string current_rspace_hash(const store::PolicyRow& row);

/// The row was learned over this rookie's r-space: its hash is the current one, or an earlier
/// text of the same r-space (krk::equivalent_rspace_hashes).
[[nodiscard]] bool current_rspace(const store::PolicyRow& row);

}  // namespace rookie
