#pragma once
// Small SVG charts for the reports: line charts (series, min-max bands, horizontal reference
// lines), grouped bar charts, grid pictures (walls, marked cells, paths) and chess boards
// (pieces, arrows). Each render()
// returns a standalone SVG document that any browser or code host shows; no external renderer.
//
// Layout: a fixed 720 x 400 canvas (grids scale with their size), the plot area inside
// margins, "nice" ticks (1, 2 or 5 times a power of ten) on both axes, the legend under the
// chart (two keys a row; the canvas grows by 16 a row), where it cannot cover the data. Non-finite
// values are left out of a series rather than drawn.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rookie::plot {

// Every chart and its parts are plain aggregates with defaults, meant to be written with C++20
// designated initialisers, naming only what differs from the default, in declaration order:
//
//   plot::LineChart chart{.title = "Steps per trial", .x_label = "trial", .y_label = "steps",
//                         .y_min = 0.0};
//   chart.series.push_back({.label = "greedy", .x = xs, .y = ys, .color = plot::colour(1),
//                           .markers = true});
//
// Every member has a default ({} or a value), so that leaving one out draws no
// -Wmissing-field-initializers. Members are never reordered: a positional initialiser written
// before would silently change meaning.

/// A polyline through (x[i], y[i]); non-finite points and those outside x_min..x_max are left out.
struct Series {
    std::string label{};           // its legend entry; none when empty
    std::vector<double> x{}, y{};  // the points, as many of each
    std::string color = "#1f77b4";
    bool dashed = false;   // a dashed line
    bool markers = false;  // a dot at each point
    bool line = true;      // the line itself (markers alone when false)
};

/// A shaded region between lo and hi, e.g. the min and max over runs.
struct Band {
    std::string label{};                  // its legend entry; none when empty
    std::vector<double> x{}, lo{}, hi{};  // the lower and upper bound at each x
    std::string color = "#1f77b4";
};

/// A dashed horizontal line across the plot.
struct Reference {
    std::string label{};  // its legend entry; none when empty
    double y = 0;
    std::string color = "#555555";
};

/// Bands, then reference lines, then series; the legend lists every non-empty label.
struct LineChart {
    std::string title{};                  // above the plot
    std::string x_label{};                // under the x axis
    std::string y_label{};                // beside the y axis
    std::vector<Band> bands{};            // drawn first, under everything
    std::vector<Series> series{};         // drawn last, over the bands and references
    std::vector<Reference> references{};  // over the bands
    // The axes' ends; default: the data's range.
    std::optional<double> y_min{}, y_max{}, x_min{}, x_max{};
};

/// One bar in each category, in one colour.
struct BarGroup {
    std::string label{};           // its legend entry; none when empty
    std::vector<double> values{};  // one per category, in the order of BarChart::categories
    std::string color = "#1f77b4";
};

/// Groups of bars side by side in each category; the y axis always includes 0.
struct BarChart {
    std::string title{};                    // above the plot
    std::string x_label{};                  // under the categories
    std::string y_label{};                  // beside the y axis
    std::vector<std::string> categories{};  // the labels under the bars, left to right
    std::vector<BarGroup> groups{};
};

/// A grid of cells, row 0 at the top and column 0 at the left.
struct GridPicture {
    std::string title{};
    int rows = 0, cols = 0;
    struct Wall {  // a wall between (row, col) and (row, col + 1)
        int row = 0, col = 0;
    };
    std::vector<Wall> walls{};
    struct Mark {  // text centred in a cell
        int row = 0, col = 0;
        std::string text{};
        std::string color = "#000000";
    };
    std::vector<Mark> marks{};
    struct Path {  // a line through cell centres, a dot at its start and a square at its end
        std::vector<std::array<int, 2>> cells{};  // (row, col)
        std::string color = "#d62728";
        std::string label{};  // its legend entry under the grid; none when empty
    };
    std::vector<Path> paths{};
};

/// Chess boards side by side, seen from white (file a on the left, rank 1 at the bottom), with
/// their pieces as Unicode glyphs, moves as lines to a disc on the target square and caption
/// lines under each; the canvas
/// grows with the boards (squares of 36 units, 18 on boards over 12 x 12).
struct BoardPicture {
    std::string title{};  // above the boards
    struct Piece {
        int file = 0, rank = 0;
        std::string glyph{};  // e.g. "\u2654", the white king
    };
    struct Arrow {  // a thin line from one square to another, a disc on the target
        int from_file = 0, from_rank = 0, to_file = 0, to_rank = 0;
        std::string color = "#d62728";
        double offset = 0;  // shifts it by this share of a square, right and down, so that
                            // two sets of moves over the same squares stay apart
    };
    struct Board {
        std::string title{};  // above the board
        int size = 8;         // n x n squares
        std::vector<Piece> pieces{};
        std::vector<Arrow> arrows{};
        std::vector<std::string> caption{};  // lines under the board
    };
    std::vector<Board> boards{};
};

[[nodiscard]] std::string render(const LineChart& chart);
[[nodiscard]] std::string render(const BarChart& chart);
[[nodiscard]] std::string render(const GridPicture& picture);
[[nodiscard]] std::string render(const BoardPicture& picture);

/// Text for XML: & < > " ' escaped.
[[nodiscard]] std::string escape(std::string_view text);

/// Tick positions covering [lo, hi]: about `count` multiples of 1, 2 or 5 times a power of ten.
[[nodiscard]] std::vector<double> nice_ticks(double lo, double hi, int count = 6);

/// A palette of distinguishable colours, cycled by index.
[[nodiscard]] std::string colour(std::size_t i);

}  // namespace rookie::plot
