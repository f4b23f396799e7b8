// plot/: every chart is a well-formed SVG document that holds its data.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "plot/svg.hpp"
#include "tests/xml_check.hpp"

using namespace rookie::plot;
using rookie::testing::xml_problem;

namespace {

std::size_t count(const std::string& s, std::string_view what) {
    std::size_t n = 0;
    for (auto at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
    return n;
}

}  // namespace

TEST_CASE("the XML checker finds what is wrong", "[plot]") {
    REQUIRE(xml_problem("<svg a=\"1\"><g><line/></g><text>x &amp; y</text></svg>").empty());
    REQUIRE_FALSE(xml_problem("<svg><g></svg>").empty());
    REQUIRE_FALSE(xml_problem("<svg a=1/>").empty());
    REQUIRE_FALSE(xml_problem("<svg>a & b</svg>").empty());
    REQUIRE_FALSE(xml_problem("<svg t=\"<\"/>").empty());
    REQUIRE_FALSE(xml_problem("<svg/><svg/>").empty());
    REQUIRE_FALSE(xml_problem("<svg>").empty());
    REQUIRE_FALSE(xml_problem("").empty());
}

TEST_CASE("text is escaped for XML", "[plot]") {
    REQUIRE(escape("a<b & \"c\" 'd'>") == "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
    LineChart c;
    c.title = "Q(s, a) < 0 & more";
    c.series.push_back({.label = "x<y", .x = {0, 1}, .y = {1, 2}});
    const std::string svg = render(c);
    REQUIRE(xml_problem(svg).empty());
    REQUIRE(svg.find("Q(s, a) &lt; 0 &amp; more") != std::string::npos);
}

TEST_CASE("ticks are round numbers covering the range", "[plot]") {
    REQUIRE(nice_ticks(0, 10, 5) == std::vector<double>{0, 2, 4, 6, 8, 10});
    REQUIRE(nice_ticks(0, 6000, 8) == std::vector<double>{0, 1000, 2000, 3000, 4000, 5000, 6000});
    const auto t = nice_ticks(3.3, 17.9, 6);
    REQUIRE(t.front() >= 3.3);
    REQUIRE(t.back() <= 17.9);
    REQUIRE(t.size() >= 3);
    REQUIRE(nice_ticks(1, 1).size() == 1);
}

TEST_CASE("a line chart draws each series, band and reference line", "[plot]") {
    LineChart c{.title = "curves", .x_label = "episodes", .y_label = "steps"};
    c.bands.push_back({.label = "band", .x = {1, 2, 3}, .lo = {1, 1, 1}, .hi = {3, 3, 3}});
    c.series.push_back({.label = "a", .x = {1, 2, 3}, .y = {2, 2.5, 2}, .color = colour(0)});
    c.series.push_back({.label = "b",
                        .x = {1, 2, 3},
                        .y = {1, std::nan(""), 3},
                        .color = colour(1),
                        .dashed = true,
                        .markers = true,
                        .line = false});
    c.references.push_back({.label = "optimum", .y = 1.5});
    const std::string svg = render(c);
    REQUIRE(xml_problem(svg).empty());
    REQUIRE(count(svg, "<polyline") == 1);  // b has no line, only markers
    REQUIRE(count(svg, "<circle") == 2);    // b's finite points
    REQUIRE(count(svg, "<polygon") == 1);
    REQUIRE(count(svg, "stroke-dasharray=\"6 4\"") == 2);  // the reference and its legend key
    REQUIRE(svg.find("nan") == std::string::npos);
    REQUIRE(svg.find("inf") == std::string::npos);
    // The legend lies under the chart, never on the plot area (which ends at y = 345), and the
    // canvas is as tall as it needs: two rows of keys.
    for (const char* label : {">band<", ">a<", ">b<", ">optimum<"}) {
        CAPTURE(label);
        const auto at = svg.find(label);
        REQUIRE(at != std::string::npos);
        const auto y = svg.rfind(" y=\"", at);
        REQUIRE(std::stod(svg.substr(y + 4)) > 400);
    }
    REQUIRE(svg.find("height=\"436\"") != std::string::npos);
    // Points beyond x_max are left out.
    c.x_max = 2;
    REQUIRE(count(render(c), "<circle") == 1);
    // A series of one point is drawn as a marker, not as a curve.
    LineChart one{.title = "one checkpoint"};
    one.series.push_back({.label = "once", .x = {5000}, .y = {9.3}});
    const std::string dot = render(one);
    REQUIRE(count(dot, "<polyline") == 0);
    REQUIRE(count(dot, "<circle") == 1);
}

TEST_CASE("empty or degenerate data still gives a well-formed chart", "[plot]") {
    REQUIRE(xml_problem(render(LineChart{})).empty());
    REQUIRE(xml_problem(render(BarChart{})).empty());
    LineChart flat;
    flat.series.push_back({.label = "constant", .x = {0, 1}, .y = {5, 5}});
    flat.series.push_back(
        {.label = "infinite", .x = {0, 1}, .y = {std::numeric_limits<double>::infinity(), 1}});
    const std::string svg = render(flat);
    REQUIRE(xml_problem(svg).empty());
    REQUIRE(svg.find("nan") == std::string::npos);
}

TEST_CASE("a bar chart has one bar per category and group", "[plot]") {
    BarChart c{.title = "h", .x_label = "dtm", .y_label = "n", .categories = {"0", "1", "2"}};
    c.groups.push_back({.label = "white", .values = {1, 2, 3}});
    c.groups.push_back({.label = "black", .values = {3, 2, 1}, .color = colour(1)});
    const std::string svg = render(c);
    REQUIRE(xml_problem(svg).empty());
    REQUIRE(count(svg, "<rect x=") == 6 + 1);  // six bars and the plot frame
}

TEST_CASE("a grid picture draws walls, marks and paths", "[plot]") {
    GridPicture p{.title = "taxi",
                  .rows = 5,
                  .cols = 5,
                  .walls = {{.row = 0, .col = 1}, {.row = 1, .col = 1}},
                  .marks = {{.row = 0, .col = 0, .text = "R"}}};
    p.paths.push_back({.cells = {{0, 0}, {1, 0}, {2, 0}}, .color = colour(0), .label = "path 1"});
    const std::string svg = render(p);
    REQUIRE(xml_problem(svg).empty());
    REQUIRE(count(svg, "stroke-width=\"4\"") == 2);  // the walls
    REQUIRE(count(svg, "<polyline") == 1);
    REQUIRE(svg.find(">R</text>") != std::string::npos);
    REQUIRE(svg.find(">path 1</text>") != std::string::npos);
}

TEST_CASE("a board picture draws every square, piece, move and caption line", "[plot]") {
    BoardPicture p{.title = "two <boards>"};
    p.boards.push_back({.title = "8x8",
                        .size = 8,
                        .pieces = {{.file = 4, .rank = 0, .glyph = "\u2654"},
                                   {.file = 0, .rank = 0, .glyph = "\u2656"}},
                        .arrows = {{.from_file = 0, .from_rank = 0, .to_file = 0, .to_rank = 7},
                                   {.from_file = 4,
                                    .from_rank = 0,
                                    .to_file = 5,
                                    .to_rank = 1,
                                    .color = "#2ca02c",
                                    .offset = 0.12}},
                        .caption = {"line one", "line & two"}});
    p.boards.push_back({.title = "5x5", .size = 5});
    const std::string svg = render(p);
    REQUIRE(xml_problem(svg).empty());
    // 64 + 25 squares, each board's frame and the background.
    REQUIRE(count(svg, "<rect") == 64 + 25 + 2 + 1);
    REQUIRE(count(svg, "<circle") == 2);  // a disc on each move's target
    REQUIRE(count(svg, "\u2654") == 1);
    REQUIRE(svg.find(">two &lt;boards&gt;</text>") != std::string::npos);
    REQUIRE(svg.find(">line &amp; two</text>") != std::string::npos);
    // Files under the board and ranks beside it: h and 8 on the big board, e and 5 on the other.
    REQUIRE(svg.find(">h</text>") != std::string::npos);
    REQUIRE(svg.find(">8</text>") != std::string::npos);
}
