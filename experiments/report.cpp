// The report's output and what its sections share: number and CSV formatting, safe file
// names for names read from the database, an experiment's runs on a chart, and the choice of
// an experiment to show.

#include "experiments/report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "experiments/registry.hpp"
#include "experiments/report_sections.hpp"
#include "plot/svg.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

std::string ReportOutput::csv(std::string name, std::string content) {
    std::string link = fmt::format("[CSV]({})", name);
    file(std::move(name), std::move(content));
    return link;
}

void ReportOutput::svg(std::string name, std::string content, std::string_view alt) {
    md += fmt::format("![{}]({})\n\n", alt, name);
    file(std::move(name), std::move(content));
}

std::map<std::string, RunsBySeed> krk_baselines_by_seed(const ReportInput& in) {
    std::map<std::string, RunsBySeed> out;
    for (const auto& path : in.dbs) {
        auto db = store::open_for_reading(path);
        if (!db) continue;
        for (auto& b : store::read_baselines(*db)) {
            if (b.domain != "krk" || b.defender != "random") continue;
            RunsBySeed& runs = out[b.method];
            if (auto it = runs.find(b.seed); it == runs.end() || it->second.games < b.games)
                runs[b.seed] = std::move(b);
        }
    }
    return out;
}

const store::BaselinePoint* point_at(const store::BaselineRun& r, long games) {
    for (const auto& p : r.curve)
        if (p.games == games) return &p;
    return nullptr;
}

std::string grouped(long n) {
    std::string digits = std::to_string(n), out;
    for (std::size_t k = 0; k < digits.size(); ++k) {
        if (k && (digits.size() - k) % 3 == 0) out += ',';
        out += digits[k];
    }
    return out;
}

std::string fixed(double v, int digits) {
    return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : std::string("-");
}

std::string csv_text(std::string_view text) {
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

std::string file_name(const ReportOutput& out, std::string_view stem, std::string_view extension) {
    std::string safe;
    for (const char c : stem) {
        const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ||
                          (c == '.' && !safe.empty());  // no leading dot: no "..", no hidden file
        safe += keep ? c : '_';
    }
    auto taken = [&](const std::string& name) {
        return std::any_of(out.files.begin(), out.files.end(),
                           [&](const ReportFile& f) { return f.name == name; });
    };
    std::string name = fmt::format("{}.{}", safe, extension);
    for (int k = 2; taken(name); ++k) name = fmt::format("{}-{}.{}", safe, k, extension);
    return name;
}

void progress(const ReportInput& in, std::string_view what) {
    if (in.note) in.note(what);
}

plot::LineChart learning_chart(std::string title, std::string y_label, std::string x_label) {
    return {.title = std::move(title),
            .x_label = std::move(x_label),
            .y_label = std::move(y_label),
            .y_min = 0.0,
            .x_min = 0.0};
}

void add_runs(plot::LineChart& chart, const CurveAcross& exploring, const CurveAcross& greedy,
              const RunLabels& labels) {
    chart.bands.push_back({.label = labels.band,
                           .x = exploring.x,
                           .lo = exploring.lo,
                           .hi = exploring.hi,
                           .color = plot::colour(0)});
    chart.series.push_back({.label = labels.exploring,
                            .x = exploring.x,
                            .y = exploring.mean,
                            .color = plot::colour(0)});
    if (!greedy.x.empty())
        chart.series.push_back({.label = labels.greedy,
                                .x = greedy.x,
                                .y = greedy.mean,
                                .color = plot::colour(1),
                                .markers = true});
}

const Experiment* largest_experiment(const std::vector<Experiment>& experiments,
                                     const std::function<bool(const Environment&)>& keep) {
    const Experiment* best = nullptr;
    for (const auto& e : experiments) {
        if (e.runs.empty()) continue;
        const auto env = environment_of(e.runs[0].info);
        if (env && keep(*env) && (!best || e.runs.size() > best->runs.size())) best = &e;
    }
    return best;
}

}  // namespace rookie
