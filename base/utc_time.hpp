#pragma once
// The current time in UTC, formatted: the one clock reading behind PGN dates and the database's
// timestamps.

#include <string>

namespace rookie {

/// The current UTC time through std::strftime's `format` ("%Y.%m.%d", say); at most 63
/// characters.
[[nodiscard]] std::string utc_now(const char* format);

}  // namespace rookie
