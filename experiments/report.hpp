#pragma once
// The comparison report as a list of sections, each computing its figures from the database
// and rendering Markdown with SVG plots and CSV files beside it. Sections belong to domains
// (experiments/registry.hpp); the report service (write_report) runs them in order over the
// stored policies of one or more databases and writes the files; `rookie report` calls it.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/refusal.hpp"
#include "store/policy_table.hpp"

namespace rookie {

class StrategyContext;

struct ReportInput {
    std::filesystem::path db;                    // the database the figures come from
    std::vector<std::filesystem::path> dbs;      // every database merged (db first)
    std::vector<store::StoredPolicy> policies;   // this domain's stored policies, by name
    std::vector<std::string> strategies;         // KRK built-in strategies wanted (empty: all)
    std::uint64_t seed = 1;                      // the paper's protocol and example paths
    std::vector<int> sizes;                      // KRK boards of the sizes section (empty: 4..10)
    StrategyContext* krk = nullptr;              // the KRK tablebase and its tables (KRK sections)
    std::function<void(std::string_view)> note;  // progress on stderr (may be empty)
};

struct ReportFile {
    std::string name, content;
};

/// What sections produce: Markdown in order, and the files it links to.
struct ReportOutput {
    std::string md;
    std::vector<ReportFile> files;
    void file(std::string name, std::string content) {
        files.push_back({std::move(name), std::move(content)});
    }
    /// A CSV file; returns the Markdown link to it.
    [[nodiscard]] std::string csv(std::string name, std::string content);
    /// An SVG file and the Markdown that shows it.
    void svg(std::string name, std::string content, std::string_view alt);
};

/// What `rookie report` asks for.
struct ReportRequest {
    std::string out = "reports/latest";   // the directory written (created when missing)
    std::vector<std::string> dbs;         // databases in order (none: $ROOKIE_DB, else rookie.db)
    std::optional<std::string> db_dir;    // and every *.db in it, by name
    std::vector<std::string> policies;    // KRK policies to include (default: every one stored)
    std::vector<std::string> strategies;  // built-in strategies (default: all; manual always)
    std::uint64_t seed = 1;               // the paper's protocol and the example paths
    std::optional<std::string> sizes;     // KRK boards of the sizes section: "A-B" or "A,B,C"
    std::function<void(std::string_view)> note;  // progress and policies left out (may be empty)
};

/// Computes every domain's sections over the stored policies of the databases and writes
/// report.md with its files into `out`; the first database holds (or gets built in memory)
/// the tablebase. Refused, before anything is computed, for bad sizes (usage), a directory
/// that cannot be made, a database to merge that is missing, a policy name stored in two
/// databases, or a --policy no database holds (data). Throws std::runtime_error when a file
/// cannot be written.
[[nodiscard]] std::optional<Refusal> write_report(const ReportRequest& request);

}  // namespace rookie
