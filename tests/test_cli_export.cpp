// impulse export as a user runs it: its data against the seed's exercise 7.1 (v1 = (10, 0),
// radii 1 m; after: v1' = (4.375, -3.2476), v2' = (5.625, 3.2476)), a page that needs no network
// and keeps KaTeX's licence, and its errors.
#include <cmath>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

using namespace impulse_tests;
using namespace impulse_tests::cli;

TEST_CASE("impulse export without --html or --json is bad usage") {
    const RunResult r = impulse({"export", "7.1"});
    CHECK(r.code == 2);
    CHECK(has(r.err, "give --html FILE, --json FILE or both"));
}

TEST_CASE("impulse export --json: each impact at its instant with the states before and after it, the seed's answers") {
    Scratch s("export-json");
    const RunResult r = impulse({"export", "7.1", "--json", s / "7.1.json", "--sample-rate", "100"});
    REQUIRE(r.code == 0);
    const auto d = nlohmann::json::parse(fileText(s / "7.1.json"));
    CHECK(d["format"] == "impulse-page 1");
    REQUIRE(d["impacts"].size() == 1);
    const double impact = d["impacts"][0]["time"];
    const auto& rows = d["samples"];
    int before = -1, after = -1;
    for (size_t k = 0; k < rows.size(); ++k) {
        if (rows[k][1] == 1) before = int(k);
        if (rows[k][1] == 2) after = int(k);
    }
    REQUIRE(before >= 0);
    REQUIRE(after == before + 1);
    CHECK(rows[size_t(before)][0].get<double>() == impact);
    CHECK(rows[size_t(after)][0].get<double>() == impact);
    // Row layout: t, kind, then x, y, angle, vx, vy, w per body.
    const auto v = [&](int row, int body, int k) { return rows[size_t(row)][size_t(2 + 6 * body + k)].get<double>(); };
    CHECK(v(before, 0, 3) == doctest::Approx(10));
    CHECK(std::abs(v(before, 0, 4)) < 1e-9);
    CHECK(v(after, 0, 3) == doctest::Approx(4.375).epsilon(1e-6));
    CHECK(v(after, 0, 4) == doctest::Approx(-3.2476).epsilon(1e-4));
    CHECK(v(after, 1, 3) == doctest::Approx(5.625).epsilon(1e-6));
    CHECK(v(after, 1, 4) == doctest::Approx(3.2476).epsilon(1e-4));
    // Touching at the impact: the centres 1 m + 1 m apart.
    CHECK(std::hypot(v(after, 1, 0) - v(after, 0, 0), v(after, 1, 1) - v(after, 0, 1)) == doctest::Approx(2).epsilon(1e-8));
    // The samples between are stateAt at from + k / rate.
    const double from = d["from"];
    CHECK(rows[0][0].get<double>() == doctest::Approx(from));
    CHECK(rows[1][0].get<double>() - rows[0][0].get<double>() == doctest::Approx(0.01));
    // The quiz's answers and the solution's steps tied to the impact.
    // The two velocities after, then j = -7.5 cos 30 deg (the seed's second method) and the energy lost.
    REQUIRE(d["quiz"]["questions"].size() == 4);
    CHECK(d["quiz"]["questions"][0]["answers"][0].get<double>() == doctest::Approx(4.375));
    CHECK(d["quiz"]["questions"][2]["answers"][0].get<double>() == doctest::Approx(-7.5 * std::cos(M_PI / 6)));
    CHECK(d["quiz"]["tolerance"].get<double>() == 0.01);
    REQUIRE(d["solution"]["steps"].size() >= 3);
    CHECK(d["solution"]["steps"][0]["time"].get<double>() == impact);
    CHECK(d["solution"]["steps"][0]["record"] == 0);
}

TEST_CASE("impulse export --html: one file that loads nothing from the network and keeps KaTeX's licence") {
    Scratch s("export-html");
    const RunResult r = impulse({"export", "7.2", "--html", s / "7.2.html", "--theme", "dark"});
    REQUIRE(r.code == 0);
    const std::string page = fileText(s / "7.2.html");
    CHECK(page.size() < 1'500'000);
    for (const char* remote : {"src=\"http", "href=\"http", "url(http", "url(fonts/", "@import"}) {
        CAPTURE(remote);
        CHECK(!has(page, remote));
    }
    CHECK(has(page, "Khan Academy"));
    CHECK(has(page, "url(data:font/woff2;base64,"));
    CHECK(has(page, "\"theme\":\"dark\""));
}

TEST_CASE("impulse export --html without KaTeX says which package to install") {
    Scratch s("export-katex");
    setenv("IMPULSE_KATEX_DIR", (s.dir / "no-katex-here").c_str(), 1);
    const RunResult r = impulse({"export", "7.1", "--html", s / "7.1.html"});
    unsetenv("IMPULSE_KATEX_DIR");
    CHECK(r.code == 1);
    CHECK(has(r.err, "apt-get install libjs-katex"));
    CHECK(!fs::exists(s / "7.1.html"));
}

TEST_CASE("impulse export --json: each solution step names its own record, a blow's too (Event 1, then Collision 2)") {
    // A blow at t = 0.1 s, then the puck (2 m/s) meets the wall 0.4 m on, at t = 0.3 s.
    Scratch s("export-records");
    const RunResult r = impulse({"export", std::string(IMPULSE_TEST_DATA_DIR) + "/links/blow-then-wall.toml", "--json",
                                 s / "page.json"});
    REQUIRE(r.code == 0);
    const nlohmann::json d = nlohmann::json::parse(fileText(s / "page.json"));
    int blows = 0, collisions = 0;
    for (const auto& step : d["solution"]["steps"]) {
        const std::string title = step["title"];
        CAPTURE(title);
        if (title.rfind("Event 1:", 0) == 0) {
            ++blows;
            CHECK(step["record"] == 0);
            CHECK(step["time"].get<double>() == doctest::Approx(0.1));
        } else if (title.rfind("Collision 2:", 0) == 0) {
            ++collisions;
            CHECK(step["record"] == 1);
            CHECK(step["time"].get<double>() == doctest::Approx(0.3));
        } else {
            CHECK(step["record"] == -1);  // the summary
        }
    }
    CHECK(blows == 1);
    CHECK(collisions >= 5);
}
