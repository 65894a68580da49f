// The teaching commands, run as a user runs them: `impulse run` (CSV time series and energy
// plot), `impulse sheet` (exercise sheets) and `impulse step --quiz`. Expected numbers come from
// closed forms of the lessons' data or from the exercise sheet (seed 000), never from impulse.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "run_process.hpp"

namespace fs = std::filesystem;
using impulse_tests::RunResult;

namespace {

RunResult impulse(const std::vector<std::string>& args, const std::optional<std::string>& input = {}) {
    impulse_tests::RunOptions o;
    o.lessonsDir = std::string(IMPULSE_LESSONS_DIR);
    o.input = input;
    o.timeoutSeconds = 30;
    const RunResult r = impulse_tests::runProcess(IMPULSE_EXE, args, o);
    REQUIRE_FALSE(r.timedOut);
    REQUIRE_FALSE(r.signalled);
    return r;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string fileText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// A folder for one test's files, removed afterwards.
struct Scratch {
    fs::path dir;
    explicit Scratch(const std::string& name)
        : dir(fs::temp_directory_path() / ("impulse-teaching-" + name + "-" + std::to_string(getpid()))) {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    std::string operator/(const std::string& file) const { return (dir / file).string(); }
};

// Width and height from a PNG's IHDR chunk (bytes 16 to 23, big-endian), after its signature.
std::pair<int, int> pngSize(const std::string& path) {
    const std::string b = fileText(path);
    REQUIRE(b.size() > 24);
    REQUIRE(b.substr(1, 3) == "PNG");
    const auto be = [&](size_t at) {
        int v = 0;
        for (size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(b[at + k]);
        return v;
    };
    return {be(16), be(20)};
}

struct CsvRow {
    std::map<std::string, std::string> field;
    double num(const std::string& column) const { return std::stod(field.at(column)); }
};

std::vector<CsvRow> parseCsv(const std::string& text, std::vector<std::string>& header) {
    std::istringstream in(text);
    std::string line;
    REQUIRE(std::getline(in, line));
    header.clear();
    for (std::istringstream h(line); std::getline(h, line, ',');) header.push_back(line);
    std::vector<CsvRow> rows;
    while (std::getline(in, line)) {
        CsvRow row;
        std::istringstream cells(line);
        std::string cell;
        for (size_t k = 0; std::getline(cells, cell, ','); ++k) {
            REQUIRE(k < header.size());
            row.field[header[k]] = cell;
        }
        REQUIRE(row.field.size() == header.size());
        rows.push_back(row);
    }
    return rows;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// impulse run
//
// head-on-elastic: 2 kg at (-1, 0) with 2 m/s and 1 kg at (1, 0) with -1 m/s, radii 0.5, e = 1.
// The 1 m gap closes at 3 m/s: impact at t = 1/3 s. Kinetic energy 2*2^2/2 + 1*1^2/2 = 4.5 J and
// momentum 2*2 - 1*1 = 3 kg m/s throughout; after the impact v1 = 0, v2 = 3 m/s (1D elastic).

TEST_CASE("run --csv: every body at every instant, the impact's exact time, constant energy and momentum") {
    const RunResult r = impulse({"run", "head-on-elastic", "--csv", "-", "--rate", "10", "--to", "1"});
    REQUIRE(r.code == 0);
    std::vector<std::string> header;
    const std::vector<CsvRow> rows = parseCsv(r.out, header);
    CHECK(header == std::vector<std::string>{"t_s", "body", "x_m", "y_m", "angle_rad", "vx_m_per_s", "vy_m_per_s",
                                             "spin_rad_per_s", "kinetic_energy_J", "px_kg_m_per_s",
                                             "py_kg_m_per_s", "event"});
    // 11 samples (0, 0.1, ..., 1 s) and the impact before and after: 13 instants, 2 bodies each.
    REQUIRE(rows.size() == 26);
    std::map<std::string, double> ke, px;  // per instant and event
    int before = 0, after = 0;
    for (const CsvRow& row : rows) {
        const std::string key = row.field.at("t_s") + " " + row.field.at("event");
        ke[key] += row.num("kinetic_energy_J");
        px[key] += row.num("px_kg_m_per_s");
        const std::string event = row.field.at("event");
        CHECK((event == "sample" || event == "before_impact" || event == "after_impact"));
        if (event != "sample") {
            CHECK(std::abs(row.num("t_s") - 1.0 / 3.0) < 1e-12);
            (event == "before_impact" ? before : after)++;
        }
        if (event == "after_impact" || row.num("t_s") > 0.4) {
            const double v = row.field.at("body") == "heavy ball" ? 0.0 : 3.0;
            CHECK(std::abs(row.num("vx_m_per_s") - v) < 1e-12);
        }
        if (event == "before_impact")
            CHECK(std::abs(row.num("vx_m_per_s") - (row.field.at("body") == "heavy ball" ? 2.0 : -1.0)) < 1e-12);
        if (row.field.at("t_s") == "0.5" && row.field.at("body") == "light ball")
            CHECK(std::abs(row.num("x_m") - (1 - 1.0 / 3 + 3 * (0.5 - 1.0 / 3))) < 1e-12);
    }
    CHECK(before == 2);
    CHECK(after == 2);
    REQUIRE(ke.size() == 13);
    for (const auto& [instant, e] : ke) {
        CAPTURE(instant);
        CHECK(std::abs(e - 4.5) <= 1e-12);
        CHECK(std::abs(px[instant] - 3.0) <= 1e-12);
    }
}

TEST_CASE("run --csv FILE --plot FILE.png writes both; the plot is a 1280x720 PNG") {
    Scratch s("run");
    const RunResult r = impulse({"run", "head-on-elastic", "--csv", s / "m.csv", "--plot", s / "e.png"});
    CAPTURE(r.err);
    REQUIRE(r.code == 0);
    CHECK(has(fileText(s / "m.csv"), "before_impact"));
    CHECK(pngSize(s / "e.png") == std::pair{1280, 720});
}

TEST_CASE("run: bad input names the problem and exits non-zero") {
    Scratch s("run-bad");
    struct Case {
        std::vector<std::string> args;
        int code;
        std::vector<std::string> words;
    };
    const std::vector<Case> cases = {
        {{"run", "head-on-elastic"}, 2, {"--csv", "--plot"}},
        {{"run", "no-such-lesson.toml", "--csv", "-"}, 1, {"no-such-lesson.toml"}},
        {{"run", "head-on-elastic", "--csv", s / "missing/m.csv"}, 1, {"cannot write", "missing/m.csv"}},
        {{"run", "head-on-elastic", "--plot", s / "missing/e.png"}, 1, {"missing", "does not exist"}},
        {{"run", "head-on-elastic", "--csv", "-", "--rate", "0"}, 2, {"--rate"}},
        {{"run", "head-on-elastic", "--csv", "-", "--from", "2", "--to", "1"}, 1, {"--from", "--to"}},
    };
    for (const Case& c : cases) {
        std::string shown = "impulse";
        for (const auto& a : c.args) shown += " " + a;
        CAPTURE(shown);
        const RunResult r = impulse(c.args);
        CAPTURE(r.err);
        CHECK(r.code == c.code);
        for (const auto& w : c.words) CHECK(has(r.err, w));
        CHECK_FALSE(has(r.out, "t_s,body"));
    }
    CHECK(fs::is_empty(s.dir));
}
