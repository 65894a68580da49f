// Problem sheets of several exercises, run as a teacher runs `impulse sheet`: the numbering and
// title, the answer key (at the end, or its own file beside a handout), --fragment, --format pdf,
// and the textbook's additions to a solution. Expected numbers come from the seed's worked
// solutions (../shared/seeds/000_a4f74ff2485e62cb.txt) or closed forms of the lessons' data.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace fs = std::filesystem;
using impulse_tests::RunResult;
using namespace impulse_tests::cli;

namespace {

// pdflatex FILE in dir: exit code 0 and a PDF written.
void checkCompiles(const fs::path& dir, const std::string& file) {
    const std::string latex = pdflatex();
    REQUIRE_MESSAGE(!latex.empty(), "pdflatex is not installed (Debian: texlive-latex-base)");
    impulse_tests::RunOptions o;
    o.cwd = dir.string();
    o.timeoutSeconds = 60;
    const RunResult r = impulse_tests::runProcess(latex, {"-interaction=nonstopmode", "-halt-on-error", file}, o);
    CAPTURE(r.out.substr(r.out.size() > 3000 ? r.out.size() - 3000 : 0));
    CHECK(r.code == 0);
    fs::path pdf = dir / file;
    CHECK(fs::file_size(pdf.replace_extension(".pdf")) > 1000);
}

// Where `part` first occurs in text (npos-safe for ordering checks: a missing part fails).
size_t at(const std::string& text, const std::string& part) {
    const size_t p = text.find(part);
    CHECK_MESSAGE(p != std::string::npos, "lacks '" << part << "'");
    return p;
}

// The seed's 7.1 answers: v1+ = (4.375, -3.2476), v2+ = (5.625, 3.2476) m/s; 7.2's: v1+ =
// (-0.7817, 0), w1+ = -8.0863, v2+ = (3.7107, 7.0711), w2+ = 5; head-on-inelastic (1 kg at 6 m/s
// sticks to 2 kg at rest): both 6 / 3 = 2 m/s.
const std::vector<std::string> kAnswers71 = {"(4.375,\\ -3.248)", "(5.625,\\ 3.248)"};
const std::vector<std::string> kAnswers72 = {"(-0.7817,\\ 0)", "-8.086", "(3.711,\\ 7.071)"};
const std::string kAnswerInelastic = "(2,\\ 0)";

}  // namespace

TEST_CASE("sheet of three lessons with --answers: the title, Exercise 1 to 3 in order, the key, and pdflatex compiles it") {
    Scratch s("sheet-week");
    const RunResult r = impulse({"sheet", "7.1", "7.2", "head-on-inelastic", "--title", "Week 3: collisions",
                                 "--answers", "--format", "tex", "--out", s.dir.string()});
    CAPTURE(r.err);
    REQUIRE(r.code == 0);
    const std::string tex = fileText(s / "sheet.tex");
    CHECK(has(tex, "\\section*{Week 3: collisions}"));
    const size_t e1 = at(tex, "\\subsection*{Exercise 1: oblique collision of two balls}"),
                 e2 = at(tex, "\\subsection*{Exercise 2: a spinning box hits a box at a corner}"),
                 e3 = at(tex, "\\subsection*{Exercise 3: Perfectly inelastic head-on collision}"),
                 key = at(tex, "\\subsection*{Answers}");
    CHECK(e1 < e2);
    CHECK(e2 < e3);
    CHECK(e3 < key);
    // Each exercise's own sections one level down; no lesson's "Exercise 7.x" numbering competes.
    CHECK(has(tex, "\\subsubsection*{Question}"));
    CHECK_FALSE(has(tex, "subsection*{Exercise 7."));
    // The key: one subsection per exercise, the final numbers of each.
    const std::string answers = tex.substr(key);
    CHECK(has(answers, "\\subsubsection*{Exercise 1: oblique collision of two balls}"));
    CHECK(has(answers, "\\subsubsection*{Exercise 3: Perfectly inelastic head-on collision}"));
    for (const auto& a : kAnswers71) CHECK_MESSAGE(has(answers, a), "the key lacks " << a);
    for (const auto& a : kAnswers72) CHECK_MESSAGE(has(answers, a), "the key lacks " << a);
    CHECK(has(answers, kAnswerInelastic));
    // The figures of every exercise, by its lesson's name.
    for (const char* f : {"7.1-oblique-balls-question.pdf", "7.2-spinning-boxes-impact.pdf",
                          "head-on-inelastic-question.pdf"})
        CHECK_MESSAGE(has(tex, std::string("\\includegraphics{") + f + "}"), f);
    checkCompiles(s.dir, "sheet.tex");
}

TEST_CASE("sheet --answers numbers are the seed's, in Markdown too, and with --no-solution the key is its own file") {
    Scratch s("sheet-key");
    const RunResult r = impulse({"sheet", "7.1", "--answers", "--out", s.dir.string()});
    CAPTURE(r.err);
    REQUIRE(r.code == 0);
    const std::string md = fileText(s / "7.1-oblique-balls.md");  // one lesson: today's name
    const size_t key = at(md, "## Answers");
    CHECK(key > at(md, "## Solution"));
    for (const auto& a : kAnswers71) CHECK(has(md.substr(key), a));

    const RunResult h = impulse({"sheet", "7.1", "7.2", "--name", "week3", "--no-solution", "--answers", "--format",
                                 "tex", "--out", s.dir.string()});
    CAPTURE(h.err);
    REQUIRE(h.code == 0);
    const std::string handout = fileText(s / "week3-handout.tex"), answers = fileText(s / "week3-answers.tex");
    CHECK(has(handout, "Exercise 2: a spinning box"));
    CHECK_FALSE(has(handout, "Answers"));
    for (const auto& a : {"4.375", "3.248", "0.7817", "8.086", "3.711"})
        CHECK_MESSAGE(!has(handout, a), "the handout gives away " << a);
    CHECK(has(answers, "\\section*{Problem sheet: answers}"));
    CHECK_FALSE(has(answers, "Solution"));
    for (const auto& a : kAnswers71) CHECK(has(answers, a));
    for (const auto& a : kAnswers72) CHECK(has(answers, a));
    CHECK(has(r.out + h.out, "wrote "));
    checkCompiles(s.dir, "week3-answers.tex");
    checkCompiles(s.dir, "week3-handout.tex");
}

TEST_CASE("sheet --answers of a [find] lesson is the value found: e from a rebound, sqrt(1.5 / 2)") {
    Scratch s("sheet-find-key");
    const RunResult r = impulse({"sheet", "restitution-from-rebound", "--answers", "--out", s.dir.string()});
    CAPTURE(r.err);
    REQUIRE(r.code == 0);
    const std::string md = fileText(s / "restitution-from-rebound.md");
    // Falls 2 m, rises 1.5 m: e = sqrt(h_after / h_before) = 0.8660.
    CHECK(has(md.substr(at(md, "## Answers")), "$e = 0.866$"));
}

TEST_CASE("sheet --fragment: no preamble, and it compiles when \\input into a minimal document") {
    Scratch s("sheet-fragment");
    const RunResult r = impulse({"sheet", "7.2", "--fragment", "--format", "tex", "--out", s.dir.string()});
    CAPTURE(r.err);
    REQUIRE(r.code == 0);
    const std::string tex = fileText(s / "7.2-spinning-boxes.tex");
    for (const char* preamble : {"\\documentclass", "\\usepackage", "\\begin{document}", "\\end{document}"})
        CHECK_MESSAGE(!has(tex, preamble), "the fragment has " << preamble);
    CHECK(has(tex, "j = \\frac{-25.61}{2.375} = -10.78"));  // the seed's j, the body is all there
    std::ofstream(s / "course.tex") << "\\documentclass{article}\n\\usepackage{amsmath}\n\\usepackage{graphicx}\n"
                                       "\\begin{document}\nThe course's own text.\n\\input{7.2-spinning-boxes}\n"
                                       "\\end{document}\n";
    checkCompiles(s.dir, "course.tex");
    // Markdown and PDF have no fragment: a usage error, nothing written.
    for (const char* format : {"md", "pdf"}) {
        const RunResult bad = impulse({"sheet", "7.1", "--fragment", "--format", format, "--out", s / "bad"});
        CHECK(bad.code == 2);
        CHECK(has(bad.err, "--fragment"));
        CHECK(has(bad.err, "--format tex"));
    }
    CHECK_FALSE(fs::exists(s / "bad"));
}

TEST_CASE("sheet --format pdf writes the PDF with the .tex beside it, and without pdflatex names the Debian package") {
    Scratch s("sheet-pdf");
    const RunResult r = impulse({"sheet", "7.1", "head-on-inelastic", "--answers", "--format", "pdf", "--out", s.dir.string()});
    CAPTURE(r.err);
    REQUIRE(r.code == 0);
    CHECK(fileText(s / "sheet.pdf").rfind("%PDF-", 0) == 0);
    CHECK(fs::file_size(s / "sheet.pdf") > 10000);
    CHECK(has(fileText(s / "sheet.tex"), "\\documentclass"));
    CHECK(has(r.out, "sheet.pdf"));

    // No pdflatex on PATH: a clear error, exit 1.
    impulse_tests::RunOptions o;
    o.lessonsDir = std::string(IMPULSE_LESSONS_DIR);
    const RunResult none = impulse_tests::runProcess(
        "/usr/bin/env", {"PATH=" + (s / "empty-path"), IMPULSE_EXE, "sheet", "7.1", "--format", "pdf", "--out", s / "none"}, o);
    CHECK(none.code == 1);
    CHECK(has(none.err, "pdflatex"));
    CHECK(has(none.err, "texlive-latex-base"));
}

TEST_CASE("sheet: what a textbook adds, the angles of the velocities after and the kinetic energy (seed 7.1)") {
    Scratch s("sheet-angles");
    const RunResult r = impulse({"sheet", "7.1", "--format", "tex", "--out", s.dir.string()});
    CAPTURE(r.err);
    REQUIRE(r.code == 0);
    const std::string tex = fileText(s / "7.1-oblique-balls.tex");
    // n at 30 degrees; v1+ = 2.165 n - 5 p: at atan(3.2476 / 4.375) = -36.59 degrees to +x and
    // acos(2.165 / 5.449) = 66.59 degrees to n; v2+ = 6.495 n: 30 degrees to +x, along n. The
    // paths part at 66.59 degrees.
    CHECK(has(tex, "-36.59^\\circ$ (counter-clockwise from +x), at $66.59^\\circ$ to the normal"));
    CHECK(has(tex, "$30^\\circ$ (counter-clockwise from +x), at $0^\\circ$ to the normal"));
    CHECK(has(tex, "The angle between the two paths after: $66.59^\\circ$"));
    // T- = 100 / 2 = 50 J; T+ = (2.165^2 + 5^2 + 6.495^2) / 2 = 35.94 J.
    CHECK(has(tex, "T_- = 50\\,\\mathrm{J}"));
    CHECK(has(tex, "T_+ = 35.94\\,\\mathrm{J}"));
}

TEST_CASE("sheet: a multi-collision summary gives the kinetic energy before and after each event") {
    Scratch s("sheet-summary");
    // Newton's cradle: equal balls, elastic: each impact passes the speed on, T is the same before
    // and after every one (m v^2 / 2 of the one moving ball).
    const RunResult r = impulse({"sheet", "newtons-cradle", "--format", "tex", "--out", s.dir.string()});
    CAPTURE(r.err);
    REQUIRE(r.code == 0);
    const std::string tex = fileText(s / "newtons-cradle.tex");
    const size_t summary = at(tex, "\\subsubsection*{Summary}");
    const std::string table = tex.substr(summary);
    CHECK(has(table, "$T_-$ (J) & $T_+$ (J)"));
    // Each ball of 0.1 kg hands on 2 m/s: T = 0.1 * 2^2 / 2 = 0.2 J before and after each of the
    // three impacts, j = -m v = -0.2 N s.
    size_t rows = 0;
    for (size_t p = table.find("& $-0.2$ & $0.2$ & $0.2$ \\\\"); p != std::string::npos;
         p = table.find("& $-0.2$ & $0.2$ & $0.2$ \\\\", p + 1))
        ++rows;
    CHECK(rows == 3);
}

TEST_CASE("sheet --help teaches several lessons, --answers, --fragment, --title, --name and --format pdf") {
    const RunResult r = impulse({"sheet", "--help"});
    CHECK(r.code == 0);
    for (const char* w : {"--answers", "--fragment", "--title", "--name", "pdf", "texlive-latex-base",
                          "impulse sheet 7.1 7.2 head-on-inelastic", "NAME-answers"})
        CHECK_MESSAGE(has(r.out, w), "sheet --help lacks '" << w << "'");
}

TEST_CASE("sheet: two lessons of one file name from two folders keep their own figures (STEM and STEM-2)") {
    Scratch s("sheet-same-stem");
    fs::create_directories(s.dir / "a");
    fs::create_directories(s.dir / "b");
    fs::copy_file(std::string(IMPULSE_LESSONS_DIR) + "/7.1-oblique-balls.toml", s.dir / "a" / "ex.toml");
    fs::copy_file(std::string(IMPULSE_LESSONS_DIR) + "/7.2-spinning-boxes.toml", s.dir / "b" / "ex.toml");
    const RunResult r = impulse({"sheet", (s.dir / "a" / "ex.toml").string(), (s.dir / "b" / "ex.toml").string(), "--out",
                                 (s.dir / "out").string()});
    CAPTURE(r.err);
    REQUIRE(r.code == 0);
    const std::string md = fileText(s.dir / "out" / "sheet.md");
    CHECK(has(md, "ex-question.svg"));
    CHECK(has(md, "ex-2-question.svg"));
    CHECK(fs::exists(s.dir / "out" / "ex-question.png"));
    CHECK(fs::exists(s.dir / "out" / "ex-2-question.png"));
    // Different scenes, so different pictures.
    CHECK(fileText(s.dir / "out" / "ex-question.svg") != fileText(s.dir / "out" / "ex-2-question.svg"));
}
