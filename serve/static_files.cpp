#include "serve/static_files.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <string_view>
#include <utility>

namespace rookie::serve {

namespace {

namespace fs = std::filesystem;

bool plain_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '_' || c == '-' || c == '/';
}

// Whether every segment of the path is plain (no "", ".", ".."; plain characters only).
bool plain_path(std::string_view path) {
    if (path.empty() || path.front() != '/' || !std::all_of(path.begin(), path.end(), plain_char))
        return false;
    std::size_t start = 1;
    while (start <= path.size()) {
        const std::size_t end = std::min(path.find('/', start), path.size());
        const std::string_view segment = path.substr(start, end - start);
        if (segment == "." || segment == ".." || (segment.empty() && end != path.size()))
            return false;
        start = end + 1;
    }
    return true;
}

std::string content_type(const fs::path& file) {
    static constexpr std::array<std::pair<std::string_view, std::string_view>, 9> types{{
        {".html", "text/html; charset=utf-8"},
        {".css", "text/css; charset=utf-8"},
        {".js", "text/javascript; charset=utf-8"},
        {".json", "application/json"},
        {".svg", "image/svg+xml"},
        {".png", "image/png"},
        {".ico", "image/x-icon"},
        {".txt", "text/plain; charset=utf-8"},
        {".md", "text/markdown; charset=utf-8"},
    }};
    const std::string ext = file.extension().string();
    for (const auto& [e, type] : types)
        if (e == ext) return std::string(type);
    return "application/octet-stream";
}

bool inside(const fs::path& root, const fs::path& file) {
    const auto [r, f] = std::mismatch(root.begin(), root.end(), file.begin(), file.end());
    return r == root.end();
}

}  // namespace

std::variant<StaticFile, Reply> static_file(const fs::path& root, const std::string& path) {
    if (!plain_path(path)) return error_reply(403, "path outside the served files: " + path);
    std::error_code ec;
    const fs::path base = fs::canonical(root, ec);
    if (ec) return error_reply(404, "no static files are served");
    fs::path file = fs::weakly_canonical(base / path.substr(1), ec);
    std::error_code missing;  // a file that is not there is a 404, not an error
    if (!ec && fs::is_directory(file, missing))
        file = fs::weakly_canonical(file / "index.html", ec);
    if (ec || !inside(base, file))
        return error_reply(403, "path outside the served files: " + path);
    if (!fs::is_regular_file(file, missing)) return error_reply(404, "no such file: " + path);
    std::ifstream in(file, std::ios::binary);
    std::ostringstream body;
    body << in.rdbuf();
    if (!in) return error_reply(404, "no such file: " + path);
    return StaticFile{body.str(), content_type(file)};
}

fs::path default_static_dir() {
    return ROOKIE_STATIC_DIR;
}

}  // namespace rookie::serve
