// `rookie report`: the comparison report, Markdown with SVG plots and CSV data beside it. The
// report service (experiments/report.hpp) reads the databases, runs every domain's sections
// and writes the files; this prints its progress and its refusal.

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/refuse.hpp"

namespace rookie {

int run_report(const ReportOptions& o) {
    ReportRequest request = o;
    if (!o.quiet)
        request.note = [](std::string_view what) {
            fmt::print(stderr, "rookie report: {}\n", what);
        };
    if (const auto refused = write_report(request)) return refuse("report", *refused);
    return code(ExitCode::Success);
}

}  // namespace rookie
