#include "app/fen_input.hpp"

#include <cstdio>
#include <iostream>

#include <fmt/format.h>

namespace rookie {

bool for_each_fen(
    const std::vector<std::string>& arguments,
    const std::function<bool(const std::string& fen, std::string_view where)>& answer) {
    bool all_good = true;
    if (!arguments.empty()) {
        for (std::size_t i = 0; i < arguments.size(); ++i)
            all_good &= answer(arguments[i], fmt::format("argument {}", i + 1));
        return all_good;
    }
    std::string line;
    for (long n = 1; std::getline(std::cin, line); ++n) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        all_good &= answer(line, fmt::format("line {}", n));
        std::fflush(stdout);
    }
    return all_good;
}

}  // namespace rookie
