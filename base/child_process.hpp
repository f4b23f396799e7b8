#pragma once
// Child processes, the one way rookie starts them: the benchmarks time Stockfish through them,
// and the tests run the real binary and external engines (Stockfish, polyglot) through them.
//
//   run_program / run_shell  run a command to its end: stdin from a string, stdout and stderr
//                            captured, the exit code or signal, an optional timeout.
//   ChildProcess(argv)       talk to a program line by line (a UCI engine): its stdin and stdout
//                            are pipes to us, its stderr is ours.
//   ChildProcess(argv, {.log = file})
//                            run a program in the background (stdin /dev/null, stdout and
//                            stderr to the file) and watch it, signal it, wait for it.
//
// argv[0] is the program's path (no PATH search; run_shell runs /bin/sh -c). Children get this
// process's environment changed by `environment` ("NAME=value" sets NAME, a bare "NAME" removes
// it), SIGPIPE at its default action and an empty signal mask, whatever this process has, and
// none of the pipes to other children (they are opened close-on-exec; descriptors this process
// opened otherwise are inherited as usual). This process ignores SIGPIPE once it
// has started a child, so that writing to a child that has exited fails instead of killing it.
// A program that cannot be started throws std::runtime_error.

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <sys/types.h>

namespace rookie {

/// How a child ended: exited with `code`, or was ended by `signal`.
struct ExitStatus {
    int code = -1;   // the exit code 0..255, or -1 when a signal ended it
    int signal = 0;  // the signal that ended it, or 0 when it exited
};

struct CommandResult {
    int exit_code = -1;      // 0..255, or -1 when a signal ended it
    int signal = 0;          // the signal that ended it (SIGKILL after a timeout), or 0
    bool timed_out = false;  // the timeout passed and the child's process group was killed
    std::string out;         // everything it wrote to stdout
    std::string err;         // and to stderr
};

inline constexpr std::chrono::milliseconds NoTimeout = std::chrono::milliseconds::max();

/// Runs `argv` with `input` on its stdin and collects its stdout and stderr until it has
/// exited and closed both (so a background grandchild that keeps them open holds this call
/// until the timeout). The child leads a new process group; after `timeout` the whole group is
/// killed with SIGKILL.
[[nodiscard]] CommandResult run_program(const std::vector<std::string>& argv,
                                        std::string_view input = {},
                                        std::chrono::milliseconds timeout = NoTimeout,
                                        const std::vector<std::string>& environment = {});

/// run_program({"/bin/sh", "-c", command}, input, timeout, environment).
[[nodiscard]] CommandResult run_shell(const std::string& command, std::string_view input = {},
                                      std::chrono::milliseconds timeout = NoTimeout,
                                      const std::vector<std::string>& environment = {});

struct ChildOptions {
    /// In the background: stdin from /dev/null, stdout and stderr to this file (created, or
    /// truncated), and nothing for write_line and read_line to talk to.
    std::optional<std::filesystem::path> log{};
    /// Changes to the child's environment: "NAME=value" sets NAME, a bare "NAME" removes it.
    std::vector<std::string> environment{};
};

/// Sends `signal` to every child started here that has not been reaped yet (to the whole
/// group of one that leads its own). Async-signal-safe: a signal handler stops the children
/// with it when this process is stopped (app/interrupt.hpp).
void signal_children(int signal) noexcept;

class ChildProcess {
  public:
    /// Starts `argv`; without options.log, with its stdin and stdout connected to this process
    /// (write_line, read_line) and its stderr inherited.
    explicit ChildProcess(const std::vector<std::string>& argv, const ChildOptions& options = {});
    /// Kills the child with SIGKILL if it is still running, and reaps it.
    ~ChildProcess();
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    /// Writes `line` and a newline to the child's stdin; false if the pipe is closed.
    bool write_line(const std::string& line);

    /// The next line of the child's stdout (without the newline, or a final "\r"), the last
    /// unterminated line at end of file, or nullopt at end of file or when nothing arrives
    /// within `timeout` (NoTimeout: wait as long as it takes).
    std::optional<std::string> read_line(std::chrono::milliseconds timeout);

    /// Closes the child's stdin, so that it reads end of file.
    void close_stdin();

    /// The child's process id (until it has been reaped, then -1).
    [[nodiscard]] pid_t pid() const { return pid_; }

    /// Whether the child is still running; reaps it, keeping its status, if it has ended.
    [[nodiscard]] bool running();

    /// Sends `signal` to the child if it is still running and waits for it to end.
    ExitStatus stop(int signal);

    /// Closes the child's stdin and waits for it to end, reading its stdout meanwhile (so that
    /// it can finish writing; read_line still returns those lines).
    ExitStatus wait_status();

    /// wait_status()'s exit code (-1 when a signal ended the child).
    int wait() { return wait_status().code; }

  private:
    void reap(int options);

    pid_t pid_ = -1;
    int to_child_ = -1;
    int from_child_ = -1;
    std::string buffer_;
    ExitStatus status_;
};

}  // namespace rookie
