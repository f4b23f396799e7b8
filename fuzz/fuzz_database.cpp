// libFuzzer harness: opening a database file (store/rookie_db.hpp) made of arbitrary bytes.
//
// The bytes are written to a temporary file, which is opened for reading (and, when that
// succeeds, its tablebase and policies read) and then for writing. Each step either succeeds
// or throws StoreError with a one-line message; any other exception, a crash or a hang is a
// finding. A refused file, and any file opened for reading, is left byte for byte as it was.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

#include "store/policy_table.hpp"
#include "store/rookie_db.hpp"
#include "store/tablebase_table.hpp"

namespace {

namespace fs = std::filesystem;

fs::path directory() {
    static const fs::path dir = [] {
        std::string d = (fs::temp_directory_path() / "rookie-fuzz-db-XXXXXX").string();
        if (!mkdtemp(d.data())) std::abort();
        return fs::path(d);
    }();
    return dir;
}

std::string bytes_of(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void require_one_line(const rookie::store::StoreError& e) {
    if (std::string_view(e.what()).find('\n') != std::string_view::npos) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace rookie::store;
    const fs::path file = directory() / "fuzz.db";
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(file.string() + suffix);
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    std::ofstream(file, std::ios::binary) << bytes;

    try {
        if (auto db = open_for_reading(file)) {
            try {
                static_cast<void>(read_tablebase(*db));
                static_cast<void>(list_policies(*db));
                static_cast<void>(load_policy(*db, "", "krk"));
            } catch (const StoreError& e) {
                require_one_line(e);
            }
        }
    } catch (const StoreError& e) {
        require_one_line(e);
    }
    if (bytes_of(file) != bytes) std::abort();  // reading never writes

    try {
        auto db = open_for_writing(file);
    } catch (const StoreError& e) {
        require_one_line(e);
        if (bytes_of(file) != bytes) std::abort();  // a refused file is untouched
    }
    return 0;
}
