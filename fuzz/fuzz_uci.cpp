// libFuzzer harness: the UCI engine (play/uci_engine.hpp) fed whole sessions, one input line
// per '\n'-separated piece of the fuzz data, in-process.
//
// One engine serves every input (its tablebase is loaded and its tables are made once, before
// the fuzzing); each session starts from the same state: no search running, the default
// options, a new game, no position. After the session the engine is made to quit (as EOF does).
// Checked: every `go` handled gets exactly one `bestmove`, and every line written is one line.
// `setoption name Database` lines are skipped, so that the engine only ever opens the sample
// database ($ROOKIE_DB).

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz/sample_database.hpp"
#include "play/uci_engine.hpp"

namespace {

std::vector<std::string> written;  // guarded by the engine's output mutex
std::unique_ptr<rookie::UciEngine> engine;

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

// The first word of a line, split as the engine splits words.
std::string_view first_word(std::string_view line) {
    auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
    const auto begin = std::find_if_not(line.begin(), line.end(), space);
    const auto end = std::find_if(begin, line.end(), space);
    return line.substr(std::size_t(begin - line.begin()), std::size_t(end - begin));
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    setenv("ROOKIE_DB", rookie::fuzzing::make_sample_database().c_str(), 1);
    engine = std::make_unique<rookie::UciEngine>(
        [](const std::string& line) { written.push_back(line); });
    // One move of the learned strategy before the fuzzing starts: it tabulates every position
    // (15 s here under the sanitizers), which the engine keeps for every input after it, so
    // that -max_total_time goes to fuzzing.
    for (const char* warm : {"setoption name Strategy value learned",
                             "position fen 8/8/8/4k3/8/8/8/R3K3 w - - 0 1", "go"})
        engine->handle(warm);
    engine->quit();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    for (const char* reset :
         {"stop", "setoption name Strategy value tablebase", "setoption name Policy value <empty>",
          "setoption name Shield value progress", "debug off", "ucinewgame", "position"})
        engine->handle(reset);
    engine->quit();
    written.clear();

    const std::string_view text(reinterpret_cast<const char*>(data), size);
    std::size_t gos = 0;
    for (std::size_t at = 0; at <= text.size();) {
        const std::size_t nl = std::min(text.find('\n', at), text.size());
        const std::string_view line = text.substr(at, nl - at);
        at = nl + 1;
        if (lower(first_word(line)) == "setoption" &&
            lower(line).find("database") != std::string::npos)
            continue;
        if (first_word(line) == "go") ++gos;
        if (!engine->handle(line)) break;
    }
    engine->quit();  // EOF means quit

    std::size_t bestmoves = 0;
    for (const std::string& line : written) {
        if (line.find('\n') != std::string::npos) std::abort();
        bestmoves += line.rfind("bestmove ", 0) == 0;
    }
    if (bestmoves != gos) std::abort();
    return 0;
}
