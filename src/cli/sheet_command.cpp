#include "sheet_command.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "explain/answer_key.hpp"
#include "explain/exercise_sheet.hpp"
#include "explain/problem_sheet.hpp"
#include "lesson_input.hpp"
#include "pdflatex.hpp"
#include "lesson/bundled_lessons.hpp"
#include "render/render_error.hpp"
#include "render/render_job.hpp"

namespace impulse {
namespace fs = std::filesystem;

CLI::App* addSheetCommand(CLI::App& app, SheetOptions& o) {
    CLI::App* cmd = app.add_subcommand("sheet", "Write an exercise sheet (Markdown, LaTeX or PDF) with its figures");
    cmd->add_option("LESSON", o.lessons,
                    "Lesson files (.toml) or bundled lesson names: one exercise each, numbered in this order")
        ->required();
    cmd->add_option("--format", o.format,
                    "md (Markdown with $...$ math, as GitHub shows it; default), tex (for pdflatex), or pdf (the .tex "
                    "compiled by pdflatex, the .tex left beside it)")
        ->check(CLI::IsMember({"md", "tex", "pdf"}));
    cmd->add_option("--out", o.out, "Folder for the sheet and its figures (created if missing)")->required();
    cmd->add_option("--name", o.name,
                    "The sheet's file name without extension (default: the lesson file's name for one lesson, "
                    "'sheet' for several)");
    cmd->add_option("--title", o.title,
                    "The sheet's title (default: the lesson's title for one lesson, 'Problem sheet' for several)");
    cmd->add_flag("--no-solution", o.noSolution, "A handout: the question, the figure and the given data, no solution");
    cmd->add_flag("--answers", o.answers,
                  "Add an answer key (final numbers only) at the end; with --no-solution as its own file NAME-answers");
    cmd->add_flag("--fragment", o.fragment,
                  "LaTeX only: the body without preamble or \\documentclass, to \\input into a course's own sheet "
                  "(which loads amsmath and graphicx)");
    cmd->footer(
        "Writes DIR/NAME.md, .tex or .pdf (NAME-handout.* with --no-solution; NAME-answers.* with --answers\n"
        "and --no-solution). Several lessons make one sheet: 'Exercise 1', 'Exercise 2', ... in the order given.\n"
        "Each lesson's figures are named by its file name STEM: STEM-question (the lesson at t = 0 as given, or at\n"
        "[sheet] figure_time, with the velocities and spins of that instant: what 'impulse render LESSON --still 0'\n"
        "draws) and, with the solution, STEM-impact (n, p and the impulses at the first impact). Each as a 1280x720\n"
        "PNG for slides and as the vector figure the sheet shows, cropped to the bodies for print: STEM-question.svg\n"
        "in Markdown, STEM-question.pdf in LaTeX (pdflatex and graphicx: no other package or tool). Two lessons\n"
        "of one file name (from two folders) are STEM and STEM-2, in the order given.\n"
        "The solution has the steps of 'impulse solve' with the equations in LaTeX and the numbers substituted, and\n"
        "what a textbook adds: each velocity's angle to n and to +x, the angle between the paths, the kinetic\n"
        "energy before and after. The answer key lists each moving body's velocity and spin after each event (or\n"
        "the value a [find] lesson asks for).\n"
        "--format pdf runs pdflatex (Debian package texlive-latex-base) in DIR.\n"
        "Examples:\n"
        "  impulse sheet 7.1 --out sheets\n"
        "  impulse sheet lessons/7.2-spinning-boxes.toml --format tex --out sheets && pdflatex -output-directory "
        "sheets sheets/7.2-spinning-boxes.tex\n"
        "  impulse sheet 7.2 --out handouts --no-solution\n"
        "  impulse sheet 7.1 7.2 head-on-inelastic --title 'Week 3: collisions' --name week3 --answers --format pdf "
        "--out week3\n"
        "  impulse sheet 7.1 7.2 --name week3 --no-solution --answers --format tex --out week3   (handout + key)\n"
        "  impulse sheet 7.2 --fragment --format tex --out course   (then \\input{course/7.2-spinning-boxes})");
    return cmd;
}

namespace {

// The shortest text that reads back as the same double: --still parses it back exactly.
std::string exactTime(double t) {
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, t).ptr);
}

// One still frame of the lesson at time t, through the render job (its --still path), moved to
// dir/file. `impact`: with the contact point, n, p and the impulses (drawn from the impact on).
// format: png (a frame, as `impulse render --still` draws it) or svg/pdf (the same drawing for
// print: cropped to the bodies, no grid, labels sized for the page).
void renderFigure(const Lesson& lesson, const std::string& dir, double t, const std::string& file, bool impact,
                  const std::string& format) {
    RenderSettings s = settingsFromLesson(lesson);
    // What the question needs, whatever the lesson's [render] table says: motion, spin and names.
    s.overlays.velocity = s.overlays.spin = s.overlays.labels = true;
    s.overlays.contact = s.overlays.normal = s.overlays.impulse = impact;
    s.overlays.momentum = s.overlays.centreOfMass = s.overlays.time = s.overlays.energy = false;
    if (format != "png") s.print = PrintFigure{};
    RenderJob job;
    job.outDir = dir;
    job.still = exactTime(t);
    job.format = format;
    const RenderSummary r = renderLesson(lesson, s, job);
    std::error_code ec;
    fs::rename(r.files.at(0), fs::path(dir) / file, ec);
    if (ec) throw RenderError("cannot write " + (fs::path(dir) / file).string() + ": " + ec.message());
}

// The question's instant: the lesson's figure_time, t = 0 unless it says otherwise, as given.
// At an impact's (or a blow's) own instant, stateAt gives the state after it: the figure is then
// drawn a nanosecond before, where the bodies touch (to 1e-9 of their speed) and the arrows show
// the velocities given, not the answer.
double questionTime(const Lesson& lesson, const SimulationResult& result) {
    const double t = lesson.sheet.figureTime.value_or(0.0);
    for (const CollisionRecord& c : result.collisions)
        if (c.time == t) return t - 1e-9;
    return t;
}

}  // namespace

namespace {

// One exercise: the lesson solved, its figures written to dir, its document.
struct Exercise {
    Lesson lesson;
    std::optional<FindAnswer> find;  // a [find] lesson's sheet is of the lesson with the value found
    SimulationResult result;
    SheetDocument doc;
};

// stems: the figure names taken so far; two lessons of one file name (from two folders) get
// STEM, STEM-2, ... so that one's figures do not overwrite the other's.
Exercise writeExercise(const std::string& arg, const SheetOptions& o, const std::string& argv0,
                       std::vector<std::string>& stems) {
    Exercise x;
    x.lesson = lessonAnswered(loadLessonArgument(arg, argv0), &x.find);
    x.result = solveLesson(x.lesson);
    const std::string base = fs::path(x.lesson.path).stem().string();
    std::string stem = base;
    for (int k = 2; std::find(stems.begin(), stems.end(), stem) != stems.end(); ++k) stem = base + "-" + std::to_string(k);
    stems.push_back(stem);
    SheetSettings ss;
    ss.solution = !o.noSolution;
    ss.find = x.find ? &*x.find : nullptr;
    // Each figure twice: a PNG frame (for slides) and the vector figure the sheet shows (SVG
    // in Markdown, PDF in LaTeX).
    const std::string vector = o.format == "md" ? "svg" : "pdf";
    const double question = questionTime(x.lesson, x.result), impact = x.result.collisions.front().time;
    renderFigure(x.lesson, o.out, question, stem + "-question.png", false, "png");
    ss.questionFigure = stem + "-question." + vector;
    renderFigure(x.lesson, o.out, question, ss.questionFigure, false, vector);
    ss.questionTime = question < 0 ? 0.0 : question;
    if (ss.solution) {
        renderFigure(x.lesson, o.out, impact, stem + "-impact.png", true, "png");
        ss.impactFigure = stem + "-impact." + vector;
        renderFigure(x.lesson, o.out, impact, ss.impactFigure, true, vector);
    }
    x.doc = exerciseSheet(x.lesson, x.result, ss);
    return x;
}

// The answer key of the exercises, under its own heading (one subheading per exercise when
// there are several).
void appendKey(SheetDocument& doc, const std::vector<Exercise>& exercises, bool numbered) {
    for (size_t k = 0; k < exercises.size(); ++k) {
        const Exercise& x = exercises[k];
        if (numbered) doc.heading(exerciseHeading(k + 1, x.lesson.title), 3);
        appendAnswers(doc, x.lesson, x.result, x.find ? &*x.find : nullptr);
    }
}

// Writes doc as DIR/FILE.md or .tex (and compiles the .tex for pdf); returns the file the user
// asked for.
fs::path writeDocument(const SheetDocument& doc, const SheetOptions& o, const std::string& file) {
    const fs::path path = fs::path(o.out) / (file + (o.format == "md" ? ".md" : ".tex"));
    std::ofstream out(path, std::ios::binary);
    if (!out || !(out << (o.format == "md" ? markdownSheet(doc) : latexSheet(doc, o.fragment))) || !out.flush())
        throw RenderError("cannot write " + path.string() + ": " + std::strerror(errno));
    out.close();
    return o.format == "pdf" ? compileLatex(path) : path;
}

}  // namespace

int runSheet(const SheetOptions& o, const std::string& argv0) {
    if (o.fragment && o.format != "tex") {
        std::cerr << "impulse sheet: error: --fragment is a LaTeX body to \\input: use it with --format tex, not "
                  << o.format << "\n";
        return 2;
    }
    try {
        std::vector<Exercise> exercises;
        std::vector<std::string> stems;
        for (const std::string& arg : o.lessons) exercises.push_back(writeExercise(arg, o, argv0, stems));
        const bool several = exercises.size() > 1;
        const std::string name = !o.name.empty() ? o.name
                                 : several      ? std::string("sheet")
                                                : fs::path(exercises[0].lesson.path).stem().string();
        SheetDocument doc;
        if (several) {
            std::vector<SheetDocument> docs;
            for (const Exercise& x : exercises) docs.push_back(x.doc);
            doc = problemSheet(o.title.empty() ? "Problem sheet" : o.title, docs);
        } else {
            doc = exercises[0].doc;
            if (!o.title.empty()) doc.title = o.title;
        }
        std::vector<fs::path> written;
        if (o.answers && !o.noSolution) {
            doc.heading("Answers", 2);
            appendKey(doc, exercises, several);
        }
        written.push_back(writeDocument(doc, o, name + (o.noSolution ? "-handout" : "")));
        if (o.answers && o.noSolution) {
            SheetDocument key;
            key.title = doc.title + ": answers";
            appendKey(key, exercises, several);
            written.push_back(writeDocument(key, o, name + "-answers"));
        }
        for (const fs::path& f : written) std::cout << "wrote " << f.string() << "\n";
        std::cout << "with the figures of " << exercises.size() << (several ? " exercises" : " exercise") << " in "
                  << o.out << " (each as ." << (o.format == "md" ? "svg" : "pdf") << " and .png)\n";
        return 0;
    } catch (const LessonError& e) {
        std::cerr << e.what() << "\n";
    } catch (const std::exception& e) {
        std::cerr << "impulse sheet: error: " << e.what() << "\n";
    }
    return 1;
}

}  // namespace impulse
