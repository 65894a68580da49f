#include "render_job.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "canvas.hpp"
#include "drawing.hpp"
#include "frame_painter.hpp"
#include "joint_painter.hpp"
#include "offscreen_context.hpp"
#include "png_writer.hpp"
#include "render_error.hpp"
#include "svg_writer.hpp"
#include "pdf_writer.hpp"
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
    if (r.frame) s.frame = framingNamed(*r.frame);  // the loader checked the name
    if (r.theme) s.theme = *r.theme;
    for (const auto& name : r.show) setOverlay(s.overlays, name, true);
    for (const auto& name : r.hide) setOverlay(s.overlays, name, false);
    return s;
}

namespace {

// The frames to draw: (time, file name, slowed?, which camera).
struct Frame {
    double time;
    std::string file;
    bool slow;
    size_t camera = 0;  // index into FrameContext::cameras
};

std::string frameName(int k, const std::string& ext) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "frame_%05d.", k);
    return buf + ext;
}

std::vector<Frame> stillFrames(const std::string& still, const SimulationResult& r, double fps, const std::string& ext) {
    std::vector<Frame> out;
    if (still == "impact") {
        // Just before, at and just after each collision (one frame interval either side).
        const double dt = 1.0 / fps;
        for (size_t k = 0; k < r.collisions.size(); ++k) {
            const double t = r.collisions[k].time;
            const std::string tag = "impact" + std::to_string(k + 1);
            out.push_back({t - dt, tag + "_before." + ext, false, k});
            out.push_back({t, tag + "_at." + ext, false, k});
            out.push_back({t + dt, tag + "_after." + ext, false, k});
        }
        return out;
    }
    char* end = nullptr;
    const double t = std::strtod(still.c_str(), &end);
    if (end == still.c_str() || *end != '\0' || !std::isfinite(t))
        throw RenderError("--still takes a time in seconds or 'impact', not '" + still + "'");
    char name[64];
    std::snprintf(name, sizeof name, "still_t%.4f.", t);
    out.push_back({t, name + ext, false});
    return out;
}

// The output folder: made if missing (remembering the highest folder this run created, so an
// error can take them away again), checked for writing, and emptied of an earlier render's
// frames (frame_NNNNN.EXT only, in this render's format), so it holds exactly this render's frames.
struct OutputFolder {
    fs::path dir;
    fs::path createdTop;  // empty if the folder existed

    static OutputFolder prepare(const std::string& dir, bool stills, const std::string& ext) {
        OutputFolder out{fs::absolute(dir), {}};
        std::error_code ec;
        for (fs::path p = out.dir; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
            out.createdTop = p;
            if (p == p.parent_path()) break;
        }
        fs::create_directories(out.dir, ec);
        if (ec || !fs::is_directory(out.dir))
            throw RenderError("cannot create the output folder " + dir + ": " + ec.message());
        const fs::path probe = out.dir / ".impulse-write-test";
        {
            std::ofstream f(probe);
            if (!f) {
                out.removeCreated();
                throw RenderError("cannot write into the output folder " + dir + " (permission denied?)");
            }
        }
        fs::remove(probe, ec);
        if (!stills)
            for (const auto& entry : fs::directory_iterator(out.dir, ec)) {
                const std::string name = entry.path().filename().string();
                const bool frame = name.size() == 12 + ext.size() && name.rfind("frame_", 0) == 0 &&
                                   name.substr(11) == "." + ext && name.find_first_not_of("0123456789", 6) == 11;
                if (frame && entry.is_regular_file()) fs::remove(entry.path(), ec);
            }
        return out;
    }

    // Removes the folders this run created, innermost first, as long as they are empty.
    void removeCreated() const {
        if (createdTop.empty()) return;
        std::error_code ec;
        for (fs::path p = dir;; p = p.parent_path()) {
            if (!fs::is_empty(p, ec) || !fs::remove(p, ec)) break;
            if (p == createdTop) break;
        }
    }
};

// The motion to draw and its range (timeline.hpp's lessonMotion, the one decision of the range,
// shared with `impulse run`), run to any still asked for too. Fills in s.from and s.to when they
// are not given, so the frames, the camera and the run all cover the same range; with the range
// that tells the whole story, and no slow motion asked for, the slow motion that shows each
// impact at the frame rate.
SimulationResult motionFor(const Lesson& lesson, RenderSettings& s, const RenderJob& job) {
    double also = -INFINITY;
    if (job.still && *job.still != "impact") {
        char* e = nullptr;
        const double t = std::strtod(job.still->c_str(), &e);
        if (e != job.still->c_str() && *e == '\0' && std::isfinite(t)) also = t;
    }
    LessonMotion m = lessonMotion(lesson, s.from, s.to, also);
    s.from = m.range.from;
    s.to = m.range.to;
    if (!s.slowMotion && m.range.story && !job.still) {
        const SlowMotion slow = defaultSlowMotion(m.result, s.fps);
        s.slowMotion = slow.factor;
        if (!s.slowWindow) s.slowWindow = slow.window;
    }
    return std::move(m.result);
}

// What every frame is painted from.
struct FrameContext {
    const Lesson& lesson;
    const SimulationResult& result;
    const Theme& theme;
    const std::vector<Camera>& cameras;
    const RenderSettings& settings;
};

// PNG frames (and the video): each drawing drawn by the canvas, read back, and encoded on the
// writer thread. `files` gets each path before it is written.
void writePngFrames(const FrameContext& f, const RenderJob& job, const std::vector<Frame>& frames, const fs::path& dir,
                    Drawing& drawing, std::vector<std::string>& files) {
    const RenderSettings& s = f.settings;
    OffscreenContext gl(s.width, s.height);
    Canvas canvas(s.width, s.height, drawing.font());
    std::vector<std::unique_ptr<FramePainter>> painters(f.cameras.size());  // made when first needed
    std::optional<VideoPipe> video;
    if (!job.video.empty()) video.emplace(job.video, s.width, s.height, s.fps);
    FrameWriter writer(s.width, s.height);
    std::vector<std::uint8_t> rgb;
    for (size_t k = 0; k < frames.size(); ++k) {
        auto& painter = painters[frames[k].camera];
        if (!painter) painter = std::make_unique<FramePainter>(f.lesson, f.result, f.theme, f.cameras[frames[k].camera], s);
        painter->paint(drawing, frames[k].time, frames[k].slow);
        canvas.draw(drawing);
        gl.readRGB(rgb);
        if (video) video->write(rgb);
        files.push_back((dir / frames[k].file).string());
        writer.push(files.back(), rgb);
        if (job.progress) job.progress(int(k + 1), int(frames.size()));
    }
    writer.finish();
    if (video) video->finish();
}

// A figure for print, painted until its labels are the page's size: the crop (and so the size
// of a pixel on the page) depends on the labels, so the text scale is corrected a few times
// (each pass lands within a few per cent of the last).
FigureFrame paintForPrint(const FrameContext& f, const Frame& frame, Drawing& drawing) {
    const RenderSettings& s = f.settings;
    Theme sized = f.theme;
    double scale = 1;
    FigureFrame figure;
    for (int pass = 0; pass < 3; ++pass) {
        FramePainter(f.lesson, f.result, sized, f.cameras[frame.camera], s).paint(drawing, frame.time, frame.slow);
        figure = printFrame(drawing, *s.print);
        const double labelPt = sized.labelSize * s.height / 720.0 * drawing.font().emPerSize() * figure.unit;  // its em
        scale = std::clamp(scale * s.print->labelPt / labelPt, 0.75, 3.0);
        sized.labelSize = f.theme.labelSize * scale, sized.readoutSize = f.theme.readoutSize * scale;
        sized.titleSize = f.theme.titleSize * scale;
    }
    return figure;
}

// SVG or PDF frames, written from the drawing as it is: no OpenGL.
void writeVectorFrames(const FrameContext& f, const RenderJob& job, const std::vector<Frame>& frames,
                       const fs::path& dir, Drawing& drawing, std::vector<std::string>& files) {
    std::vector<std::unique_ptr<FramePainter>> painters(f.cameras.size());
    for (size_t k = 0; k < frames.size(); ++k) {
        FigureFrame figure;
        if (f.settings.print) {
            figure = paintForPrint(f, frames[k], drawing);
        } else {
            auto& painter = painters[frames[k].camera];
            if (!painter)
                painter = std::make_unique<FramePainter>(f.lesson, f.result, f.theme, f.cameras[frames[k].camera], f.settings);
            painter->paint(drawing, frames[k].time, frames[k].slow);
            figure = screenFrame(drawing);
        }
        files.push_back((dir / frames[k].file).string());
        if (job.format == "svg") writeSvg(files.back(), drawing, figure);
        else writePdf(files.back(), drawing, figure);
        if (job.progress) job.progress(int(k + 1), int(frames.size()));
    }
}

// The cameras of the frames (Frame::camera picks one). A window given frames exactly that; framing
// the motion, one camera for every frame; framing the impact, one per impact for `--still impact`
// (its before, at and after share it), else one for the impacts in the range.
std::vector<Camera> camerasFor(const Lesson& lesson, const SimulationResult& result, const RenderSettings& s,
                               const RenderJob& job, const std::vector<double>& framed, std::vector<Frame>& frames) {
    const bool impactStills = job.still && *job.still == "impact";
    const Framing framing = s.frame.value_or(impactStills ? Framing::Impact : Framing::Motion);
    if (framing == Framing::Impact && !s.camera && !result.collisions.empty()) {
        if (impactStills) {
            std::vector<Camera> out;
            for (size_t k = 0; k < result.collisions.size(); ++k) out.push_back(frameImpacts(result, {k}, s.width, s.height));
            return out;
        }
        std::vector<size_t> shown;
        for (size_t k = 0; k < result.collisions.size(); ++k)
            if (result.collisions[k].time >= s.from.value_or(-INFINITY) && result.collisions[k].time <= s.to.value_or(INFINITY))
                shown.push_back(k);
        if (shown.empty())
            for (size_t k = 0; k < result.collisions.size(); ++k) shown.push_back(k);
        for (Frame& f : frames) f.camera = 0;
        return {frameImpacts(result, shown, s.width, s.height)};
    }
    for (Frame& f : frames) f.camera = 0;
    std::vector<Vec2> alsoShown = JointPainter::fixedPoints(lesson);
    Camera camera = frameMotion(result, framed, s.width, s.height, s.camera, alsoShown);
    if (!s.camera && !lesson.settings.blows.empty()) {
        // A blow's arrow is as long in pixels at any scale: framed once the scale is known.
        for (const Vec2& p : JointPainter::blowArrowEnds(lesson, camera)) alsoShown.push_back(p);
        camera = frameMotion(result, framed, s.width, s.height, s.camera, alsoShown);
    }
    return {camera};
}

}  // namespace

RenderSummary renderLesson(const Lesson& lesson, const RenderSettings& given, const RenderJob& job) {
    const auto started = std::chrono::steady_clock::now();
    RenderSettings s = given;
    // Phase: everything that can fail cheaply fails before anything is drawn or written.
    if (s.width < 1 || s.height < 1 || s.width > OffscreenContext::kMaxSize || s.height > OffscreenContext::kMaxSize)
        throw RenderError("--size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                          " is out of range (1 to " + std::to_string(OffscreenContext::kMaxSize) + " each way)");
    if (!(s.fps > 0) || !std::isfinite(s.fps)) throw RenderError("--fps must be greater than 0");
    if (job.outDir.empty()) throw RenderError("--out DIR is required: the folder for the frames");
    if (!job.video.empty() && job.still) throw RenderError("--video and --still cannot be combined");
    if (job.format != "png" && job.format != "svg" && job.format != "pdf")
        throw RenderError("--format takes png or svg, not '" + job.format + "'");
    if (!job.video.empty() && job.format != "png") throw RenderError("--video needs --format png (its frames)");
    if (!job.video.empty()) VideoPipe::checkPath(job.video);
    const Theme theme = loadTheme(s.theme);
    const FontAtlas font(theme.fontPath, 48.0f, job.format == "png");  // a vector file needs no glyph texture

    // Phase: the motion and the frames.
    s.still = job.still.has_value();
    const SimulationResult result = motionFor(lesson, s, job);
    std::vector<Frame> frames;
    std::vector<double> framed;  // the instants the camera frames
    if (job.still) {
        frames = stillFrames(*job.still, result, s.fps, job.format);
        if (frames.empty()) throw RenderError("--still impact: this lesson has no collision to show");
        // Stills are framed like the animation they come from (the whole motion).
        framed = makeTimeline(result, s, lesson.settings.duration).times;
        for (const auto& f : frames) framed.push_back(f.time);
    } else {
        const Timeline tl = makeTimeline(result, s, lesson.settings.duration);
        s.from = tl.from;
        s.to = tl.to;
        framed = tl.times;
        for (size_t k = 0; k < tl.times.size(); ++k) {
            const bool slow = s.slowMotion.value_or(1) > 1 && slowedAt(result, tl.times[k], s.slowWindow.value_or(0.1));
            frames.push_back({tl.times[k], frameName(int(k), job.format), slow});
        }
    }
    const std::vector<Camera> cameras = camerasFor(lesson, result, s, job, framed, frames);

    RenderSummary summary;
    summary.width = s.width;
    summary.height = s.height;
    summary.from = job.still ? frames.front().time : *s.from;
    summary.to = job.still ? frames.back().time : *s.to;

    // Phase: draw and write. From the moment the folder exists, an error takes back what this
    // run wrote (frames, the video, folders it created) unless asked to keep it.
    const OutputFolder out = OutputFolder::prepare(job.outDir, job.still.has_value(), job.format);
    try {
        Drawing drawing(s.width, s.height, font);
        const FrameContext ctx{lesson, result, theme, cameras, s};
        if (job.format == "png") writePngFrames(ctx, job, frames, out.dir, drawing, summary.files);
        else writeVectorFrames(ctx, job, frames, out.dir, drawing, summary.files);
    } catch (...) {
        if (!job.keepPartial) {
            std::error_code ec;
            for (const auto& f : summary.files)
                if (fs::is_regular_file(f, ec)) fs::remove(f, ec);  // only what this run wrote
            if (!job.video.empty() && fs::is_regular_file(job.video, ec)) fs::remove(job.video, ec);
            out.removeCreated();
        }
        throw;
    }
    // The files as the user named the folder.
    for (auto& f : summary.files) f = (fs::path(job.outDir) / fs::path(f).filename()).string();
    summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return summary;
}

}  // namespace impulse
