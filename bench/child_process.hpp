#pragma once
// A child process with its stdin and stdout connected to pipes, for talking line by line to
// external engines (Stockfish's perft, UCI clients) from benchmarks and tests.

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace rookie {

class ChildProcess {
  public:
    /// Starts `argv[0]` with the given arguments; throws std::runtime_error if it cannot.
    explicit ChildProcess(const std::vector<std::string>& argv);
    ~ChildProcess();
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    /// Writes `line` and a newline to the child's stdin; false if the pipe is closed.
    bool write_line(const std::string& line);

    /// The next line of the child's stdout (without the newline), or nullopt at end of file or
    /// when nothing arrives within `timeout`.
    std::optional<std::string> read_line(std::chrono::milliseconds timeout);

    /// Closes the child's stdin and waits for it to exit; returns its exit status (or -1).
    int wait();

  private:
    pid_t pid_ = -1;
    int to_child_ = -1;
    int from_child_ = -1;
    std::string buffer_;
};

}  // namespace rookie
