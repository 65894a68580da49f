#include "time_of_impact.hpp"

#include <cmath>
#include <limits>

#include "collide.hpp"
#include "hinged_chain.hpp"
#include "motion.hpp"
#include "pinned_motion.hpp"

namespace impulse {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool swinging(const Body& b) { return b.rope && b.rope->taut; }
// Held by a pin, a taut rope or a hinged chain: its points' speeds need the bounds below.
bool held(const Body& b) { return b.pin || b.chain || swinging(b); }

struct PairMotion {
    const Body& a;
    const Acceleration& accA;
    const Body& b;
    const Acceleration& accB;

    double separationAt(double t) const { return separation(advanced(a, accA, t), advanced(b, accB, t)); }

    // Longest step from t that cannot close more than the separation d (see the header): no
    // point approaches faster than V + A dt, with the spins' angular accelerations in A.
    double safeStep(double t, double d) const {
        if (held(a) || held(b)) return pinnedSafeStep(t, d);
        const Vec2 vRel = (b.velocity + accB.linear * t) - (a.velocity + accA.linear * t);
        const double ra = boundingRadius(a.shape), rb = boundingRadius(b.shape);
        const double spin = std::abs(a.angularVelocity + accA.angular * t) * ra +
                            std::abs(b.angularVelocity + accB.angular * t) * rb;
        const double V = vRel.norm() + spin;
        const double A = (accB.linear - accA.linear).norm() + std::abs(accA.angular) * ra + std::abs(accB.angular) * rb;
        if (V == 0 && A == 0) return kInf;
        if (A == 0) return d / V;
        // Positive root of A dt^2 / 2 + V dt = d, in the form that does not cancel (hypot: no
        // overflow or underflow of V^2 at extreme speeds).
        return 2.0 * d / (V + std::hypot(V, std::sqrt(2.0 * A * d)));
    }
    double pinnedSafeStep(double t, double d) const;
};

// The same bound with a pinned body: its points move at most |w| (|C - O| + rho), and that
// speed grows at most as fast as |alpha|max (|C - O| + rho) (pinned_motion.hpp).
double pointSpeedBound(const Body& start, const Acceleration& acc, double t, double& growth) {
    const double rho = boundingRadius(start.shape);
    if (start.chain) {
        // From the chain's energy (hinged_chain.hpp).
        const ChainBounds cb = chainBounds(*start.chain, start.chainMember);
        growth = cb.growth;
        return cb.speed0 + cb.growth * t;
    }
    if (swinging(start)) {
        // On a taut rope the centre's speed changes only by gravity's tangential part.
        const Body now = advanced(start, acc, t);
        growth = acc.linear.norm();
        return now.velocity.norm() + std::abs(now.angularVelocity) * rho;
    }
    if (start.pin) {
        const Body now = advanced(start, acc, t);
        const double R = (now.position - start.pin->point).norm() + rho;
        growth = pinAngularAccelerationBound(start, acc.linear) * R;
        return std::abs(now.angularVelocity) * R;
    }
    growth = acc.linear.norm() + std::abs(acc.angular) * rho;
    return (start.velocity + acc.linear * t).norm() + std::abs(start.angularVelocity + acc.angular * t) * rho;
}

double PairMotion::pinnedSafeStep(double t, double d) const {
    double growA = 0, growB = 0;
    const double V = pointSpeedBound(a, accA, t, growA) + pointSpeedBound(b, accB, t, growB);
    const double A = growA + growB;
    if (V == 0 && A == 0) return kInf;
    if (A == 0) return d / V;
    return 2.0 * d / (V + std::hypot(V, std::sqrt(2.0 * A * d)));
}

// Illinois regula falsi on a bracket with f(lo) > 0 >= f(hi), until the bracket is below
// 1e-15 s (relative 4e-16 late on) and the gap at lo is within half the touching tolerance
// (at extreme speeds a 1e-15 s bracket can still hold a gap larger than the tolerance).
double refineRoot(const PairMotion& m, double lo, double flo, double hi, double fhi, double tolerance) {
    int side = 0;
    for (int i = 0; i < 400; ++i) {
        const double width = hi - lo;
        if (width <= std::max(1e-15, 4e-16 * std::abs(hi)) && flo <= 0.5 * tolerance) break;
        if (width <= 4e-16 * std::abs(hi)) break;  // nothing narrower is representable
        double t = (flo * hi - fhi * lo) / (flo - fhi);
        if (!(t > lo && t < hi) || i % 8 == 7) t = 0.5 * (lo + hi);  // keep a bisection safeguard
        const double f = m.separationAt(t);
        if (f > 0) {
            lo = t, flo = f;
            if (side == +1) fhi *= 0.5;
            side = +1;
        } else {
            hi = t, fhi = f;
            if (side == -1) flo *= 0.5;
            side = -1;
        }
    }
    return lo;
}

}  // namespace

std::optional<double> timeOfImpact(const Body& a, const Acceleration& accA, const Body& b, const Acceleration& accB,
                                   double horizon, const ToiSettings& s) {
    const PairMotion m{a, accA, b, accB};
    double t = 0.0;
    double d = m.separationAt(0.0);

    if (d <= s.tolerance) {
        // Touching now (and not approaching, or it would have been resolved): probe ahead at
        // doubling times until the bodies are clearly apart. A small bounce may come back before
        // that: a probe that was apart followed by one that overlaps brackets the next contact.
        // (Of probes h and 2h, one lies past a parabolic bounce's half-time, where its gap is at
        // least 3/4 of the bounce's height, so a bounce higher than the tolerance is never missed.)
        double h = 1e-12, lastApartT = -1, lastApartD = 0;
        for (int i = 0;; ++i) {
            if (h > horizon || i > 200) return std::nullopt;
            const double dh = m.separationAt(h);
            if (dh < -s.tolerance) {
                if (lastApartT > 0) return refineRoot(m, lastApartT, lastApartD, h, dh, s.tolerance);
                return 0.0;  // they dig in at once: a contact now
            }
            if (dh > s.tolerance) {
                t = h, d = dh;
                break;
            }
            if (dh > 1e-3 * s.tolerance) lastApartT = h, lastApartD = dh;
            h *= 2.0;
        }
    }

    for (int iter = 0; iter < s.maxIterations; ++iter) {
        const double step = m.safeStep(t, d);
        if (!(t + step <= horizon)) return std::nullopt;  // no contact possible before the horizon
        const double tn = t + step;
        const double dn = m.separationAt(tn);
        if (dn <= 0) return refineRoot(m, t, d, tn, dn, s.tolerance);
        t = tn, d = dn;
        if (d > s.tolerance) continue;
        // Within the touching tolerance: probe ahead for the crossing.
        double h = m.safeStep(t, d);
        double lastT = t, lastD = d;
        for (int k = 0; k < 60 && t + h <= horizon; ++k, h *= 2.0) {
            const double tp = t + h, dp = m.separationAt(tp);
            if (dp <= 0) return refineRoot(m, lastT, lastD, tp, dp, s.tolerance);
            if (dp > 4 * s.tolerance) break;  // they pass by (a graze): keep advancing
            lastT = tp, lastD = dp;
        }
        t = lastT, d = lastD;
        if (d <= s.tolerance) {
            // Still grazing: step past the probed window before resuming.
            const double tp = t + h;
            if (!(tp <= horizon)) return std::nullopt;
            const double dp = m.separationAt(tp);
            if (dp <= 0) return refineRoot(m, t, d, tp, dp, s.tolerance);
            t = tp, d = dp;
        }
    }
    return std::nullopt;
}

double escapeTime(const Body& a, const Vec2& accA, const Body& b, const Vec2& accB) {
    if (held(a) || held(b)) {
        // A pinned body stays within |C - O| + rho of its pin (a swinging one within L + rho of
        // its anchor, a chain's member within the chain's reach of its world pin or its centre
        // of mass): seen as a disc there, still or flying with the free chain's centre.
        const auto still = [](const Body& x, const Vec2& acc) {
            if (x.chain) {
                const ChainBounds cb = chainBounds(*x.chain, x.chainMember);
                Body s = x;
                s.chain.reset();
                s.shape = Circle{cb.reach};
                s.position = cb.anchor;
                s.velocity = cb.anchorVelocity;
                s.angularVelocity = 0;
                return std::pair<Body, Vec2>{s, cb.anchorMoves ? acc : Vec2(Vec2::Zero())};
            }
            if (!x.pin && !swinging(x)) return std::pair<Body, Vec2>{x, acc};
            const Vec2 O = x.pin ? x.pin->point : x.rope->anchor;
            Body s = x;
            s.shape = Circle{(x.position - O).norm() + boundingRadius(x.shape)};
            s.position = O;
            s.rope.reset();
            s.velocity = Vec2::Zero();
            s.angularVelocity = 0;
            s.pin.reset();
            return std::pair<Body, Vec2>{s, Vec2::Zero()};
        };
        const auto [sa, aa] = still(a, accA);
        const auto [sb, ab] = still(b, accB);
        return escapeTime(sa, aa, sb, ab);
    }
    const double R = boundingRadius(a.shape) + boundingRadius(b.shape);
    const double p = (b.position - a.position).norm();
    const double v = (b.velocity - a.velocity).norm();
    const double acc = (accB - accA).norm();
    // |x(t)| >= acc t^2/2 - v t - p, and >= v t - p when acc = 0: both exceed R past these times.
    if (acc > 0) return (v + std::sqrt(v * v + 2.0 * acc * (p + R))) / acc;
    if (v > 0) return (p + R) / v;
    // No relative translation: only spin can bring them together, and with incommensurate
    // spins their relative orientation never repeats, so no finite bound is known.
    if (p > R) return 0.0;
    return std::numeric_limits<double>::infinity();
}

}  // namespace impulse
