#include "local_frame.hpp"

namespace impulse {

LocalFrameSolution solveLocalFrame(const Body& b1, const Body& b2, const Vec2& n, double e) {
    const Vec2 p = perp(n);
    LocalFrameSolution s;
    s.v1n = b1.velocity.dot(n);
    s.v1p = b1.velocity.dot(p);
    s.v2n = b2.velocity.dot(n);
    s.v2p = b2.velocity.dot(p);
    const double approach = s.v1n - s.v2n;
    if (b2.isStatic) {
        s.v2nAfter = s.v2n;
        s.v1nAfter = s.v2n - e * approach;
    } else if (b1.isStatic) {
        s.v1nAfter = s.v1n;
        s.v2nAfter = s.v1n + e * approach;
    } else {
        // Substituting the restitution law into momentum conservation along n.
        s.v1nAfter = (b1.mass * s.v1n + b2.mass * s.v2n - e * b2.mass * approach) / (b1.mass + b2.mass);
        s.v2nAfter = s.v1nAfter + e * approach;
    }
    s.v1pAfter = s.v1p;
    s.v2pAfter = s.v2p;
    s.v1After = s.v1nAfter * n + s.v1pAfter * p;
    s.v2After = s.v2nAfter * n + s.v2pAfter * p;
    return s;
}

}  // namespace impulse
