#pragma once
// The page's files: a directory of the repository (serve/static/) served read-only at `/`.
// A URL path names a file under that root only: it must be made of plain segments (letters,
// digits, '.', '_', '-'; none "." or ".."), and the file it names, symlinks resolved, must lie
// inside the root. Anything else is refused before the file system is asked about it.

#include <filesystem>
#include <string>
#include <variant>

#include "serve/service.hpp"

namespace rookie::serve {

struct StaticFile {
    std::string body;
    std::string content_type;
};

/// The file under `root` that the (decoded) URL `path` names ("/" and directories: their
/// index.html), or a 403 (a path outside the files) or 404 reply.
[[nodiscard]] std::variant<StaticFile, Reply> static_file(const std::filesystem::path& root,
                                                          const std::string& path);

/// The repository's directory of static files (serve/static), as this build knows it.
[[nodiscard]] std::filesystem::path default_static_dir();

}  // namespace rookie::serve
