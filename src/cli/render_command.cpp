#include "lesson_input.hpp"
#include "render_command.hpp"

#include <unistd.h>

#include <iostream>

#include "lesson/bundled_lessons.hpp"
#include "lesson/inverse_question.hpp"
#include "lesson/suggest.hpp"
#include "render/render_error.hpp"
#include "render/render_job.hpp"

namespace impulse {

CLI::App* addRenderCommand(CLI::App& app, RenderOptions& o) {
    CLI::App* cmd = app.add_subcommand("render", "Render a lesson offscreen to PNG or SVG frames (and a video) for a lecture");
    cmd->add_option("LESSON", o.lesson, "Lesson file (.toml) or bundled lesson name")->required();
    cmd->add_option("--out", o.out, "Folder for the frames: DIR/frame_00000.png, ... (created if missing)")->required();
    cmd->add_option("--size", o.size, "Frame size WxH in pixels (default 1280x720, at most 16384 each way)");
    cmd->add_option("--fps", o.fps, "Frames per second of lesson time (default 30, or [render] fps)");
    cmd->add_option("--from", o.from, "Start time in s (default: a little before the first impact)");
    cmd->add_option("--to", o.to,
                    "End time in s (default: the lesson's duration, or the whole story: until no collision for 1 s "
                    "and every body seen leaving or at rest, at most 10 s after the first impact, in slow motion "
                    "near each impact)");
    cmd->add_option("--still", o.still,
                    "One frame at time T (s), or 'impact' for the instants just before, at and just after each "
                    "collision (impactN_before/at/after.png)");
    cmd->add_option("--format", o.format,
                    "png (default) or svg: SVG 1.1 of the same scene, layout, overlays and theme, its labels as text "
                    "(selectable); frame_00000.svg, ..., stills still_tT.svg, impactN_at.svg; needs no OpenGL")
        ->check(CLI::IsMember({"png", "svg"}));
    cmd->add_option("--frame", o.frame,
                    "What the camera frames: motion (the whole motion over the range) or impact (the contact points "
                    "and the bodies in each contact, filling half the frame; a large static body only near the "
                    "contact). Default: impact for --still impact (each impact's stills framed on it), else motion, "
                    "or [render] frame")
        ->check(CLI::IsMember({"motion", "impact"}));
    cmd->add_option("--video", o.video, "Also write FILE.mp4 or FILE.gif by piping the frames to ffmpeg");
    cmd->add_option("--theme", o.theme, "light (default), dark, or a theme file like assets/theme-light.toml");
    cmd->add_option("--show", o.show,
                    "Overlays to switch on, comma-separated: velocity, momentum, spin, contact, normal, impulse, "
                    "centre_of_mass, labels, time, energy, energy_plot (an inset chart of kinetic energy and momentum), "
                    "joints (hinges, ropes, weld seams, the swing traced), blows (a blow's J), arms (r1 and r2 from "
                    "each centre of mass to the contact), friction (the friction impulse jt p and the total impulse), "
                    "incoming (the velocity before an impact, faded, beside the velocity after), angles (incidence "
                    "and rebound against n, the line of centres, the angle between the paths after), trail (each "
                    "body's path so far; the whole path in a still), potential (with gravity: m g h and the total "
                    "energy in the readout and the energy_plot inset)")
        ->delimiter(',');
    cmd->add_option("--hide", o.hide, "Overlays to switch off (same names)")->delimiter(',');
    cmd->add_option("--slow-motion", o.slowMotion,
                    "Slow lesson time down by this factor near each impact (1: none; default none, except in the "
                    "default range: enough to see each impact at the frame rate, said in the time readout)");
    cmd->add_flag("--keep-partial", o.keepPartial, "On an error, keep the frames already written");
    cmd->add_flag("--quiet", o.quiet, "No progress bar and no summary");
    cmd->footer(
        "Defaults come from the lesson's [render] table, then these options. Overlays on by default: velocity, spin,\n"
        "contact, normal, impulse, labels, time, energy, joints, blows. A body smaller than 16 px across (at 720 lines)\n"
        "is drawn enlarged to that size, and the frame says so under the title (\"not to scale: ...\"). Labels are\n"
        "placed clear of each other, the bodies, arrow heads and readouts (with a leader line when moved away);\n"
        "the readouts and the energy_plot inset go to a corner no body reaches.\n"
        "Examples:\n"
        "  impulse render lessons/7.2-spinning-boxes.toml --out frames/7.2\n"
        "  impulse render 7.1 --out stills --still impact --size 1920x1080\n"
        "  impulse render 7.2 --out slides --still 0 --format svg\n"
        "  impulse render ball-dropped --out drop --fps 60 --show momentum --hide energy --video drop.mp4");
    addSolverFlags(cmd, o.solver);
    return cmd;
}

namespace {

void parseSize(const std::string& text, RenderSettings& s) {
    const size_t x = text.find('x');
    int w = 0, h = 0;
    try {
        size_t end1 = 0, end2 = 0;
        if (x == std::string::npos) throw std::invalid_argument("");
        w = std::stoi(text.substr(0, x), &end1);
        h = std::stoi(text.substr(x + 1), &end2);
        if (end1 != x || end2 != text.size() - x - 1) throw std::invalid_argument("");
    } catch (const std::exception&) {
        throw RenderError("--size takes WIDTHxHEIGHT in pixels, e.g. 1280x720, not '" + text + "'");
    }
    s.width = w;
    s.height = h;
}

void applyOverlays(const std::vector<std::string>& names, bool on, RenderSettings& s) {
    for (const auto& name : names) {
        if (setOverlay(s.overlays, name, on)) continue;
        std::string msg = std::string(on ? "--show" : "--hide") + ": unknown overlay '" + name + "'";
        if (auto sug = closestMatch(name, lessonOverlayNames())) msg += "; did you mean '" + *sug + "'?";
        msg += " The overlays are:";
        for (const std::string& known : lessonOverlayNames()) msg += " " + known;
        throw RenderError(msg);
    }
}

}  // namespace

int runRender(const RenderOptions& o, const std::string& argv0) {
    try {
        Lesson lesson = lessonAnswered(loadLessonArgument(o.lesson, argv0));  // [find]: its value
        applySolverFlags(o.solver, lesson);
        RenderSettings s = settingsFromLesson(lesson);
        if (!o.size.empty()) parseSize(o.size, s);
        if (o.fps) s.fps = *o.fps;
        if (o.from) s.from = *o.from;
        if (o.to) s.to = *o.to;
        if (o.slowMotion) s.slowMotion = *o.slowMotion;
        if (o.theme) s.theme = *o.theme;
        if (o.frame) s.frame = framingNamed(*o.frame);
        applyOverlays(o.show, true, s);
        applyOverlays(o.hide, false, s);

        RenderJob job;
        job.outDir = o.out;
        job.still = o.still;
        job.video = o.video;
        job.format = o.format;
        job.keepPartial = o.keepPartial;
        const bool bar = !o.quiet && isatty(STDERR_FILENO);
        if (bar)
            job.progress = [](int done, int total) {
                const int width = 40, filled = total ? done * width / total : width;
                std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done
                          << "/" << total << " frames" << std::flush;
                if (done == total) std::cerr << "\n";
            };
        const RenderSummary r = renderLesson(lesson, s, job);
        if (!o.quiet) {
            std::cout << "wrote " << r.files.size() << " frame" << (r.files.size() == 1 ? "" : "s") << " (" << r.width
                      << "x" << r.height << ", t = " << r.from << " to " << r.to << " s) to " << o.out << " in "
                      << r.seconds << " s (" << (r.seconds > 0 ? r.files.size() / r.seconds : 0) << " frames/s)";
            if (!o.video.empty()) std::cout << "; video " << o.video;
            std::cout << "\n";
        }
        return 0;
    } catch (const LessonError& e) {
        std::cerr << e.what() << "\n";
    } catch (const RenderError& e) {
        std::cerr << "impulse render: error: " << e.what() << "\n";
    } catch (const std::exception& e) {
        std::cerr << "impulse render: error: " << e.what() << "\n";
    }
    return 1;
}

}  // namespace impulse
