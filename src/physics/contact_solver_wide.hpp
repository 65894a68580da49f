// The soft step's contact rows solved four contacts at a time (Box2D v3's wide contact solver,
// in double precision). The graph colouring (contact_colouring.hpp) puts contacts that share no
// moving body in one colour; each colour's contacts are packed four to a block, one per lane of
// a 4-wide vector, and a block is solved with the same arithmetic in every lane as one contact
// is solved on its own (contact_solver.cpp: the two-point block solve, the points one by one
// when it does not apply, friction in the relax pass only).
//
// Determinism: the contacts of one colour are independent, so neither the order of the blocks
// within a colour nor the vector width changes a bit of the result. The vectors are GCC's
// vector extensions; compiled for SSE2 (the baseline) a 4-wide vector is two registers, and a
// lane does the same IEEE operations whatever the instruction set (no fused multiply-add:
// -ffp-contract=off), so every machine gets the same bits.
#pragma once

#include <span>
#include <vector>

#include "contact_colouring.hpp"
#include "contact_solver.hpp"

namespace impulse {

constexpr int kLanes = 4;
// Aligned to their size explicitly: without AVX enabled GCC aligns vectors to 16 bytes at most,
// and the AVX2 kernels load them as 32-byte aligned.
using Wide = double __attribute__((vector_size(kLanes * sizeof(double)), aligned(kLanes * sizeof(double))));
using WideMask = long long __attribute__((vector_size(kLanes * sizeof(long long)), aligned(kLanes * sizeof(long long))));
static_assert(alignof(Wide) == 32 && alignof(WideMask) == 32);

struct WidePoint {
    Wide rAx, rAy, rBx, rBy;            // the arms (prepare's input)
    Wide rnA, rnB, rtA, rtB, rdA, rdB;  // the arms' cross and dot products with n and t
    Wide relativeVelocity;              // normal velocity at the step's start (for restitution)
    Wide baseSeparation, normalMass, tangentMass;
    Wide normalImpulse, tangentImpulse, maxNormalImpulse;
    WideMask valid;  // the lane's contact has this point
};

struct WideBlock {
    int contact[kLanes];  // index into the contacts, -1 for an empty lane
    int a[kLanes], b[kLanes];  // body indices (an empty lane: -1)
    int moveA[kLanes], moveB[kLanes];  // the same where the body moves, else -1: the bodies a pass writes
    const SolverBody* bodyA[kLanes];  // the same bodies, read by the passes (an empty lane: a
    const SolverBody* bodyB[kLanes];  // static body at rest), set once by load()
    Wide nx, ny, friction;
    Wide biasRate, massScale, impulseScale;  // the contact's spring (Softness)
    Wide invMassA, invIA, invMassB, invIB;
    Wide k11, k12, k22, invDet;  // the two normal rows' effective-mass matrix (prepareContacts)
    WideMask block;              // two points and a well-conditioned K
    WidePoint p[2];
    bool twoPoints, anyBlock, anyFriction;  // some lane has a second point, a block solve, friction
};

// The instruction set of the kernels' copy that runs: both copies are compiled from the same
// source (contact_solver_wide_kernels.inl) and give the same bits.
enum class WideKernels { Avx2, Avx512 };

class WideContacts {
public:
    // The kernels need AVX2; without it the stepped solver solves the same colours one contact
    // at a time (solveContacts over ContactColours::order), which gives the same bits.
    static bool available();
    static bool available(WideKernels kernels);  // AVX-512: F and VL
    // With the best kernels the CPU has (AVX-512 where it has them, else AVX2), or with the ones
    // asked for (std::invalid_argument if the CPU lacks their instruction set).
    WideContacts();
    explicit WideContacts(WideKernels kernels);
    WideKernels kernels() const { return kernels_; }
    // Packs the coloured contacts (every colour but the overflow) into blocks, then prepares
    // them four at a time: prepareContact's arithmetic lane by lane, so the same bits. Only the
    // bodies `moving` marks (per body: not static) are written by the passes. The prepared
    // masses and speeds reach the ContactConstraints with store().
    void load(const std::vector<ContactConstraint>& contacts, const ContactColours& colours,
              const std::vector<SolverBody>& bodies, const std::vector<char>& moving, bool rotation, bool warmStart);
    // warmStartContacts and solveContacts for the packed contacts: the same bits as those
    // solving the contacts one by one in the colours' order (tests/test_contact_solver_wide.cpp).
    // `bodies` must be the vector load() was given, unmoved (else std::invalid_argument).
    void warmStart(std::vector<SolverBody>& bodies) const;
    void solve(std::vector<SolverBody>& bodies, const ContactSolveSettings& s, bool useBias);
    // Writes each packed contact's accumulated impulses back to its ContactConstraint, with what
    // the prepare found and the rest of the step reads (normal and tangent masses, the normal
    // velocity at the step's start).
    void store(std::vector<ContactConstraint>& contacts) const;
    // The contacts left to the one-by-one solver: the colouring's overflow.
    std::span<const int> overflow() const { return overflow_; }

private:
    WideKernels kernels_;
    std::vector<WideBlock> blocks_;
    std::span<const int> overflow_;
    const SolverBody* loaded_ = nullptr;  // the bodies load() saw: warmStart and solve must get the same
    void checkBodies(const std::vector<SolverBody>& bodies) const;  // throws std::invalid_argument if not
};

}  // namespace impulse
