#include "tests/run_command.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <sys/wait.h>
#include <unistd.h>

namespace rookie::testing {

namespace {

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

CommandResult run_command(const std::string& command, const std::string& input) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("rookie-test-" + std::to_string(getpid()) +
                                                      "-" + std::to_string(std::rand()));
    fs::create_directories(dir);
    { std::ofstream(dir / "in", std::ios::binary) << input; }
    const std::string full = command + " <'" + (dir / "in").string() + "' >'" +
                             (dir / "out").string() + "' 2>'" + (dir / "err").string() + "'";
    const int status = std::system(full.c_str());
    CommandResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(dir / "out");
    r.err = slurp(dir / "err");
    fs::remove_all(dir);
    return r;
}

std::string rookie_binary() {
    return std::string("'") + ROOKIE_BINARY + "'";
}

}  // namespace rookie::testing
