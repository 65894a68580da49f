// Charts (render/chart.hpp): real PNG files, decoded independently (stb_image). Where a value
// lands is checked against the tick marks found in the image itself: a value's pixel is the
// linear interpolation (in log10 of the value, on a log axis) between two detected ticks, so a
// wrong mapping, a wrong tick or a linear axis where a log one was asked for all fail.
#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "png_image.hpp"
#include "render/chart.hpp"
#include "render/render_error.hpp"
#include "render/theme.hpp"

namespace fs = std::filesystem;
using namespace impulse;
using impulse_tests::Image;
using impulse_tests::Rgb;

namespace {

const std::string kAssets = (fs::path(IMPULSE_LESSONS_DIR).parent_path() / "assets").string();

struct ChartDir {
    fs::path root = fs::temp_directory_path() / ("impulse-chart-tests-" + std::to_string(getpid()));
    ChartDir() { fs::create_directories(root); }
    ~ChartDir() {
        std::error_code ec;
        fs::remove_all(root, ec);
    }
    std::string file(const std::string& name) const { return (root / name).string(); }
};
const ChartDir& dir() {
    static const ChartDir d;
    return d;
}

const impulse_tests::Palette& palette() {
    static const impulse_tests::Palette p = impulse_tests::readPalette(kAssets + "/theme-light.toml");
    return p;
}

// How much of the way from `bg` to `ink` a pixel is (0 background, 1 ink), by its red channel.
double inkOf(const Rgb& c, const Rgb& bg, const Rgb& ink) {
    return std::clamp(double(bg.r - c.r) / double(bg.r - ink.r), 0.0, 1.0);
}

// Centres (continuous pixel coordinates, ink-weighted) of the runs of ink along a line of
// pixels: a row (horizontal) or a column, from `from` to `to` (inside the image), in the order
// met: left to right, or top to bottom.
std::vector<double> inkRuns(const Image& img, bool horizontal, int fixed, int from, int to) {
    const Rgb bg = palette()["background"], ink = palette()["outline"];
    std::vector<double> centres;
    double sum = 0, weighted = 0;
    for (int k = from; k <= to + 1; ++k) {
        const double w = k <= to ? inkOf(horizontal ? img.raw(k, fixed) : img.raw(fixed, k), bg, ink) : 0.0;
        if (w > 0.1) {
            sum += w, weighted += w * (k + 0.5);
        } else if (sum > 0) {
            centres.push_back(weighted / sum);
            sum = weighted = 0;
        }
    }
    return centres;
}

// Centroids of the groups of pixels within 40 of `colour` inside a rectangle, groups split where
// a column holds none (the markers tested lie at different x).
std::vector<Vec2> markersOf(const Image& img, const Rgb& colour, int x0, int y0, int x1, int y1) {
    std::vector<Vec2> out;
    double sx = 0, sy = 0;
    int n = 0;
    for (int x = x0; x <= x1 + 1; ++x) {
        int inColumn = 0;
        for (int y = y0; x <= x1 && y <= y1; ++y)
            if (impulse_tests::distance(img.raw(x, y), colour) <= 40) sx += x + 0.5, sy += y + 0.5, ++n, ++inColumn;
        if (inColumn == 0 && n > 0) {
            out.push_back(Vec2(sx / n, sy / n));
            sx = sy = 0, n = 0;
        }
    }
    return out;
}

// The row (or column) of pixels whose centre lies at y or up to one pixel beyond (pixel k
// covers [k, k + 1)).
int pixelAt(double y) { return int(std::ceil(y - 0.5)); }

// The pixel coordinate of `v` by interpolating between two ticks found in the image
// (positions pa, pb for values a, b), in log10 when `log`.
double between(double v, double a, double pa, double b, double pb, bool log) {
    const auto f = [&](double u) { return log ? std::log10(u) : u; };
    return pa + (f(v) - f(a)) / (f(b) - f(a)) * (pb - pa);
}

ChartLayout layoutOf(const ChartSettings& s, const std::vector<ChartSeries>& series) {
    const FontAtlas font(loadTheme(s.theme).fontPath);
    return layoutChart(s, series, font);
}

std::string chartError(const std::string& path, const ChartSettings& s, const std::vector<ChartSeries>& series) {
    try {
        writeChartPng(path, s, series);
    } catch (const RenderError& e) {
        return e.what();
    }
    FAIL("expected a RenderError for " << path);
    return "";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("chart: linear axes get nice ticks, and a series' markers and line lie where its values say") {
    ChartSettings s;
    s.title = "A known series";
    s.xLabel = "t (s)";
    s.yLabel = "E (J)";
    const ChartSeries points{"points", {0, 4, 10}, {1, 7, 3}, false, true};
    const ChartSeries line{"line", {0, 10}, {10, 0}, true, false};
    const std::string path = dir().file("linear.png");
    writeChartPng(path, s, {points, line});
    const Image img = impulse_tests::loadPng(path);
    REQUIRE(img.width == 1280);
    REQUIRE(img.height == 720);

    // Ticks: 1, 2 or 5 times a power of ten apart, evenly, covering the data 0..10, and labelled
    // with their values.
    const ChartLayout L = layoutOf(s, {points, line});
    for (const ChartAxis* a : {&L.x, &L.y}) {
        REQUIRE(a->ticks.size() >= 3);
        const double step = a->ticks[1] - a->ticks[0];
        const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
        CHECK((std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9));
        for (size_t i = 0; i < a->ticks.size(); ++i) {
            CHECK(std::abs(a->ticks[i] - (a->ticks[0] + double(i) * step)) < 1e-9);
            CHECK(std::stod(a->labels[i]) == doctest::Approx(a->ticks[i]));
        }
        CHECK(a->min <= 0);
        CHECK(a->max >= 10);
        CHECK(std::find(a->ticks.begin(), a->ticks.end(), 0.0) != a->ticks.end());
    }

    // The tick marks drawn below the x axis and left of the y axis, found in the image.
    // Tick marks reach 7 px beyond the frame, whose line ends 0.75 px (+ 0.5 px of anti-aliasing) out.
    const int below = pixelAt(L.plotBottom + 3), left = pixelAt(L.plotLeft - 4);
    const std::vector<double> xt = inkRuns(img, true, below, int(L.plotLeft) - 3, int(L.plotRight) + 3);
    std::vector<double> yt = inkRuns(img, false, left, int(L.plotTop) - 3, int(L.plotBottom) + 3);
    REQUIRE(xt.size() == L.x.ticks.size());
    REQUIRE(yt.size() == L.y.ticks.size());
    std::reverse(yt.begin(), yt.end());  // found top down; values increase upwards
    const auto px = [&](double v) {
        return between(v, L.x.ticks.front(), xt.front(), L.x.ticks.back(), xt.back(), false);
    };
    const auto py = [&](double v) {
        return between(v, L.y.ticks.front(), yt.front(), L.y.ticks.back(), yt.back(), false);
    };
    // Evenly spaced in the image too.
    for (size_t i = 1; i + 1 < xt.size(); ++i) CHECK(xt[i] == doctest::Approx(px(L.x.ticks[i])).epsilon(0.002));

    const std::vector<Vec2> m =
        markersOf(img, palette().bodies[0], int(L.plotLeft), int(L.plotTop), int(L.plotRight), int(L.plotBottom));
    REQUIRE(m.size() == 3);
    for (size_t i = 0; i < 3; ++i) {
        CAPTURE(i);
        CHECK(std::abs(m[i].x() - px(points.x[i])) < 0.5);
        CHECK(std::abs(m[i].y() - py(points.y[i])) < 0.5);
    }
    // The second series has the second colour, and its line passes through (5, 5).
    CHECK(impulse_tests::distance(img.at(Vec2(px(5), py(5))), palette().bodies[1]) <= 40);
    CHECK(impulse_tests::distance(img.at(Vec2(px(5), py(4))), palette()["background"]) <= 40);
    // The legend, right of the plot, shows both colours.
    CHECK(markersOf(img, palette().bodies[0], int(L.plotRight) + 4, int(L.plotTop), img.width - 1, int(L.plotBottom))
              .size() == 1);
    CHECK(markersOf(img, palette().bodies[1], int(L.plotRight) + 4, int(L.plotTop), img.width - 1, int(L.plotBottom))
              .size() == 1);
}

TEST_CASE("chart: on log axes a point at 10 lies halfway between the ticks at 1 and 100") {
    ChartSettings s;
    s.width = 960, s.height = 540;
    s.logX = s.logY = true;
    s.xLabel = "step (s)";
    s.yLabel = "error";
    const ChartSeries corners{"corners", {1, 100}, {1, 100}, false, true};
    const ChartSeries one{"one point", {10}, {10}, true, true};  // a series of one point
    const std::string path = dir().file("log.png");
    writeChartPng(path, s, {corners, one});
    const Image img = impulse_tests::loadPng(path);
    REQUIRE(img.width == 960);
    REQUIRE(img.height == 540);

    const ChartLayout L = layoutOf(s, {corners, one});
    REQUIRE(L.x.ticks == std::vector<double>{1, 10, 100});
    REQUIRE(L.x.labels == std::vector<std::string>{"1", "10", "100"});
    // At 540 lines decade ticks reach 5.25 px beyond the frame and the 2..9 ones 3 px (each
    // + 0.56 px of round cap); the frame's line ends 0.56 px out. So 4.6 to 5.6 px out only the
    // decades show, 1.2 to 2.2 px out all of them.
    const int x0 = int(L.plotLeft) - 3, x1 = int(L.plotRight) + 3;
    const std::vector<double> decades = inkRuns(img, true, pixelAt(L.plotBottom + 4.6), x0, x1);
    const std::vector<double> all = inkRuns(img, true, pixelAt(L.plotBottom + 1.2), x0, x1);
    REQUIRE(decades.size() == 3);
    REQUIRE(all.size() == 3 + 2 * 8);
    // log10(2) = 0.30103 of the way through the first decade.
    CHECK(all[1] == doctest::Approx(decades[0] + std::log10(2.0) * (decades[1] - decades[0])).epsilon(0.002));
    const std::vector<double> yDecades =
        inkRuns(img, false, pixelAt(L.plotLeft - 5.6), int(L.plotTop) - 3, int(L.plotBottom) + 3);
    REQUIRE(yDecades.size() == 3);  // top down: 100, 10, 1

    const std::vector<Vec2> m = markersOf(img, palette().bodies[1], int(L.plotLeft) + 2, int(L.plotTop) + 2,
                                          int(L.plotRight) - 2, int(L.plotBottom) - 2);
    REQUIRE(m.size() == 1);
    CHECK(std::abs(m[0].x() - 0.5 * (decades[0] + decades[2])) < 0.5);
    CHECK(std::abs(m[0].y() - 0.5 * (yDecades[0] + yDecades[2])) < 0.5);
    CHECK(std::abs(m[0].x() - decades[1]) < 0.5);  // and on the tick at 10
}

TEST_CASE("chart: bad input is a RenderError that names the problem, and writes no file") {
    const ChartSettings s;
    ChartSettings logX, tiny, empty;
    logX.logX = true;
    tiny.width = 40, tiny.height = 30;
    empty.width = 0;
    const ChartSeries ok{"ok", {1, 2}, {3, 4}};
    const std::string path = dir().file("bad.png");
    struct Case {
        std::string path;
        ChartSettings settings;
        std::vector<ChartSeries> series;
        std::vector<std::string> words;
    };
    const std::vector<Case> cases = {
        {path, s, {}, {"no series"}},
        {path, s, {ChartSeries{"empty", {}, {}}}, {"'empty'", "no points"}},
        {path, s, {ChartSeries{"short", {1, 2, 3}, {1, 2}}}, {"'short'", "3 x values", "2 y values"}},
        {path, s, {ok, ChartSeries{"nan", {1, 2}, {1, NAN}}}, {"'nan'", "y[1]", "NaN"}},
        {path, s, {ChartSeries{"inf", {INFINITY}, {1}}}, {"'inf'", "x[0]", "infinite"}},
        {path, logX, {ChartSeries{"zero", {1, 0}, {1, 1}}}, {"'zero'", "x[1]", "log axis"}},
        {path, logX, {ChartSeries{"negative", {-2}, {1}}}, {"'negative'", "x[0]", "log axis"}},
        {dir().file("no/such/folder/c.png"), s, {ok}, {"no/such/folder", "does not exist"}},
        {dir().root.string(), s, {ok}, {"is a folder"}},
        {"", s, {ok}, {"no file name"}},
        {path, tiny, {ok}, {"40x30", "too small"}},
        {path, empty, {ok}, {"0x720", "out of range"}},
    };
    for (const Case& c : cases) {
        CAPTURE(c.words.front());
        const std::string message = chartError(c.path, c.settings, c.series);
        for (const auto& w : c.words) CHECK_MESSAGE(has(message, w), "'" << message << "' lacks '" << w << "'");
        CHECK_FALSE(fs::exists(path));
    }
}
