// The report service: the databases to read, the stored policies each domain's sections
// show, and the sections run in registry order into report.md and the files beside it.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "base/number_list.hpp"
#include "experiments/policies.hpp"
#include "experiments/registry.hpp"
#include "experiments/report.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace fs = std::filesystem;

namespace {

using PoliciesByDomain = std::map<DomainId, std::vector<store::StoredPolicy>>;

// Whether --policy keeps the policy: it names KRK policies only (every one when absent).
bool wanted(const ReportRequest& o, const Environment& env, const std::string& name) {
    return env.domain != DomainId::Krk || o.policies.empty() ||
           std::find(o.policies.begin(), o.policies.end(), name) != o.policies.end();
}

// Every stored policy the report shows, by domain and then by name, from every database. A
// policy over another r-space (or of a domain or environment this rookie does not know) is
// left out, with a note. Two databases holding one name cannot be merged: a runtime_error.
PoliciesByDomain load_policies(const std::vector<fs::path>& paths, const ReportRequest& o) {
    PoliciesByDomain out;
    std::map<std::string, fs::path> where;
    auto leave_out = [&](const std::string& name, std::string_view why) {
        if (o.note) o.note(fmt::format("leaving out '{}': {}", name, why));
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
std::optional<std::vector<fs::path>> database_paths(const ReportRequest& o, std::string& why) {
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
std::optional<std::string> missing_policy(const ReportRequest& o, const PoliciesByDomain& loaded) {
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

// --sizes: board sizes from 3 to 16, sorted, each once.
std::optional<std::vector<int>> parse_sizes(const std::optional<std::string>& text) {
    if (!text) return std::vector<int>{};
    const auto parsed = parse_number_list(*text, 3, 16);
    if (!parsed) return std::nullopt;
    std::vector<int> out(parsed->begin(), parsed->end());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

void write_file(const fs::path& file, const std::string& content) {
    std::ofstream out(file, std::ios::binary);
    out << content;
    if (!out) throw std::runtime_error(fmt::format("cannot write '{}'", file.string()));
}

// The sections of every domain, in registry order, each over its own stored policies.
ReportOutput compute_report(const ReportRequest& r, const std::vector<fs::path>& paths,
                            PoliciesByDomain policies, const std::vector<int>& sizes,
                            const std::function<void(std::string_view)>& note) {
    ReportOutput out{.md = header(paths)};
    TaskContext tasks(paths.front(), !r.note);
    for (const DomainSpec& spec : domains()) {
        ReportInput in{.db = paths.front(),
                       .dbs = paths,
                       .policies = std::move(policies[spec.id]),
                       .strategies = r.strategies,
                       .seed = r.seed,
                       .sizes = sizes,
                       .krk = &tasks.krk(),
                       .note = note};
        for (const ReportSection section : spec.report_sections) section(in, out);
    }
    return out;
}

}  // namespace

std::optional<Refusal> write_report(const ReportRequest& r) {
    const auto started = std::chrono::steady_clock::now();
    const auto sizes = parse_sizes(r.sizes);
    if (!sizes)
        return Refusal{
            fmt::format("--sizes '{}': expected A-B or A,B,C with sizes from 3 to 16", *r.sizes)};
    const fs::path dir(r.out);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        return Refusal{fmt::format("cannot create the directory '{}'", dir.string()),
                       Refusal::Kind::Data};
    std::string why;
    const auto paths = database_paths(r, why);
    if (!paths) return Refusal{why, Refusal::Kind::Data};
    PoliciesByDomain policies;
    try {
        policies = load_policies(*paths, r);
    } catch (const std::runtime_error& e) {
        return Refusal{e.what(), Refusal::Kind::Data};
    }
    if (const auto name = missing_policy(r, policies))
        return Refusal{fmt::format("no {} policy '{}' in '{}'{}", spec_of(DomainId::Krk).title,
                                   *name, paths->front().string(),
                                   paths->size() > 1 ? " or the other databases" : ""),
                       Refusal::Kind::Data};
    auto note = [&](std::string_view what) {
        if (!r.note) return;
        const std::chrono::duration<double> took = std::chrono::steady_clock::now() - started;
        r.note(fmt::format("{} ({:.1f} s)", what, took.count()));
    };
    const ReportOutput out = compute_report(r, *paths, std::move(policies), *sizes, note);
    for (const ReportFile& f : out.files) write_file(dir / f.name, f.content);
    write_file(dir / "report.md", out.md);
    note(fmt::format("wrote {}", (dir / "report.md").string()));
    return std::nullopt;
}

}  // namespace rookie
