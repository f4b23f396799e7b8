#include "board/pgn.hpp"

#include <sstream>

#include "base/utc_time.hpp"
#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"
#include "board/sized_notation.hpp"

namespace rookie {

namespace {

std::string tag(const std::string& name, const std::string& value) {
    std::string escaped;
    for (char c : value) {
        if (c == '"' || c == '\\') escaped += '\\';
        escaped += c;
    }
    return "[" + name + " \"" + escaped + "\"]\n";
}

// What differs between the boards: the Variant tag, the FEN and SAN readers.
std::string variant_of(const Position&) {
    return "";
}
std::string variant_of(const sized::Position& p) {
    return pgn_variant(p.size);
}
// A Variant tag read back must name the FEN's board; on 8x8 any is let through.
bool variant_fits(const Position&, const std::string&) {
    return true;
}
bool variant_fits(const sized::Position& p, const std::string& variant) {
    return p.size == 8 || variant.empty() || variant == pgn_variant(p.size);
}
Result<Position> read_fen(std::string_view fen, const Position*) {
    return parse_fen(fen);
}
Result<sized::Position> read_fen(std::string_view fen, const sized::Position*) {
    return sized::parse_fen(fen);
}
Result<Move> read_san(const Position& p, std::string_view san) {
    return parse_san_move(p, san);
}
Result<sized::Move> read_san(const sized::Position& p, std::string_view san) {
    return sized::parse_move(p, san);
}

template <class P, class M>
std::string write(const BasicPgnGame<P, M>& g) {
    const std::string variant = variant_of(g.start);
    std::string out = tag("Event", g.event) + tag("Site", g.site) +
                      tag("Date", g.date.empty() ? utc_now("%Y.%m.%d") : g.date) +
                      tag("Round", g.round) + tag("White", g.white) + tag("Black", g.black) +
                      tag("Result", g.result) + (variant.empty() ? "" : tag("Variant", variant)) +
                      tag("SetUp", "1") + tag("FEN", to_fen(g.start)) + "\n";
    std::vector<std::string> tokens;
    P p = g.start;
    for (std::size_t i = 0; i < g.moves.size(); ++i) {
        if (p.side_to_move == Color::White)
            tokens.push_back(std::to_string(p.fullmove_number) + ".");
        else if (i == 0)
            tokens.push_back(std::to_string(p.fullmove_number) + "...");
        tokens.push_back(to_san(p, g.moves[i]));
        p = make_move(p, g.moves[i]);
    }
    tokens.push_back(g.result);
    std::string line;
    for (const auto& t : tokens) {
        if (!line.empty() && line.size() + 1 + t.size() >= 80) {
            out += line + "\n";
            line.clear();
        }
        line += (line.empty() ? "" : " ") + t;
    }
    return out + line + "\n";
}

template <class P, class M>
Result<BasicPgnGame<P, M>> read(const std::string& text) {
    BasicPgnGame<P, M> g;
    std::istringstream in(text);
    std::string line, movetext, variant;
    bool have_fen = false;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        if (line.front() == '[') {
            const auto space = line.find(' ');
            const auto open = line.find('"');
            const auto close = line.rfind('"');
            if (space == std::string::npos || open == std::string::npos || close <= open)
                return Error{"bad tag line '" + line + "'"};
            const std::string name = line.substr(1, space - 1);
            std::string value;
            for (std::size_t i = open + 1; i < close; ++i) {
                if (line[i] == '\\' && i + 1 < close) ++i;  // \" and \\ as to_pgn escapes them
                value += line[i];
            }
            if (name == "Event") g.event = value;
            if (name == "Site") g.site = value;
            if (name == "Date") g.date = value;
            if (name == "Round") g.round = value;
            if (name == "White") g.white = value;
            if (name == "Black") g.black = value;
            if (name == "Result") g.result = value;
            if (name == "Variant") variant = value;
            if (name == "FEN") {
                const auto start = read_fen(value, &g.start);
                if (!start) return Error{"FEN tag: " + start.error()};
                g.start = *start;
                have_fen = true;
            }
            continue;
        }
        movetext += line + " ";
    }
    if (!have_fen) return Error{"no FEN tag"};
    if (!variant_fits(g.start, variant))
        return Error{"Variant tag '" + variant + "' is not the FEN's board"};
    P p = g.start;
    std::istringstream tokens(movetext);
    for (std::string t; tokens >> t;) {
        if (t == "1-0" || t == "0-1" || t == "1/2-1/2" || t == "*") break;
        if (t.back() == '.') continue;  // a move number: "12." or "12..."
        const auto move = read_san(p, t);
        if (!move) return Error{move.error()};
        g.moves.push_back(*move);
        p = make_move(p, *move);
    }
    return g;
}

}  // namespace

std::string pgn_variant(int size) {
    if (size == 8) return "";
    const std::string n = std::to_string(size);
    return n + "x" + n + "+0_fairy";
}

std::string to_pgn(const PgnGame& game) {
    return write(game);
}
std::string to_pgn(const SizedPgnGame& game) {
    return write(game);
}

Result<PgnGame> parse_pgn(const std::string& text) {
    return read<Position, Move>(text);
}
Result<SizedPgnGame> parse_sized_pgn(const std::string& text) {
    return read<sized::Position, sized::Move>(text);
}

}  // namespace rookie
