// Draws one frame of a lesson: the grid, the bodies at time t, and the overlays a lecture needs.
// Reads the simulation; never changes it.
#pragma once

#include "camera.hpp"
#include "drawing.hpp"
#include "chart.hpp"
#include <optional>
#include <utility>
#include "joint_painter.hpp"
#include "overlay_trail.hpp"
#include "lesson/lesson.hpp"
#include "render_settings.hpp"
#include "theme.hpp"

namespace impulse {

class FramePainter {
public:
    FramePainter(const Lesson& lesson, const SimulationResult& result, const Theme& theme, const Camera& camera,
                 const RenderSettings& settings);

    // `slow`: the frame is in a slowed stretch (shown in the time readout).
    void paint(Drawing& drawing, double t, bool slow) const;

private:
    void grid(Drawing& c) const;
    void bodies(Drawing& c, const std::vector<Body>& state) const;
    void impactOverlays(Drawing& c, double t) const;
    void motionOverlays(Drawing& c, const std::vector<Body>& state) const;
    void labels(Drawing& c, const std::vector<Body>& state) const;
    // The title, the not-to-scale note, the time and energy readouts and the inset, each in the
    // first free corner of its own (readout_corner.hpp).
    void readouts(Drawing& c, double t, bool slow, const std::vector<Body>& state) const;
    // The inset's size (times `shrink`) and layout for this frame size, legible (see the .cpp); none
    // if no size fits.
    std::optional<std::pair<ChartSettings, ChartLayout>> insetLayout(const FontAtlas& font, double shrink) const;
    void energyPlot(Drawing& c, double t, const Vec2& origin, const ChartSettings& cs, const ChartLayout& layout) const;
    // Body i as drawn: its size times this (at least 1: a body smaller than settings.minBodyPx is enlarged).
    double drawnScale(int i) const { return enlarged_[size_t(i)]; }
    PixelBox bodyBox(const Body& b, int i) const;  // its bounding circle as drawn, on screen
    std::vector<PixelBox> bodyBoxes(const std::vector<Body>& state) const;
    Rgba bodyColor(int i) const;
    bool hasGravity() const;  // the potential overlay needs it
    double px(double sizeAt720) const { return sizeAt720 * camera_.height / 720.0; }

    const Lesson& lesson_;
    const SimulationResult& result_;
    const Theme& theme_;
    Camera camera_;
    RenderSettings settings_;
    JointPainter joints_;  // welds, pins, ropes, blows (after settings_: built from the members above)
    double velocityScale_ = 1, momentumScale_ = 1, impulseScale_ = 1, maxSpin_ = 1;  // pixels per unit
    std::vector<ChartSeries> energyHistory_;  // energy_plot: the whole range, drawn up to each frame's time
    Trails trails_;                           // the trail overlay's paths (sampled when it is on)
    std::vector<double> enlarged_;            // per body: drawnScale()
    std::vector<PixelBox> sweptBodies_;       // the boxes the moving bodies take over the range (readouts keep off)
};

}  // namespace impulse
