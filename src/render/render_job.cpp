#include "render_job.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "canvas.hpp"
#include "frame_painter.hpp"
#include "offscreen_context.hpp"
#include "png_writer.hpp"
#include "render_error.hpp"
#include "timeline.hpp"
#include "video_pipe.hpp"

namespace impulse {
namespace fs = std::filesystem;

RenderSettings settingsFromLesson(const Lesson& lesson) {
    RenderSettings s;
    const LessonRender& r = lesson.render;
    s.from = r.from;
    s.to = r.to;
    if (r.fps) s.fps = *r.fps;
    if (r.slowMotion) s.slowMotion = *r.slowMotion;
    if (r.slowWindow) s.slowWindow = *r.slowWindow;
    s.camera = r.camera;
    if (r.theme) s.theme = *r.theme;
    for (const auto& name : r.show) setOverlay(s.overlays, name, true);
    for (const auto& name : r.hide) setOverlay(s.overlays, name, false);
    return s;
}

namespace {

// The frames to draw: (time, file name, slowed?).
struct Frame {
    double time;
    std::string file;
    bool slow;
};

std::string frameName(int k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "frame_%05d.png", k);
    return buf;
}

std::vector<Frame> stillFrames(const std::string& still, const SimulationResult& r, double fps) {
    std::vector<Frame> out;
    if (still == "impact") {
        // Just before, at and just after each collision (one frame interval either side).
        const double dt = 1.0 / fps;
        for (size_t k = 0; k < r.collisions.size(); ++k) {
            const double t = r.collisions[k].time;
            const std::string tag = "impact" + std::to_string(k + 1);
            out.push_back({t - dt, tag + "_before.png", false});
            out.push_back({t, tag + "_at.png", false});
            out.push_back({t + dt, tag + "_after.png", false});
        }
        return out;
    }
    char* end = nullptr;
    const double t = std::strtod(still.c_str(), &end);
    if (end == still.c_str() || *end != '\0' || !std::isfinite(t))
        throw RenderError("--still takes a time in seconds or 'impact', not '" + still + "'");
    char name[64];
    std::snprintf(name, sizeof name, "still_t%.4f.png", t);
    out.push_back({t, name, false});
    return out;
}

// Makes the output folder (true if this run created it), checks that a file can be written in
// it, and removes the frames of an earlier render there (frame_NNNNN.png only), so the folder
// holds exactly this render's frames.
bool prepareOutput(const std::string& dir, bool stills) {
    std::error_code ec;
    const bool existed = fs::exists(dir, ec);
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) throw RenderError("cannot create the output folder " + dir + ": " + ec.message());
    const fs::path probe = fs::path(dir) / ".impulse-write-test";
    {
        std::ofstream f(probe);
        if (!f) {
            if (!existed) fs::remove(dir, ec);
            throw RenderError("cannot write into the output folder " + dir + " (permission denied?)");
        }
    }
    fs::remove(probe, ec);
    if (!stills)
        for (const auto& entry : fs::directory_iterator(dir, ec)) {
            const std::string name = entry.path().filename().string();
            const bool frame = name.size() == 15 && name.rfind("frame_", 0) == 0 && name.substr(11) == ".png" &&
                               name.find_first_not_of("0123456789", 6) == 11;
            if (frame && entry.is_regular_file()) fs::remove(entry.path(), ec);
        }
    return !existed;
}

}  // namespace

RenderSummary renderLesson(const Lesson& lesson, const RenderSettings& given, const RenderJob& job,
                           const std::string& argv0) {
    const auto started = std::chrono::steady_clock::now();
    RenderSettings s = given;
    if (s.width < 1 || s.height < 1 || s.width > OffscreenContext::kMaxSize || s.height > OffscreenContext::kMaxSize)
        throw RenderError("--size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                          " is out of range (1 to " + std::to_string(OffscreenContext::kMaxSize) + " each way)");
    if (!(s.fps > 0) || !std::isfinite(s.fps)) throw RenderError("--fps must be greater than 0");
    if (job.outDir.empty()) throw RenderError("--out DIR is required: the folder for the frames");

    // Everything that can fail cheaply fails before any frame is drawn.
    const Theme theme = loadTheme(s.theme, argv0);
    const FontAtlas font(theme.fontPath);
    std::optional<VideoPipe> video;
    if (!job.video.empty() && job.still) throw RenderError("--video and --still cannot be combined");

    // The motion: the lesson's own run decides the default time range; the run is then extended
    // to the end of that range, so bodies keep colliding after the lesson's first collision.
    const SimulationResult first = solveLesson(lesson);
    const auto [defFrom, defTo] = defaultTimeRange(first, lesson.settings.duration);
    const double end = s.to.value_or(defTo);
    WorldSettings ws = lesson.settings;
    ws.duration = std::max(end, lesson.settings.duration.value_or(0.0));
    const SimulationResult result = ws.duration > 0 ? simulate(lesson.bodies, ws) : first;

    std::vector<Frame> frames;
    std::vector<double> times;
    if (job.still) {
        frames = stillFrames(*job.still, result, s.fps);
        for (const auto& f : frames) times.push_back(f.time);
        if (frames.empty()) throw RenderError("--still impact: this lesson has no collision to show");
    } else {
        const Timeline tl = makeTimeline(result, s, lesson.settings.duration);
        s.from = tl.from;
        s.to = tl.to;
        times = tl.times;
        for (size_t k = 0; k < tl.times.size(); ++k) {
            bool slow = false;
            if (s.slowMotion > 1)
                for (const auto& c : result.collisions) slow = slow || std::abs(tl.times[k] - c.time) < s.slowWindow;
            frames.push_back({tl.times[k], frameName(int(k)), slow});
        }
    }
    if (!s.from) s.from = times.front();
    if (!s.to) s.to = times.back();

    // Every option is checked by now: only then is the output folder made (or emptied of old frames).
    if (!job.video.empty()) VideoPipe::checkPath(job.video);
    const bool createdFolder = prepareOutput(job.outDir, job.still.has_value());
    const Camera camera = frameMotion(result, times, s.width, s.height, s.camera);
    OffscreenContext gl(s.width, s.height);
    Canvas canvas(s.width, s.height, font);
    const FramePainter painter(lesson, result, theme, camera, s);
    if (!job.video.empty()) video.emplace(job.video, s.width, s.height, s.fps);

    RenderSummary summary;
    summary.width = s.width;
    summary.height = s.height;
    summary.from = *s.from;
    summary.to = *s.to;
    try {
        FrameWriter writer(s.width, s.height);
        std::vector<std::uint8_t> rgb;
        for (size_t k = 0; k < frames.size(); ++k) {
            painter.paint(canvas, frames[k].time, frames[k].slow);
            gl.readRGB(rgb);
            if (video) video->write(rgb);
            const std::string path = (fs::path(job.outDir) / frames[k].file).string();
            summary.files.push_back(path);
            writer.push(path, rgb);
            if (job.progress) job.progress(int(k + 1), int(frames.size()));
        }
        writer.finish();
        if (video) video->finish();
    } catch (...) {
        if (!job.keepPartial) {
            std::error_code ec;
            for (const auto& f : summary.files)
                if (fs::is_regular_file(f, ec)) fs::remove(f, ec);  // only what this run wrote
            if (createdFolder && fs::is_empty(job.outDir, ec)) fs::remove(job.outDir, ec);
        }
        throw;
    }
    summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return summary;
}

}  // namespace impulse
