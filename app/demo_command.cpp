// `rookie demo`: the paper's experiments end to end (the demo service, experiments/demo.hpp),
// all stored in rookie.db; the report written to reports/demo/; a summary beside the paper's
// figures. This file keeps the progress notes on stderr, the stop, and the report.

#include <chrono>
#include <functional>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/exit_code.hpp"
#include "app/interrupt.hpp"
#include "app/refuse.hpp"
#include "experiments/demo.hpp"
#include "store/rookie_db.hpp"

namespace rookie {

namespace {

using Clock = std::chrono::steady_clock;

// Progress on stderr: what is being done and the time so far.
class Progress {
  public:
    void operator()(std::string_view what) const {
        fmt::print(stderr, "rookie demo: {} ({:.0f} s)\n", what,
                   std::chrono::duration<double>(Clock::now() - start_).count());
    }

  private:
    Clock::time_point start_ = Clock::now();
};

}  // namespace

int run_demo(const DemoOptions& o) {
    const InterruptGuard guard;  // Ctrl-C or SIGTERM: stop, and stop the DQN children with us
    const Progress progress;
    const DemoRequest request{.db = store::database_path(std::nullopt),
                              .deep = o.deep,
                              .should_stop = [] { return InterruptGuard::interrupted(); },
                              .note = std::cref(progress)};
    DemoSummary summary;
    if (auto refused = run_demo_experiments(request, summary)) {
        // Only a stop refuses the demo; a stop after the experiments has nothing to add.
        if (!refused->message.empty()) fmt::print(stderr, "rookie demo: {}\n", refused->message);
        return guard.exit_code();
    }
    ReportRequest report;
    report.out = std::string(DemoReportDir);
    report.policies = demo_report_policies();
    if (const auto refused = write_report(report)) return refuse("demo", *refused);
    progress(fmt::format("report written to {}/report.md", DemoReportDir));
    fmt::print("{}", render_demo_summary(summary));
    return code(ExitCode::Success);
}

}  // namespace rookie
