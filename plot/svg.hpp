#pragma once
// Small SVG charts for the reports: line charts (series, min-max bands, horizontal reference
// lines), grouped bar charts and grid pictures (walls, marked cells, paths). Each render()
// returns a standalone SVG document that any browser or code host shows; no external renderer.
//
// Layout: a fixed 720 x 400 canvas (grids scale with their size), the plot area inside
// margins, "nice" ticks (1, 2 or 5 times a power of ten) on both axes, the legend at the top
// right of the plot area. Non-finite values are left out of a series rather than drawn.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rookie::plot {

struct Series {
    std::string label;
    std::vector<double> x, y;
    std::string color = "#1f77b4";
    bool dashed = false;
    bool markers = false;  // a dot at each point (and no line when `line` is false)
    bool line = true;
};

struct Band {  // a shaded region between lo and hi, e.g. the min and max over runs
    std::string label;
    std::vector<double> x, lo, hi;
    std::string color = "#1f77b4";
};

struct Reference {  // a horizontal line across the plot
    std::string label;
    double y = 0;
    std::string color = "#555555";
};

struct LineChart {
    std::string title, x_label, y_label;
    std::vector<Band> bands;
    std::vector<Series> series;
    std::vector<Reference> references;
    std::optional<double> y_min, y_max, x_min, x_max;  // default: the data's range
};

struct BarGroup {
    std::string label;
    std::vector<double> values;  // one per category
    std::string color = "#1f77b4";
};

struct BarChart {
    std::string title, x_label, y_label;
    std::vector<std::string> categories;
    std::vector<BarGroup> groups;
};

struct GridPicture {
    std::string title;
    int rows = 0, cols = 0;
    struct Wall {  // between (row, col) and (row, col + 1)
        int row = 0, col = 0;
    };
    std::vector<Wall> walls;
    struct Mark {
        int row = 0, col = 0;
        std::string text;
        std::string color = "#000000";
    };
    std::vector<Mark> marks;
    struct Path {
        std::vector<std::array<int, 2>> cells;  // (row, col)
        std::string color = "#d62728";
        std::string label;
    };
    std::vector<Path> paths;
};

[[nodiscard]] std::string render(const LineChart& chart);
[[nodiscard]] std::string render(const BarChart& chart);
[[nodiscard]] std::string render(const GridPicture& picture);

/// Text for XML: & < > " ' escaped.
[[nodiscard]] std::string escape(std::string_view text);

/// Tick positions covering [lo, hi]: about `count` multiples of 1, 2 or 5 times a power of ten.
[[nodiscard]] std::vector<double> nice_ticks(double lo, double hi, int count = 6);

/// A palette of distinguishable colours, cycled by index.
[[nodiscard]] std::string colour(std::size_t i);

}  // namespace rookie::plot
