// `rookie report`: the comparison report, Markdown with SVG plots and CSV data beside it.
//
// The command checks its options, loads the stored policies and splits them by domain; each
// domain's report sections (experiments/report_sections.hpp, listed in the registry) compute
// their figures and render them, in registry order. This file writes what they produce.

#include <algorithm>
#include <charconv>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "experiments/registry.hpp"
#include "experiments/report.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace fs = std::filesystem;

namespace {

using PoliciesByDomain = std::map<DomainId, std::vector<store::StoredPolicy>>;

// Whether --policy keeps the policy: it names KRK policies only (every one when absent).
bool wanted(const ReportOptions& o, const Environment& env, const std::string& name) {
    return env.domain != DomainId::Krk || o.policies.empty() ||
           std::find(o.policies.begin(), o.policies.end(), name) != o.policies.end();
}

// Every stored policy the report shows, by domain and then by name, from every database. A
// policy over another r-space (or of a domain or environment this rookie does not know) is
// left out, with a note. Two databases holding one name cannot be merged: a runtime_error.
PoliciesByDomain load_policies(const std::vector<fs::path>& paths, const ReportOptions& o) {
    PoliciesByDomain out;
    std::map<std::string, fs::path> where;
    auto leave_out = [&](const std::string& name, std::string_view why) {
        if (!o.quiet) fmt::print(stderr, "rookie report: leaving out '{}': {}\n", name, why);
    };
    for (const fs::path& path : paths) {
        auto db = store::open_for_reading(path);
        if (!db) continue;
        for (const auto& row : store::list_policies(*db)) {
            if (!current_rspace(row)) {
                leave_out(row.name, "learned over another r-space");
                continue;
            }
            const auto env = environment_of(row);
            if (!env) {
                leave_out(row.name, env.error());
                continue;
            }
            if (!wanted(o, *env, row.name)) continue;
            const std::string key = row.domain + "/" + row.name;
            if (const auto [it, fresh] = where.try_emplace(key, path); !fresh)
                throw std::runtime_error(
                    fmt::format("policy '{}' is in both '{}' and '{}': rename one to merge them",
                                row.name, it->second.string(), path.string()));
            if (auto p = store::load_policy(*db, row.name, row.domain))
                out[env->domain].push_back(std::move(*p));
        }
    }
    for (auto& [domain, policies] : out)
        std::sort(policies.begin(), policies.end(),
                  [](const auto& a, const auto& b) { return a.info.name < b.info.name; });
    return out;
}

// The databases to read: each --db in order (the default one when none), then --db-dir's
// *.db files by name. The first holds (or gets built in memory) the tablebase.
std::optional<std::vector<fs::path>> database_paths(const ReportOptions& o, std::string& why) {
    std::vector<fs::path> out;
    for (const auto& db : o.dbs) out.push_back(store::database_path(db));
    if (o.db_dir) {
        std::error_code ec;
        std::vector<fs::path> found;
        for (const auto& entry : fs::directory_iterator(*o.db_dir, ec))
            if (entry.path().extension() == ".db") found.push_back(entry.path());
        if (ec) {
            why = fmt::format("cannot read the directory '{}': {}", *o.db_dir, ec.message());
            return std::nullopt;
        }
        if (found.empty()) {
            why = fmt::format("no .db files in '{}'", *o.db_dir);
            return std::nullopt;
        }
        std::sort(found.begin(), found.end());
        out.insert(out.end(), found.begin(), found.end());
    }
    if (out.empty()) out.push_back(store::database_path(std::nullopt));
    // Merging, a --db that is not there is a mistake (alone, it is a report without runs).
    if (out.size() > 1)
        for (const auto& db : o.dbs)
            if (!fs::exists(store::database_path(db))) {
                why = fmt::format("no database '{}' to merge", db);
                return std::nullopt;
            }
    return out;
}

// The first --policy name no loaded KRK policy has.
std::optional<std::string> missing_policy(const ReportOptions& o, const PoliciesByDomain& loaded) {
    const auto krk = loaded.find(DomainId::Krk);
    for (const auto& name : o.policies)
        if (krk == loaded.end() || std::none_of(krk->second.begin(), krk->second.end(),
                                                [&](const auto& p) { return p.info.name == name; }))
            return name;
    return std::nullopt;
}

std::string header(const std::vector<fs::path>& dbs) {
    std::string from;
    for (std::size_t i = 0; i < dbs.size() && i < 3; ++i)
        from += fmt::format("{}`{}`", i ? ", " : "", dbs[i].filename().string());
    if (dbs.size() > 3) from += fmt::format(" and {} more databases", dbs.size() - 3);
    return fmt::format(
        "# rookie report\n\nGenerated by `rookie report` from {}. Every KRK figure is exact "
        "over all 175,168 starts (white to move, the positions of the tablebase that are legal "
        "and not yet over) unless marked as the paper's protocol (100 random starts x 3 games). "
        "Plots are SVG; the data of each is in the CSV file beside it.\n\n",
        from);
}

void write(const fs::path& file, const std::string& content) {
    std::ofstream out(file, std::ios::binary);
    out << content;
    if (!out) throw std::runtime_error(fmt::format("cannot write '{}'", file.string()));
}

// "4-10" or "4,8,12": board sizes from 3 to 16, or a one-line reason.
std::optional<std::vector<int>> parse_sizes(const std::string& text, std::string& why) {
    std::vector<int> out;
    auto number = [](std::string_view s) -> std::optional<int> {
        int v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc{} || end != s.data() + s.size() || v < 3 || v > 16) return std::nullopt;
        return v;
    };
    const std::size_t dash = text.find('-');
    if (dash != std::string::npos) {
        const auto a = number(std::string_view(text).substr(0, dash));
        const auto b = number(std::string_view(text).substr(dash + 1));
        if (a && b && *a <= *b)
            for (int n = *a; n <= *b; ++n) out.push_back(n);
    } else {
        for (std::size_t start = 0; start <= text.size();) {
            const std::size_t comma = std::min(text.find(',', start), text.size());
            const auto n = number(std::string_view(text).substr(start, comma - start));
            if (!n) {
                out.clear();
                break;
            }
            out.push_back(*n);
            start = comma + 1;
        }
    }
    if (out.empty()) {
        why = fmt::format("--sizes '{}': expected A-B or A,B,C with sizes from 3 to 16", text);
        return std::nullopt;
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

}  // namespace

int run_report(const ReportOptions& o) {
    const auto started = std::chrono::steady_clock::now();
    std::vector<int> sizes;
    if (o.sizes) {
        std::string why;
        const auto parsed = parse_sizes(*o.sizes, why);
        if (!parsed) {
            fmt::print(stderr, "rookie report: {}\n", why);
            return code(ExitCode::Usage);
        }
        sizes = *parsed;
    }
    const fs::path dir(o.out);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) {
        fmt::print(stderr, "rookie report: cannot create the directory '{}'\n", dir.string());
        return code(ExitCode::Data);
    }
    std::string why;
    const auto paths = database_paths(o, why);
    if (!paths) {
        fmt::print(stderr, "rookie report: {}\n", why);
        return code(ExitCode::Data);
    }
    const fs::path& path = paths->front();
    auto note = [&](std::string_view what) {
        if (!o.quiet)
            fmt::print(
                stderr, "rookie report: {} ({:.1f} s)\n", what,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    };
    PoliciesByDomain policies;
    try {
        policies = load_policies(*paths, o);
    } catch (const std::runtime_error& e) {
        fmt::print(stderr, "rookie report: {}\n", e.what());
        return code(ExitCode::Data);
    }
    if (const auto name = missing_policy(o, policies)) {
        fmt::print(stderr, "rookie report: no {} policy '{}' in '{}'{}\n",
                   spec_of(DomainId::Krk).title, *name, path.string(),
                   paths->size() > 1 ? " or the other databases" : "");
        return code(ExitCode::Data);
    }

    ReportOutput out{.md = header(*paths)};
    TaskContext tasks(path, o.quiet);
    for (const DomainSpec& spec : domains()) {
        ReportInput in{.db = path,
                       .policies = std::move(policies[spec.id]),
                       .strategies = o.strategies,
                       .seed = o.seed,
                       .sizes = sizes,
                       .krk = &tasks.krk(),
                       .note = note};
        for (const ReportSection section : spec.report_sections) section(in, out);
    }
    for (const ReportFile& f : out.files) write(dir / f.name, f.content);
    write(dir / "report.md", out.md);
    note(fmt::format("wrote {}", (dir / "report.md").string()));
    return code(ExitCode::Success);
}

}  // namespace rookie
