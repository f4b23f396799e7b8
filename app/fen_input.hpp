#pragma once
// The FENs a command reads: its arguments, or else one a line from stdin ("\r" and blank lines
// tolerated), each answered as it comes (stdout flushed after each line, so that a pipe gets
// every answer at once). `tablebase probe` on 8x8 and on n x n read them the same way.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace rookie {

/// Calls `answer(fen, where)` for each FEN ("argument 2", "line 7" say where it came from);
/// true when every answer was.
bool for_each_fen(
    const std::vector<std::string>& arguments,
    const std::function<bool(const std::string& fen, std::string_view where)>& answer);

}  // namespace rookie
