#include "exact_support.hpp"

#include <cmath>

namespace impulse {

std::optional<std::string> exactSolverLimit(const std::vector<Body>& bodies, const WorldSettings& settings) {
    for (size_t k = 0; k < settings.joints.size(); ++k) {
        const Joint& jt = settings.joints[k];
        const std::string which = "joint " + std::to_string(k + 1);
        if (jt.type == JointType::Rope && jt.body2 != kWorld)
            return which + " ties two bodies to each other: the exact solver models ropes to a fixed anchor only";
        if (jt.type == JointType::Rope) {
            const Body& b = bodies.at(jt.body1);
            const double scale = std::max(1.0, b.position.norm());
            if ((jt.at - b.position).norm() > 1e-9 * scale)
                return which + " is tied off the body's centre of mass: the exact solver models a rope tied at the "
                               "centre (the body then swings without being turned by the rope)";
        }
    }
    // A hinged chain (pins between bodies) is modelled, but not a blow, a sticking pair or a rope
    // on one of its bodies.
    std::vector<char> inChain(bodies.size(), 0);
    for (const Joint& jt : settings.joints)
        if (jt.type == JointType::Pin && jt.body2 != kWorld) inChain.at(jt.body1) = inChain.at(jt.body2) = 1;
    // Welded to a hinged body: in the chain too.
    for (bool grew = true; grew;) {
        grew = false;
        for (const Joint& jt : settings.joints)
            if (jt.type == JointType::Weld && jt.body2 != kWorld && inChain.at(jt.body1) != inChain.at(jt.body2))
                inChain[jt.body1] = inChain[jt.body2] = 1, grew = true;
    }
    for (size_t k = 0; k < settings.blows.size(); ++k)
        if (inChain.at(settings.blows[k].body))
            return "blow " + std::to_string(k + 1) + " strikes a body of a hinged chain: the exact solver models "
                   "impacts on chains, not blows";
    for (size_t k = 0; k < settings.pairs.size(); ++k) {
        const PairRule& p = settings.pairs[k];
        if (p.stick && (inChain.at(p.body1) || inChain.at(p.body2)))
            return "pair " + std::to_string(k + 1) + " sticks to a body of a hinged chain: the exact solver models "
                   "bouncing impacts on chains, not sticking ones";
    }
    for (size_t k = 0; k < settings.joints.size(); ++k)
        if (settings.joints[k].type == JointType::Rope && inChain.at(settings.joints[k].body1))
            return "joint " + std::to_string(k + 1) + " ties a rope to a body of a hinged chain: the exact solver "
                   "models ropes on single bodies only";
    return std::nullopt;
}

}  // namespace impulse
