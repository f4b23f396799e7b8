#pragma once
// The comparison report as a list of sections, each computing its figures from the database
// and rendering Markdown with SVG plots and CSV files beside it. Sections belong to domains
// (experiments/registry.hpp); `rookie report` runs them in order and writes the files.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "store/policy_table.hpp"

namespace rookie {

class StrategyContext;

struct ReportInput {
    std::filesystem::path db;                    // the database the figures come from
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
    /// An SVG file and the Markdown that shows it.
    void svg(std::string name, std::string content, std::string_view alt);
};

}  // namespace rookie
