#include "base/child_process.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <utility>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;  // POSIX has the program declare it

namespace rookie {

namespace {

// A file descriptor that closes itself.
class Fd {
  public:
    Fd() = default;
    explicit Fd(int fd) : fd_(fd) {}
    ~Fd() { reset(); }
    Fd(Fd&& other) noexcept : fd_(other.release()) {}
    Fd& operator=(Fd&& other) noexcept {
        if (this != &other) {
            reset();
            fd_ = other.release();
        }
        return *this;
    }
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;

    [[nodiscard]] int get() const { return fd_; }
    [[nodiscard]] bool open() const { return fd_ >= 0; }
    int release() { return std::exchange(fd_, -1); }
    void reset() {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
    }

  private:
    int fd_ = -1;
};

struct Pipe {
    Fd read, write;
};

[[noreturn]] void fail(const std::string& what, int error) {
    throw std::runtime_error(what + ": " + std::strerror(error));
}

// Both ends close on exec, so that no child inherits another child's pipes (a child holding
// the write end of another's stdin would keep that one from ever reading end of file).
Pipe make_pipe() {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) fail("cannot create a pipe", errno);
    return {Fd(fds[0]), Fd(fds[1])};
}

ExitStatus decode(int status) {
    if (WIFEXITED(status)) return {WEXITSTATUS(status), 0};
    if (WIFSIGNALED(status)) return {-1, WTERMSIG(status)};
    return {};
}

// This process's environment changed by `changes`: "NAME=value" sets NAME, "NAME" removes it.
std::vector<std::string> merged_environment(const std::vector<std::string>& changes) {
    std::vector<std::string> out;
    auto name = [](std::string_view entry) { return entry.substr(0, entry.find('=')); };
    for (char** e = environ; *e != nullptr; ++e) {
        const std::string_view entry(*e);
        if (std::none_of(changes.begin(), changes.end(),
                         [&](const std::string& c) { return name(c) == name(entry); }))
            out.emplace_back(entry);
    }
    for (const auto& c : changes)
        if (c.find('=') != std::string::npos) out.push_back(c);
    return out;
}

// The children that are running, for signal_children: each as kill() takes it (the pid, or
// minus it for a child that leads its own process group); 0 marks a free slot. More children
// than slots at once go untracked.
constexpr std::size_t MaxTracked = 64;
std::array<std::atomic<pid_t>, MaxTracked> tracked{};

void track(pid_t target) {
    for (auto& slot : tracked) {
        pid_t free = 0;
        if (slot.compare_exchange_strong(free, target)) return;
    }
}

void untrack(pid_t pid) {
    for (auto& slot : tracked) {
        pid_t mine = pid;
        if (slot.compare_exchange_strong(mine, 0)) return;
        mine = -pid;
        if (slot.compare_exchange_strong(mine, 0)) return;
    }
}

// A null-terminated array of pointers into `strings`, as exec takes them.
std::vector<char*> c_strings(const std::vector<std::string>& strings) {
    std::vector<char*> out;
    for (const auto& s : strings) out.push_back(const_cast<char*>(s.c_str()));
    out.push_back(nullptr);
    return out;
}

// Starts argv[0] with stdin, stdout and stderr on the descriptors `stdio` (-1: this
// process's own), this process's environment changed by `environment`, SIGPIPE at its default
// action and no signal blocked; with `own_group` the child leads a new process group.
pid_t spawn(const std::vector<std::string>& argv, const std::array<int, 3>& stdio,
            const std::vector<std::string>& environment, bool own_group) {
    if (argv.empty()) throw std::runtime_error("cannot start a child: no program given");
    // Writing to a child that has exited must fail with EPIPE, not kill us.
    std::signal(SIGPIPE, SIG_IGN);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    for (int i = 0; i < 3; ++i)
        if (stdio[std::size_t(i)] >= 0)
            posix_spawn_file_actions_adddup2(&actions, stdio[std::size_t(i)], i);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t signals;
    sigemptyset(&signals);
    posix_spawnattr_setsigmask(&attributes, &signals);
    sigaddset(&signals, SIGPIPE);
    posix_spawnattr_setsigdefault(&attributes, &signals);
    short flags = POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF;
    if (own_group) {
        flags |= POSIX_SPAWN_SETPGROUP;
        posix_spawnattr_setpgroup(&attributes, 0);
    }
    posix_spawnattr_setflags(&attributes, flags);

    const std::vector<char*> args = c_strings(argv);
    const std::vector<std::string> env = merged_environment(environment);
    const std::vector<char*> envp = c_strings(env);
    pid_t pid = -1;
    const int error = posix_spawn(&pid, args[0], &actions, &attributes, args.data(), envp.data());
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0) fail("cannot start " + argv[0], error);
    track(own_group ? -pid : pid);
    return pid;
}

ExitStatus wait_for(pid_t pid) {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) {
            untrack(pid);
            return {};
        }
    untrack(pid);
    return decode(status);
}

// Milliseconds left until `deadline` for poll(): -1 (forever) without one, at most INT_MAX.
int poll_timeout(std::optional<std::chrono::steady_clock::time_point> deadline) {
    if (!deadline) return -1;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        *deadline - std::chrono::steady_clock::now());
    return static_cast<int>(std::clamp<std::chrono::milliseconds::rep>(left.count(), 0, INT_MAX));
}

}  // namespace

void signal_children(int signal) noexcept {
    for (const auto& slot : tracked)
        if (const pid_t target = slot.load(); target != 0) kill(target, signal);
}

CommandResult run_program(const std::vector<std::string>& argv, std::string_view input,
                          std::chrono::milliseconds timeout,
                          const std::vector<std::string>& environment) {
    Pipe in = make_pipe(), out = make_pipe(), err = make_pipe();
    const pid_t pid =
        spawn(argv, {in.read.get(), out.write.get(), err.write.get()}, environment, true);
    in.read.reset();
    out.write.reset();
    err.write.reset();
    // Input goes in as the child takes it, while its output is read, so that neither side
    // waits for the other with a full pipe.
    fcntl(in.write.get(), F_SETFL, fcntl(in.write.get(), F_GETFL) | O_NONBLOCK);
    if (input.empty()) in.write.reset();

    std::optional<std::chrono::steady_clock::time_point> deadline;
    if (timeout != NoTimeout) deadline = std::chrono::steady_clock::now() + timeout;
    CommandResult r;
    // Appends what `fd` has to `text`; closes it at end of file or on an error.
    auto drain = [](Fd& fd, std::string& text) {
        char chunk[65536];
        const ssize_t n = ::read(fd.get(), chunk, sizeof chunk);
        if (n > 0) text.append(chunk, std::size_t(n));
        if (n == 0 || (n < 0 && errno != EINTR && errno != EAGAIN)) fd.reset();
    };
    while (in.write.open() || out.read.open() || err.read.open()) {
        if (deadline && std::chrono::steady_clock::now() >= *deadline) {
            r.timed_out = true;
            kill(-pid, SIGKILL);
            break;
        }
        std::array<pollfd, 3> fds = {{{in.write.get(), POLLOUT, 0},
                                      {out.read.get(), POLLIN, 0},
                                      {err.read.get(), POLLIN, 0}}};  // poll skips fd -1
        const int ready = poll(fds.data(), fds.size(), poll_timeout(deadline));
        if (ready < 0 && errno != EINTR) {
            const int error = errno;
            kill(-pid, SIGKILL);
            wait_for(pid);
            fail("cannot wait for " + argv[0], error);
        }
        if (ready <= 0) continue;
        if (fds[0].revents) {
            const ssize_t n = ::write(in.write.get(), input.data(), input.size());
            if (n > 0) input.remove_prefix(std::size_t(n));
            if ((n < 0 && errno != EINTR && errno != EAGAIN) || input.empty()) in.write.reset();
        }
        if (fds[1].revents) drain(out.read, r.out);
        if (fds[2].revents) drain(err.read, r.err);
    }
    in.write.reset();
    out.read.reset();
    err.read.reset();
    const ExitStatus status = wait_for(pid);
    r.exit_code = status.code;
    r.signal = status.signal;
    return r;
}

CommandResult run_shell(const std::string& command, std::string_view input,
                        std::chrono::milliseconds timeout,
                        const std::vector<std::string>& environment) {
    return run_program({"/bin/sh", "-c", command}, input, timeout, environment);
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const ChildOptions& options) {
    if (options.log) {
        const Fd null(::open("/dev/null", O_RDONLY | O_CLOEXEC));
        if (!null.open()) fail("cannot open /dev/null", errno);
        const Fd file(::open(options.log->c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
        if (!file.open()) fail("cannot open " + options.log->string(), errno);
        pid_ = spawn(argv, {null.get(), file.get(), file.get()}, options.environment, false);
        return;
    }
    Pipe in = make_pipe(), out = make_pipe();
    pid_ = spawn(argv, {in.read.get(), out.write.get(), -1}, options.environment, false);
    to_child_ = in.write.release();
    from_child_ = out.read.release();
}

ChildProcess::~ChildProcess() {
    if (pid_ > 0) kill(pid_, SIGKILL);
    wait_status();
}

bool ChildProcess::write_line(const std::string& line) {
    if (to_child_ < 0) return false;
    const std::string data = line + "\n";
    std::size_t done = 0;
    while (done < data.size()) {
        const ssize_t n = ::write(to_child_, data.data() + done, data.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += static_cast<std::size_t>(n);
    }
    return true;
}

std::optional<std::string> ChildProcess::read_line(std::chrono::milliseconds timeout) {
    std::optional<std::chrono::steady_clock::time_point> deadline;
    if (timeout != NoTimeout) deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        if (const auto nl = buffer_.find('\n'); nl != std::string::npos) {
            std::string line = buffer_.substr(0, nl);
            buffer_.erase(0, nl + 1);
            if (!line.empty() && line.back() == '\r') line.pop_back();
            return line;
        }
        if (from_child_ < 0) return std::nullopt;
        const int left = poll_timeout(deadline);
        if (left == 0) return std::nullopt;
        pollfd fd{from_child_, POLLIN, 0};
        const int ready = poll(&fd, 1, left);
        if (ready < 0 && errno == EINTR) continue;
        if (ready <= 0) return std::nullopt;
        char chunk[4096];
        const ssize_t n = ::read(from_child_, chunk, sizeof chunk);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            close(from_child_);
            from_child_ = -1;
            if (buffer_.empty()) return std::nullopt;
            std::string rest = std::move(buffer_);
            buffer_.clear();
            return rest;
        }
        buffer_.append(chunk, static_cast<std::size_t>(n));
    }
}

void ChildProcess::close_stdin() {
    if (to_child_ >= 0) close(to_child_);
    to_child_ = -1;
}

void ChildProcess::reap(int options) {
    if (pid_ <= 0) return;
    int status = 0;
    pid_t done = 0;
    while ((done = waitpid(pid_, &status, options)) < 0 && errno == EINTR) {
    }
    if (done == 0) return;  // WNOHANG: still running
    if (done == pid_) status_ = decode(status);
    untrack(pid_);
    pid_ = -1;
}

bool ChildProcess::running() {
    reap(WNOHANG);
    return pid_ > 0;
}

ExitStatus ChildProcess::stop(int signal) {
    if (running()) kill(pid_, signal);
    return wait_status();
}

ExitStatus ChildProcess::wait_status() {
    close_stdin();
    // Keep reading until the child has ended, so that its last words (a UCI engine's final
    // bestmove after quit) find an open pipe rather than SIGPIPE; they stay for read_line.
    while (from_child_ >= 0 && running()) {
        pollfd fd{from_child_, POLLIN, 0};
        if (poll(&fd, 1, 10) <= 0) continue;
        char chunk[4096];
        const ssize_t n = ::read(from_child_, chunk, sizeof chunk);
        if (n > 0) buffer_.append(chunk, static_cast<std::size_t>(n));
        if (n == 0 || (n < 0 && errno != EINTR)) {
            close(from_child_);
            from_child_ = -1;
        }
    }
    if (from_child_ >= 0) close(from_child_);
    from_child_ = -1;
    reap(0);
    return status_;
}

}  // namespace rookie
