#include "plot/svg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <fmt/format.h>

namespace rookie::plot {

// Callers write these with designated initialisers (svg.hpp).
static_assert(std::is_aggregate_v<Series> && std::is_aggregate_v<Band> &&
              std::is_aggregate_v<Reference> && std::is_aggregate_v<LineChart> &&
              std::is_aggregate_v<BarGroup> && std::is_aggregate_v<BarChart> &&
              std::is_aggregate_v<GridPicture> && std::is_aggregate_v<BoardPicture>);

namespace {

constexpr double Width = 720, Height = 400;
constexpr double Left = 70, Right = 20, Top = 40, Bottom = 55;

std::string number(double v) {
    // Short, locale-free coordinates.
    std::string s = fmt::format("{:.2f}", v);
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s == "-0" ? "0" : s;
}

std::string tick_label(double v, double step) {
    const int decimals = step >= 1 ? 0 : int(std::ceil(-std::log10(step) - 1e-9));
    return fmt::format("{:.{}f}", v, std::max(0, decimals));
}

struct Range {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v) {
        if (!std::isfinite(v)) return;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    void settle() {
        if (!std::isfinite(lo)) lo = 0, hi = 1;
        if (hi - lo < 1e-12) lo -= 0.5, hi += 0.5;
    }
};

std::string header(double w, double h, std::string_view title) {
    return fmt::format(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 "
        "{0} {1}\" font-family=\"sans-serif\" font-size=\"12\">\n"
        "<rect width=\"{0}\" height=\"{1}\" fill=\"#ffffff\"/>\n"
        "<text x=\"{2}\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">{3}</text>\n",
        number(w), number(h), number(w / 2), escape(title));
}

// Axes with ticks and labels for the plot area; returns the SVG and fills the scales.
struct Frame {
    Range x, y;
    double sx(double v) const { return Left + (v - x.lo) / (x.hi - x.lo) * (Width - Left - Right); }
    double sy(double v) const {
        return Height - Bottom - (v - y.lo) / (y.hi - y.lo) * (Height - Top - Bottom);
    }
};

std::string axes(const Frame& f, std::string_view x_label, std::string_view y_label, bool x_ticks) {
    std::string out;
    const double x0 = Left, x1 = Width - Right, y0 = Height - Bottom, y1 = Top;
    out += fmt::format("<g stroke=\"#cccccc\" stroke-width=\"1\">\n");
    const auto yt = nice_ticks(f.y.lo, f.y.hi);
    const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
    for (double t : yt)
        out += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>\n", number(x0),
                           number(f.sy(t)), number(x1), number(f.sy(t)));
    out += "</g>\n";
    out += fmt::format(
        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#333333\"/>\n",
        number(x0), number(y1), number(x1 - x0), number(y0 - y1));
    for (double t : yt)
        out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n",
                           number(x0 - 6), number(f.sy(t) + 4), tick_label(t, ystep));
    if (x_ticks) {
        const auto xt = nice_ticks(f.x.lo, f.x.hi, 8);
        const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1;
        for (double t : xt)
            out += fmt::format(
                "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#333333\"/>\n"
                "<text x=\"{0}\" y=\"{3}\" text-anchor=\"middle\">{4}</text>\n",
                number(f.sx(t)), number(y0), number(y0 + 5), number(y0 + 18), tick_label(t, xstep));
    }
    out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
                       number((x0 + x1) / 2), number(Height - 12), escape(x_label));
    out += fmt::format(
        "<text x=\"16\" y=\"{0}\" text-anchor=\"middle\" transform=\"rotate(-90 16 {0})\">{1}"
        "</text>\n",
        number((y0 + y1) / 2), escape(y_label));
    return out;
}

// The legend under the chart, below the x axis's label, in rows of two keys, so that it never
// covers the data; `height` becomes the canvas's height with it.
std::string legend(const std::vector<std::pair<std::string, std::string>>& entries,
                   double& height) {
    constexpr int PerRow = 2;
    constexpr double Column = (Width - Left - Right) / PerRow;
    std::string out;
    int k = 0;
    for (const auto& [label, style] : entries) {
        if (label.empty()) continue;
        const double x = Left + Column * (k % PerRow), y = Height + 4 + 16.0 * (k / PerRow);
        out += fmt::format(
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" {}/>\n<text x=\"{}\" "
            "y=\"{}\">{}</text>\n",
            number(x), number(y), number(x + 24), number(y), style, number(x + 30), number(y + 4),
            escape(label));
        ++k;
    }
    height = Height + (k > 0 ? 16.0 * ((k + PerRow - 1) / PerRow) + 4 : 0);
    return out;
}

// A chart's document: the header for its height (with the legend), the body, the legend.
std::string document(std::string_view title, const std::string& body,
                     const std::vector<std::pair<std::string, std::string>>& keys) {
    double height = Height;
    const std::string key = legend(keys, height);
    return header(Width, height, title) + body + key + "</svg>\n";
}

}  // namespace

std::string escape(std::string_view text) {
    std::string out;
    for (char c : text) switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&apos;";
                break;
            default:
                out += c;
        }
    return out;
}

std::vector<double> nice_ticks(double lo, double hi, int count) {
    if (!std::isfinite(lo) || !std::isfinite(hi) || hi <= lo) return {lo};
    const double raw = (hi - lo) / std::max(1, count);
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    double step = power;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * power >= raw) {
            step = m * power;
            break;
        }
    std::vector<double> out;
    const double first = std::ceil(lo / step - 1e-9) * step;
    for (int k = 0; k <= 4 * count + 4; ++k) {  // bounded: step may be below t's precision
        const double t = first + k * step;
        if (t > hi + step * 1e-9) break;
        out.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
    }
    return out;
}

std::string colour(std::size_t i) {
    static const char* palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                    "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};
    return palette[i % std::size(palette)];
}

std::string render(const LineChart& c) {
    Frame f;
    for (const auto& s : c.series) {
        for (double v : s.x) f.x.add(v);
        for (double v : s.y) f.y.add(v);
    }
    for (const auto& b : c.bands) {
        for (double v : b.x) f.x.add(v);
        for (double v : b.lo) f.y.add(v);
        for (double v : b.hi) f.y.add(v);
    }
    for (const auto& r : c.references) f.y.add(r.y);
    if (c.x_min) f.x.lo = *c.x_min;
    if (c.x_max) f.x.hi = *c.x_max;
    if (c.y_min) f.y.lo = *c.y_min;
    if (c.y_max) f.y.hi = *c.y_max;
    f.x.settle();
    f.y.settle();
    auto clampy = [&](double v) { return std::clamp(v, f.y.lo, f.y.hi); };
    auto inside = [&](double x) { return x >= f.x.lo - 1e-9 && x <= f.x.hi + 1e-9; };

    std::string out = axes(f, c.x_label, c.y_label, true);
    std::vector<std::pair<std::string, std::string>> keys;
    for (const auto& b : c.bands) {
        std::string points;
        for (std::size_t i = 0; i < b.x.size(); ++i)
            if (std::isfinite(b.hi[i]) && inside(b.x[i]))
                points +=
                    fmt::format("{},{} ", number(f.sx(b.x[i])), number(f.sy(clampy(b.hi[i]))));
        for (std::size_t i = b.x.size(); i-- > 0;)
            if (std::isfinite(b.lo[i]) && inside(b.x[i]))
                points +=
                    fmt::format("{},{} ", number(f.sx(b.x[i])), number(f.sy(clampy(b.lo[i]))));
        if (!points.empty()) points.pop_back();
        out += fmt::format(
            "<polygon points=\"{}\" fill=\"{}\" fill-opacity=\"0.2\" stroke=\"none\"/>\n", points,
            b.color);
        keys.push_back(
            {b.label,
             fmt::format("stroke=\"{}\" stroke-width=\"8\" stroke-opacity=\"0.2\"", b.color)});
    }
    for (const auto& r : c.references) {
        out += fmt::format(
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-dasharray=\"6 "
            "4\"/>\n",
            number(Left), number(f.sy(clampy(r.y))), number(Width - Right),
            number(f.sy(clampy(r.y))), r.color);
        keys.push_back({r.label, fmt::format("stroke=\"{}\" stroke-dasharray=\"6 4\"", r.color)});
    }
    for (const auto& s : c.series) {
        std::string points;
        for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
            if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && inside(s.x[i]))
                points += fmt::format("{},{} ", number(f.sx(s.x[i])), number(f.sy(clampy(s.y[i]))));
        if (!points.empty()) points.pop_back();
        // A series of one point (a method with one checkpoint) is a marker, not a curve.
        const bool single = std::count(points.begin(), points.end(), ' ') == 0 && !points.empty();
        if (s.line && !points.empty() && !single)
            out += fmt::format(
                "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.8\"{}/>\n",
                points, s.color, s.dashed ? " stroke-dasharray=\"4 3\"" : "");
        if (s.markers || single)
            for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
                if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && inside(s.x[i]))
                    out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"3\" fill=\"{}\"/>\n",
                                       number(f.sx(s.x[i])), number(f.sy(clampy(s.y[i]))), s.color);
        keys.push_back(
            {s.label, fmt::format("stroke=\"{}\" stroke-width=\"{}\"{}", s.color, s.line ? 2 : 6,
                                  s.dashed ? " stroke-dasharray=\"4 3\"" : "")});
    }
    return document(c.title, out, keys);
}

std::string render(const BarChart& c) {
    Frame f;
    f.y.add(0);
    for (const auto& g : c.groups)
        for (double v : g.values) f.y.add(v);
    f.y.settle();
    f.y.hi *= 1.05;
    f.x.lo = 0;
    f.x.hi = double(std::max<std::size_t>(1, c.categories.size()));
    std::string out = axes(f, c.x_label, c.y_label, false);
    const double slot = (Width - Left - Right) / f.x.hi;
    const double bar = slot * 0.8 / double(std::max<std::size_t>(1, c.groups.size()));
    std::vector<std::pair<std::string, std::string>> keys;
    for (std::size_t g = 0; g < c.groups.size(); ++g) {
        const auto& group = c.groups[g];
        for (std::size_t i = 0; i < group.values.size() && i < c.categories.size(); ++i) {
            const double v = std::isfinite(group.values[i]) ? group.values[i] : 0;
            const double x = Left + slot * double(i) + slot * 0.1 + bar * double(g);
            out += fmt::format(
                "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"><title>{}: {}"
                "</title></rect>\n",
                number(x), number(f.sy(v)), number(bar), number(f.sy(0) - f.sy(v)), group.color,
                escape(c.categories[i]), escape(fmt::format("{}", v)));
        }
        keys.push_back({group.label, fmt::format("stroke=\"{}\" stroke-width=\"8\"", group.color)});
    }
    for (std::size_t i = 0; i < c.categories.size(); ++i)
        out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
                           number(Left + slot * (double(i) + 0.5)), number(Height - Bottom + 16),
                           escape(c.categories[i]));
    return document(c.title, out, keys);
}

std::string render(const GridPicture& p) {
    const double cell = std::clamp(560.0 / std::max(p.cols, p.rows), 12.0, 80.0);
    const double ox = 20, oy = 40;
    const double w = ox * 2 + cell * p.cols,
                 h = oy + 20 + cell * p.rows + 16 * double(p.paths.size());
    std::string out = header(w, h, p.title);
    auto cx = [&](double col) { return ox + cell * (col + 0.5); };
    auto cy = [&](double row) { return oy + cell * (row + 0.5); };
    out += "<g stroke=\"#dddddd\">\n";
    for (int r = 0; r <= p.rows; ++r)
        out +=
            fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>\n", number(ox),
                        number(oy + cell * r), number(ox + cell * p.cols), number(oy + cell * r));
    for (int c = 0; c <= p.cols; ++c)
        out +=
            fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>\n", number(ox + cell * c),
                        number(oy), number(ox + cell * c), number(oy + cell * p.rows));
    out += "</g>\n";
    out += fmt::format(
        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#000000\" "
        "stroke-width=\"3\"/>\n",
        number(ox), number(oy), number(cell * p.cols), number(cell * p.rows));
    for (const auto& wall : p.walls)
        out += fmt::format(
            "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#000000\" "
            "stroke-width=\"4\"/>\n",
            number(ox + cell * (wall.col + 1)), number(oy + cell * wall.row),
            number(oy + cell * (wall.row + 1)));
    for (const auto& m : p.marks)
        out += fmt::format(
            "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"{}\" "
            "fill=\"{}\">{}</text>\n",
            number(cx(m.col)), number(cy(m.row) + cell * 0.15), number(std::max(10.0, cell * 0.4)),
            m.color, escape(m.text));
    double ly = oy + cell * p.rows + 18;
    for (std::size_t i = 0; i < p.paths.size(); ++i) {
        const auto& path = p.paths[i];
        // Each path slightly offset, so that paths over the same cells stay apart.
        const double off = (double(i) - double(p.paths.size() - 1) / 2) * std::min(3.0, cell / 12);
        std::string points;
        for (const auto& c : path.cells)
            points += fmt::format("{},{} ", number(cx(c[1]) + off), number(cy(c[0]) + off));
        if (!points.empty()) points.pop_back();
        out += fmt::format(
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2.5\" "
            "stroke-linejoin=\"round\"/>\n",
            points, path.color);
        if (!path.cells.empty()) {
            out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"4\" fill=\"{}\"/>\n",
                               number(cx(path.cells.front()[1]) + off),
                               number(cy(path.cells.front()[0]) + off), path.color);
            out += fmt::format(
                "<rect x=\"{}\" y=\"{}\" width=\"8\" height=\"8\" fill=\"none\" stroke=\"{}\" "
                "stroke-width=\"2\"/>\n",
                number(cx(path.cells.back()[1]) + off - 4),
                number(cy(path.cells.back()[0]) + off - 4), path.color);
        }
        if (!path.label.empty()) {
            out += fmt::format(
                "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"3\"/>\n"
                "<text x=\"{}\" y=\"{}\">{}</text>\n",
                number(ox), number(ly - 4), number(ox + 24), number(ly - 4), path.color,
                number(ox + 30), number(ly), escape(path.label));
            ly += 16;
        }
    }
    return out + "</svg>\n";
}

namespace {

// One board with its top-left corner at (x, y): squares, coordinates, arrows, pieces, caption.
std::string board_svg(const BoardPicture::Board& b, double x, double y, double square) {
    std::string out;
    const int n = b.size;
    out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
                       number(x + square * n / 2), number(y - 8), escape(b.title));
    // The square's top-left corner: rank 0 at the bottom.
    auto sx = [&](int file) { return x + square * file; };
    auto sy = [&](int rank) { return y + square * (n - 1 - rank); };
    for (int r = 0; r < n; ++r)
        for (int f = 0; f < n; ++f)
            out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>\n",
                               number(sx(f)), number(sy(r)), number(square), number(square),
                               (f + r) % 2 ? "#f0d9b5" : "#b58863");
    out += fmt::format(
        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#333333\"/>\n",
        number(x), number(y), number(square * n), number(square * n));
    for (int i = 0; i < n; ++i) {  // files under the board, ranks to its left
        out += fmt::format(
            "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"10\">{}</text>\n",
            number(sx(i) + square / 2), number(y + square * n + 11), char('a' + i));
        out +=
            fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\" font-size=\"10\">{}</text>\n",
                        number(x - 3), number(sy(i) + square / 2 + 4), i + 1);
    }
    for (const auto& p : b.pieces)
        out += fmt::format(
            "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"{}\">{}</text>\n",
            number(sx(p.file) + square / 2), number(sy(p.rank) + square * 0.8),
            number(square * 0.8), escape(p.glyph));
    for (const auto& a : b.arrows) {  // over the pieces
        const double shift = square * a.offset;
        const double x0 = sx(a.from_file) + square / 2 + shift,
                     y0 = sy(a.from_rank) + square / 2 + shift;
        const double x1 = sx(a.to_file) + square / 2 + shift,
                     y1 = sy(a.to_rank) + square / 2 + shift;
        out += fmt::format(
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"{}\" "
            "opacity=\"0.6\"/>\n<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\" "
            "opacity=\"0.85\"/>\n",
            number(x0), number(y0), number(x1), number(y1), a.color, number(square * 0.05),
            number(x1), number(y1), number(square * 0.13), a.color);
    }
    double ly = y + square * n + 28;
    for (const auto& line : b.caption) {
        out +=
            fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", number(x), number(ly), escape(line));
        ly += 15;
    }
    return out;
}

}  // namespace

std::string render(const BoardPicture& p) {
    int n = 1;
    std::size_t lines = 0;
    for (const auto& b : p.boards) {
        n = std::max(n, b.size);
        lines = std::max(lines, b.caption.size());
    }
    const double square = n > 12 ? 18 : 36, side = square * n;
    const double gap = std::max(60.0, 300 - side);  // room for the captions' text
    const double ox = 30, oy = 60;
    const double w = ox + double(p.boards.size()) * (side + gap),
                 h = oy + side + 30 + 15 * double(lines) + 10;
    std::string out = header(std::max(w, 360.0), h, p.title);
    for (std::size_t i = 0; i < p.boards.size(); ++i)
        out += board_svg(p.boards[i], ox + double(i) * (side + gap), oy, square);
    return out + "</svg>\n";
}

}  // namespace rookie::plot
