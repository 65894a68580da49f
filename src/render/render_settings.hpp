// What `impulse render` is asked to do: options from the lesson's [render] table and the
// command line, in one struct (the command line wins).
#pragma once

#include <array>
#include <optional>
#include <string>

namespace impulse {

// The overlays a lecture can switch on and off, by the names used in lessons and on the
// command line.
struct Overlays {
    bool velocity = true;       // velocity arrows at each centre
    bool momentum = false;      // momentum arrows (m v)
    bool spin = true;           // curved arrows for angular velocity
    bool contact = true;        // the contact point at impact
    bool normal = true;         // the line of action n and its perpendicular p at impact
    bool impulse = true;        // the equal and opposite impulses at impact
    bool centreOfMass = false;  // the system's centre of mass
    bool labels = true;         // body names with mass and speed
    bool time = true;           // the time readout
    bool energy = true;         // kinetic energy and momentum readout
    bool energyPlot = false;    // an inset chart of kinetic energy and momentum up to the frame's time
    bool joints = true;         // hinge symbols, ropes, weld seams, the swing traced
    bool blows = true;          // a blow's J as an arrow at its instant
    bool arms = false;          // at impact: the arms r1, r2 from each centre of mass to the contact point
    bool friction = false;      // at impact: the friction impulse jt p, and the total impulse j n + jt p
    bool incoming = false;      // after an impact: the velocity before it, faded, beside the velocity after
    bool angles = false;        // at impact: incidence and rebound against n, the line of centres, paths after
    bool trail = false;         // each body's path so far (in a still, the whole range's path)
    bool potential = false;     // with gravity: potential energy m g h and the total in the readout and inset
};

// Sets one overlay by name (the names of lessonOverlayNames()); false if the name is unknown.
bool setOverlay(Overlays& o, const std::string& name, bool on);

// A figure for the printed page (a sheet's vector figures): no grid and no title, the labels
// sized to `labelPt` on the page, the figure cropped to what is drawn and at most `widthPt` wide
// and `heightPt` high.
struct PrintFigure {
    double widthPt = 360, heightPt = 240;  // a column of an A4 page with 2.2 cm margins is 472 pt
    double labelPt = 8.5;                  // a body's label's em; the others keep their ratio to it
};

// What the camera frames: the whole motion over the range, or the impacts (the contact points and
// the bodies in each contact, filling half the frame).
enum class Framing { Motion, Impact };

// "motion" or "impact" (the names of --frame and [render] frame); none for another name.
std::optional<Framing> framingNamed(const std::string& name);

struct RenderSettings {
    int width = 1280, height = 720;
    double fps = 30;
    std::optional<double> from, to;  // s; defaults around the collisions
    // > 1: lesson time runs this many times slower near impacts. Unset: none, except with the default
    // range that tells the whole story, which sets defaultSlowMotion()'s (timeline.hpp).
    std::optional<double> slowMotion;
    std::optional<double> slowWindow;  // s of lesson time either side of an impact that is slowed (0.1)
    bool still = false;              // the frames are stills (the trail overlay then draws the whole path)
    Overlays overlays;
    std::string theme = "light";     // light, dark, or a theme file
    std::optional<std::array<double, 4>> camera;  // xmin, ymin, xmax, ymax (m); default: automatic
    std::optional<PrintFigure> print;             // a vector figure for print, not a frame of the screen
    // Unset: the impact for `--still impact` (each impact's stills framed on it), the motion otherwise.
    std::optional<Framing> frame;
    double minBodyPx = 16;        // no body is drawn smaller across than this (px at 720 lines); 0: true size
    bool placeLabels = true;      // false: labels where their painters put them, overlaps and all (for tests)
};

}  // namespace impulse
