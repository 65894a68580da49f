#include "render_settings.hpp"

namespace impulse {

bool setOverlay(Overlays& o, const std::string& name, bool on) {
    bool* field = name == "velocity"         ? &o.velocity
                  : name == "momentum"       ? &o.momentum
                  : name == "spin"           ? &o.spin
                  : name == "contact"        ? &o.contact
                  : name == "normal"         ? &o.normal
                  : name == "impulse"        ? &o.impulse
                  : name == "centre_of_mass" ? &o.centreOfMass
                  : name == "labels"         ? &o.labels
                  : name == "time"           ? &o.time
                  : name == "energy"         ? &o.energy
                  : name == "energy_plot"    ? &o.energyPlot
                  : name == "joints"         ? &o.joints
                  : name == "blows"          ? &o.blows
                  : name == "arms"           ? &o.arms
                  : name == "friction"       ? &o.friction
                  : name == "incoming"       ? &o.incoming
                  : name == "angles"         ? &o.angles
                  : name == "trail"          ? &o.trail
                  : name == "potential"      ? &o.potential
                                             : nullptr;
    if (!field) return false;
    *field = on;
    return true;
}

std::optional<Framing> framingNamed(const std::string& name) {
    if (name == "motion") return Framing::Motion;
    if (name == "impact") return Framing::Impact;
    return std::nullopt;
}

}  // namespace impulse
