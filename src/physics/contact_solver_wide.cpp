#include "contact_solver_wide.hpp"

#include <stdexcept>
#include <string>

namespace impulse {

namespace {
// An empty lane's body: static, at rest, never written.
const SolverBody* noBody() {
    static const SolverBody none{};
    return &none;
}
}  // namespace

// The kernels, compiled for AVX2 (4 doubles to a register) and again for AVX-512 whatever the
// rest of the build targets; each is called only where the CPU has its instruction set
// (WideContacts::available, WideContacts::kernels). They touch plain arrays and built-in vectors
// only, so that no template of a header (std::vector, Eigen) is instantiated for AVX here and
// then shared, out of line, with code run on any CPU.
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2")
#endif
namespace wide_avx2 {
#include "contact_solver_wide_kernels.inl"
}  // namespace wide_avx2
#if defined(__clang__)
#pragma clang attribute pop
#pragma clang attribute push(__attribute__((target("avx2,avx512f,avx512vl"))), apply_to = function)
#else
#pragma GCC pop_options
#pragma GCC push_options
#pragma GCC target("avx2,avx512f,avx512vl")
#endif
namespace wide_avx512 {
#include "contact_solver_wide_kernels.inl"
}  // namespace wide_avx512
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif

bool WideContacts::available() { return __builtin_cpu_supports("avx2"); }

bool WideContacts::available(WideKernels kernels) {
    if (kernels == WideKernels::Avx2) return available();
    return available() && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
}

WideContacts::WideContacts() : kernels_(available(WideKernels::Avx512) ? WideKernels::Avx512 : WideKernels::Avx2) {}

WideContacts::WideContacts(WideKernels kernels) : kernels_(kernels) {
    if (!available(kernels))
        throw std::invalid_argument(std::string("WideContacts: this CPU lacks ") +
                                    (kernels == WideKernels::Avx2 ? "AVX2" : "AVX-512 (F and VL)"));
}

// The blocks point at the bodies they were loaded with: other bodies would be read wrong.
void WideContacts::checkBodies(const std::vector<SolverBody>& bodies) const {
    if (bodies.data() != loaded_)
        throw std::invalid_argument("WideContacts: solved with other bodies than it was loaded with");
}

void WideContacts::load(const std::vector<ContactConstraint>& contacts, const ContactColours& colours,
                        const std::vector<SolverBody>& bodies, const std::vector<char>& moving, bool rotation,
                        bool warmStart) {
    loaded_ = bodies.data();
    const int coloured = colours.colourCount() - 1;  // the last colour is the overflow
    // Every field of every lane is written below, so the blocks are sized, not cleared (zeroing
    // 1.4 kB per block took an eighth of the load).
    size_t count = 0;
    for (int k = 0; k < coloured; ++k) count += size_t(colours.start[k + 1] - colours.start[k] + kLanes - 1) / kLanes;
    blocks_.resize(count);
    size_t next = 0;
    for (int k = 0; k < coloured; ++k) {
        // The colour's contacts, two-point ones first (colourContacts), four to a block.
        const int begin = colours.start[k], end = colours.start[k + 1];
        for (int first = begin; first < end; first += kLanes) {
            WideBlock& w = blocks_[next++];
            for (int l = 0; l < kLanes; ++l) {
                const int i = first + l < end ? colours.order[first + l] : -1;
                w.contact[l] = i;
                if (i < 0) {
                    // An empty lane: no points, no mass, a normal of length 1.
                    w.a[l] = w.b[l] = w.moveA[l] = w.moveB[l] = -1;
                    w.bodyA[l] = w.bodyB[l] = noBody();
                    w.nx[l] = 1, w.ny[l] = 0, w.friction[l] = 0;
                    w.biasRate[l] = 0, w.massScale[l] = 1, w.impulseScale[l] = 0;
                    w.invMassA[l] = w.invIA[l] = w.invMassB[l] = w.invIB[l] = 0;
                    for (WidePoint& p : w.p) {
                        p.rAx[l] = p.rAy[l] = p.rBx[l] = p.rBy[l] = 0;
                        p.baseSeparation[l] = 1;
                        p.normalImpulse[l] = p.tangentImpulse[l] = 0;
                        p.valid[l] = 0;
                    }
                    continue;
                }
                const ContactConstraint& c = contacts[i];
                const SolverBody &A = bodies[c.a], &B = bodies[c.b];
                w.a[l] = c.a, w.b[l] = c.b;
                w.moveA[l] = moving[c.a] ? c.a : -1, w.moveB[l] = moving[c.b] ? c.b : -1;
                w.bodyA[l] = &A, w.bodyB[l] = &B;
                w.nx[l] = c.normal.x(), w.ny[l] = c.normal.y(), w.friction[l] = c.friction;
                w.biasRate[l] = c.softness.biasRate, w.massScale[l] = c.softness.massScale;
                w.impulseScale[l] = c.softness.impulseScale;
                w.invMassA[l] = A.invMass, w.invMassB[l] = B.invMass;
                w.invIA[l] = rotation ? A.invI : 0.0, w.invIB[l] = rotation ? B.invI : 0.0;
                for (int q = 0; q < 2; ++q) {
                    WidePoint& p = w.p[q];
                    const ContactPointConstraint& cp = c.points[q];
                    const bool has = q < c.pointCount;
                    p.rAx[l] = has ? cp.rA.x() : 0, p.rAy[l] = has ? cp.rA.y() : 0;
                    p.rBx[l] = has ? cp.rB.x() : 0, p.rBy[l] = has ? cp.rB.y() : 0;
                    p.baseSeparation[l] = has ? cp.baseSeparation : 1;
                    p.normalImpulse[l] = has && warmStart ? cp.normalImpulse : 0;
                    p.tangentImpulse[l] = has && warmStart ? cp.tangentImpulse : 0;
                    p.valid[l] = has ? -1 : 0;
                }
            }
            w.twoPoints = w.anyFriction = false;
            for (int l = 0; l < kLanes; ++l) {
                w.twoPoints |= w.p[1].valid[l] != 0;
                w.anyFriction |= w.friction[l] != 0;
            }
        }
    }
    overflow_ = std::span<const int>(colours.order).subspan(size_t(colours.start[coloured]));
    if (kernels_ == WideKernels::Avx512) wide_avx512::prepareBlocks(blocks_.data(), blocks_.size());
    else wide_avx2::prepareBlocks(blocks_.data(), blocks_.size());
}

void WideContacts::warmStart(std::vector<SolverBody>& bodies) const {
    checkBodies(bodies);
    if (kernels_ == WideKernels::Avx512) wide_avx512::warmStartBlocks(blocks_.data(), blocks_.size(), bodies.data());
    else wide_avx2::warmStartBlocks(blocks_.data(), blocks_.size(), bodies.data());
}

void WideContacts::solve(std::vector<SolverBody>& bodies, const ContactSolveSettings& s, bool useBias) {
    checkBodies(bodies);
    if (kernels_ == WideKernels::Avx512) wide_avx512::solveBlocks(blocks_.data(), blocks_.size(), bodies.data(), s, useBias);
    else wide_avx2::solveBlocks(blocks_.data(), blocks_.size(), bodies.data(), s, useBias);
}

void WideContacts::store(std::vector<ContactConstraint>& contacts) const {
    for (const WideBlock& w : blocks_)
        for (int l = 0; l < kLanes; ++l) {
            if (w.contact[l] < 0) continue;
            ContactConstraint& c = contacts[w.contact[l]];
            for (int q = 0; q < c.pointCount; ++q) {
                c.points[q].normalMass = w.p[q].normalMass[l];
                c.points[q].tangentMass = w.p[q].tangentMass[l];
                c.points[q].relativeVelocity = w.p[q].relativeVelocity[l];
                c.points[q].normalImpulse = w.p[q].normalImpulse[l];
                c.points[q].tangentImpulse = w.p[q].tangentImpulse[l];
                c.points[q].maxNormalImpulse = w.p[q].maxNormalImpulse[l];
            }
        }
}

}  // namespace impulse
