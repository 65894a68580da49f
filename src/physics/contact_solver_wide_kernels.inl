// The wide contact solver's kernels (contact_solver_wide.cpp), written once and compiled twice
// there, each time in a namespace of its own for one instruction set: AVX2, and AVX-512 (F and
// VL) where the CPU has it. The source is the same, and so is every operation of every lane: the
// same bits on either (no fused multiply-add: -ffp-contract=off). With AVX-512 the compiler has
// 32 vector registers rather than 16, and spills far fewer of the solve's values to the stack
// (pyramid-20's sub-steps take a quarter less time).
//
// Included only by contact_solver_wide.cpp, inside a target region and a namespace.

namespace {

[[gnu::always_inline]] inline Wide splat(double x) { return x - Wide{}; }  // x - (+0) is x, -0 included
// std::max(a, b) and std::clamp(v, lo, hi) lane by lane, with the same comparisons (and so the
// same answer for NaN) as the one-by-one solver's.
[[gnu::always_inline]] inline Wide maxOf(Wide a, Wide b) { return a < b ? b : a; }
[[gnu::always_inline]] inline Wide clampOf(Wide v, Wide lo, Wide hi) { return v < lo ? lo : (hi < v ? hi : v); }
// Some lane's mask is set (every lane's is all ones or all zeros: its sign bit tells).
[[gnu::always_inline]] inline bool anyOf(WideMask m) { return __builtin_ia32_movmskpd256(Wide(m)) != 0; }

// The two bodies of each lane, as the solver needs them in a pass.
struct Lanes {
    Wide vAx, vAy, wA, vBx, vBy, wB;
    Wide dCentres;        // the centres' displacement since the step's start, along n
    Wide cA, sA, cB, sB;  // cos and sin of each body's turn since the step's start
    WideMask pushed{};
};

// A body's row of four doubles (SolverBody's velocity row at byte 0, its pose row at byte 32) as
// a vector, and back.
constexpr int kVelocityRow = 0, kPoseRow = 32;
[[gnu::always_inline]] inline Wide loadRow(const SolverBody* b, int row) {
    Wide r;
    __builtin_memcpy(&r, reinterpret_cast<const char*>(b) + row, sizeof r);
    return r;
}
[[gnu::always_inline]] inline void putVelocityRow(SolverBody* b, Wide r) {
    __builtin_memcpy(reinterpret_cast<char*>(b) + kVelocityRow, &r, sizeof r);
}

// Four rows (one per lane) to four columns (one per quantity), and back: a 4x4 transpose.
struct Columns {
    Wide c0, c1, c2, c3;
};
[[gnu::always_inline]] inline Columns transpose(Wide r0, Wide r1, Wide r2, Wide r3) {
    // __builtin_shufflevector: GCC's (from 12) and clang's alike (the fuzz build is clang's).
    const Wide t0 = __builtin_shufflevector(r0, r1, 0, 4, 2, 6), t1 = __builtin_shufflevector(r0, r1, 1, 5, 3, 7);
    const Wide t2 = __builtin_shufflevector(r2, r3, 0, 4, 2, 6), t3 = __builtin_shufflevector(r2, r3, 1, 5, 3, 7);
    return {__builtin_shufflevector(t0, t2, 0, 1, 4, 5), __builtin_shufflevector(t1, t3, 0, 1, 4, 5),
            __builtin_shufflevector(t0, t2, 2, 3, 6, 7), __builtin_shufflevector(t1, t3, 2, 3, 6, 7)};
}
[[gnu::always_inline]] inline Columns columnsOf(const SolverBody* const* X, int row) {
    return transpose(loadRow(X[0], row), loadRow(X[1], row), loadRow(X[2], row), loadRow(X[3], row));
}

// The bodies of a block's lanes, as load() found them (an empty lane: the resting static noBody).
struct LaneBodies {
    const SolverBody* const* A;
    const SolverBody* const* B;
};
[[gnu::always_inline]] inline LaneBodies bodiesOf(const WideBlock& c) { return {c.bodyA, c.bodyB}; }

[[gnu::always_inline]] inline Lanes gather(const WideBlock& c, const LaneBodies& x, bool positions) {
    Lanes g;
    const Columns va = columnsOf(x.A, kVelocityRow), vb = columnsOf(x.B, kVelocityRow);
    g.vAx = va.c0, g.vAy = va.c1, g.wA = va.c2;
    g.vBx = vb.c0, g.vBy = vb.c1, g.wB = vb.c2;
    if (!positions) return g;
    const Columns pa = columnsOf(x.A, kPoseRow), pb = columnsOf(x.B, kPoseRow);
    g.dCentres = (pb.c0 - pa.c0) * c.nx + (pb.c1 - pa.c1) * c.ny;
    g.cA = pa.c2, g.sA = pa.c3, g.cB = pb.c2, g.sB = pb.c3;
    return g;
}

// Only moving bodies are written (a static body's velocity never changes): several lanes of
// one colour may hold the same static body. The velocity row is written whole, its fourth
// double (SolverBody::unused) with it.
template <bool markPushed = true>
[[gnu::always_inline]] inline void scatter(const WideBlock& c, const Lanes& g, SolverBody* bodies) {
    const Wide zero{};
    const Columns ra = transpose(g.vAx, g.vAy, g.wA, zero), rb = transpose(g.vBx, g.vBy, g.wB, zero);
    const Wide rowsA[kLanes] = {ra.c0, ra.c1, ra.c2, ra.c3}, rowsB[kLanes] = {rb.c0, rb.c1, rb.c2, rb.c3};
    const int pushed = markPushed ? __builtin_ia32_movmskpd256(Wide(g.pushed)) : 0;  // a bit per lane
    for (int l = 0; l < kLanes; ++l) {
        if (const int a = c.moveA[l]; a >= 0) {
            putVelocityRow(bodies + a, rowsA[l]);
            if (pushed >> l & 1) bodies[a].pushed = true;
        }
        if (const int b = c.moveB[l]; b >= 0) {
            putVelocityRow(bodies + b, rowsB[l]);
            if (pushed >> l & 1) bodies[b].pushed = true;
        }
    }
}

[[gnu::always_inline]] inline Wide separationOf(const WidePoint& p, const Lanes& g) {
    const Wide shiftA = (g.cA - 1) * p.rdA + g.sA * p.rnA;
    const Wide shiftB = (g.cB - 1) * p.rdB + g.sB * p.rnB;
    return p.baseSeparation + g.dCentres + shiftB - shiftA;
}

// contact_solver.cpp's rowBias, lane by lane.
struct WideRow {
    Wide bias, massScale, impulseScale;
};
[[gnu::always_inline]] inline WideRow rowOf(Wide sep, const WideBlock& c, const ContactSolveSettings& s, bool useBias) {
    const WideMask apart = sep > 0;
    const Wide speculative = sep * s.invH;
    const Wide one = splat(1), zero{};
    if (!useBias) return {apart ? speculative : zero, one, zero};
    const Wide floor = splat(-s.pushoutSpeed);
    const Wide soft = maxOf(c.biasRate * sep, floor);
    return {apart ? speculative : soft, apart ? one : c.massScale, apart ? zero : c.impulseScale};
}

[[gnu::always_inline]] inline Wide normalVelocity(const Lanes& g, const WideBlock& c, const Wide& rnA, const Wide& rnB) {
    return (g.vBx - g.vAx) * c.nx + (g.vBy - g.vAy) * c.ny + g.wB * rnB - g.wA * rnA;
}

// An impulse j along (dx, dy) at arms with moments (rA x d, rB x d), in the lanes where it is
// not zero: the one-by-one solver skips a zero impulse, which leaves -0 as -0.
[[gnu::always_inline]] inline void applyRow(Lanes& g, const WideBlock& c, Wide j, Wide dx, Wide dy, Wide mA, Wide mB) {
    const WideMask on = j != 0;
    g.vAx = on ? g.vAx - c.invMassA * j * dx : g.vAx;
    g.vAy = on ? g.vAy - c.invMassA * j * dy : g.vAy;
    g.wA = on ? g.wA - c.invIA * j * mA : g.wA;
    g.vBx = on ? g.vBx + c.invMassB * j * dx : g.vBx;
    g.vBy = on ? g.vBy + c.invMassB * j * dy : g.vBy;
    g.wB = on ? g.wB + c.invIB * j * mB : g.wB;
    g.pushed |= on;
}

// The two-point block solve (contact_solver.cpp's solveBlock), in the lanes of `active`.
// Returns the lanes it solved; the others are left as they were.
[[gnu::always_inline]] inline WideMask solveBlockRows(WideBlock& c, Lanes& g, const ContactSolveSettings& s, bool useBias, WideMask active,
                                                     const Wide (&separation)[2]) {
    WidePoint& p1 = c.p[0];
    WidePoint& p2 = c.p[1];
    const WideRow r1 = rowOf(separation[0], c, s, useBias);
    const WideRow r2 = rowOf(separation[1], c, s, useBias);
    const Wide k11 = c.k11, k12 = c.k12, k22 = c.k22;
    const Wide l1 = p1.normalImpulse, l2 = p2.normalImpulse;
    const Wide b1 = normalVelocity(g, c, p1.rnA, p1.rnB) + r1.bias;
    const Wide b2 = normalVelocity(g, c, p2.rnA, p2.rnB) + r2.bias;
    const Wide zero{};
    // Case 1, both push.
    const Wide d1 = (k22 * b1 - k12 * b2) * c.invDet, d2 = (k11 * b2 - k12 * b1) * c.invDet;
    const Wide x1a = (1 - r1.impulseScale) * l1 - r1.massScale * d1;
    const Wide x2a = (1 - r2.impulseScale) * l2 - r2.massScale * d2;
    const WideMask case1 = (x1a >= 0) & (x2a >= 0);
    WideMask solved = active & case1;
    Wide x1 = x1a, x2 = x2a;
    // The other cases only where some lane needs them (a resting box's two points both push,
    // nearly always): skipping them where every lane took case 1 changes no lane's result.
    if (anyOf(active & ~case1)) {
        // Case 2, only point 1 pushes.
        const Wide x1b = (1 - r1.impulseScale) * l1 - r1.massScale * (b1 - k12 * l2) / k11;
        const WideMask case2 = (x1b >= 0) & (b2 + k12 * (x1b - l1) - k22 * l2 >= 0);
        // Case 3, only point 2 pushes.
        const Wide x2c = (1 - r2.impulseScale) * l2 - r2.massScale * (b2 - k12 * l1) / k22;
        const WideMask case3 = (x2c >= 0) & (b1 + k12 * (x2c - l2) - k11 * l1 >= 0);
        // Case 4, neither.
        const WideMask case4 = (b1 - k11 * l1 - k12 * l2 >= 0) & (b2 - k12 * l1 - k22 * l2 >= 0);
        solved = active & (case1 | case2 | case3 | case4);
        x1 = case1 ? x1a : (case2 ? x1b : zero);
        x2 = case1 ? x2a : (case2 ? zero : (case3 ? x2c : zero));
    }
    const Wide n1 = solved ? x1 : l1, n2 = solved ? x2 : l2;
    const Wide j1 = n1 - l1, j2 = n2 - l2;
    p1.normalImpulse = n1, p2.normalImpulse = n2;
    p1.maxNormalImpulse = solved ? maxOf(p1.maxNormalImpulse, j1) : p1.maxNormalImpulse;
    p2.maxNormalImpulse = solved ? maxOf(p2.maxNormalImpulse, j2) : p2.maxNormalImpulse;
    // The block always applies its impulses (zero ones too), as solveBlock does.
    const Wide P = j1 + j2;
    const Wide mA = j1 * p1.rnA + j2 * p2.rnA, mB = j1 * p1.rnB + j2 * p2.rnB;
    g.vAx = solved ? g.vAx - c.invMassA * P * c.nx : g.vAx;
    g.vAy = solved ? g.vAy - c.invMassA * P * c.ny : g.vAy;
    g.wA = solved ? g.wA - c.invIA * mA : g.wA;
    g.vBx = solved ? g.vBx + c.invMassB * P * c.nx : g.vBx;
    g.vBy = solved ? g.vBy + c.invMassB * P * c.ny : g.vBy;
    g.wB = solved ? g.wB + c.invIB * mB : g.wB;
    g.pushed |= solved & ((n1 != l1) | (n2 != l2));
    return solved;
}

// One point's normal row, in the lanes of `active` (contact_solver.cpp's one-by-one solve).
[[gnu::always_inline]] inline void solveNormalRow(WideBlock& c, WidePoint& p, Lanes& g, const ContactSolveSettings& s, bool useBias,
                    WideMask active, Wide separation) {
    const WideRow r = rowOf(separation, c, s, useBias);
    const Wide vn = normalVelocity(g, c, p.rnA, p.rnB);
    const Wide fresh = maxOf(p.normalImpulse - p.normalMass * r.massScale * (vn + r.bias) - r.impulseScale * p.normalImpulse, Wide{});
    const Wide j = active ? fresh - p.normalImpulse : Wide{};
    p.normalImpulse = active ? fresh : p.normalImpulse;
    p.maxNormalImpulse = active ? maxOf(p.maxNormalImpulse, j) : p.maxNormalImpulse;
    applyRow(g, c, j, c.nx, c.ny, p.rnA, p.rnB);
}

[[gnu::always_inline]] inline void solveFrictionRow(WideBlock& c, WidePoint& p, Lanes& g, WideMask active) {
    const Wide tx = c.ny, ty = -c.nx;
    const Wide vt = (g.vBx - g.vAx) * tx + (g.vBy - g.vAy) * ty + g.wB * p.rtB - g.wA * p.rtA;
    const Wide limit = c.friction * p.normalImpulse;
    const Wide fresh = clampOf(p.tangentImpulse - p.tangentMass * vt, -limit, limit);
    const Wide j = active ? fresh - p.tangentImpulse : Wide{};
    p.tangentImpulse = active ? fresh : p.tangentImpulse;
    applyRow(g, c, j, tx, ty, p.rtA, p.rtB);
}


// prepareContact (contact_solver.cpp) lane by lane, with its association of every sum: the
// arms' products with n and t, the effective masses 1 / k (0 where k = 0), the normal velocity
// at the step's start, and the two-point K with its conditioning test. The rotation terms are
// always in: with rotation off the inverse inertias are 0 and add nothing, bit for bit.
[[gnu::always_inline]] inline Wide inverseOrZero(Wide k) { return k > 0 ? 1 / k : Wide{}; }

void prepareBlocks(WideBlock* blocks, size_t count) {
    for (size_t i = 0; i < count; ++i) {
        WideBlock& c = blocks[i];
        const Lanes g = gather(c, bodiesOf(c), false);
        const Wide tx = c.ny, ty = -c.nx;
        const Wide mA = c.invMassA, mB = c.invMassB, iA = c.invIA, iB = c.invIB;
        for (int q = 0; q < 2; ++q) {
            WidePoint& p = c.p[q];
            p.rnA = p.rAx * c.ny - p.rAy * c.nx, p.rnB = p.rBx * c.ny - p.rBy * c.nx;
            p.rtA = p.rAx * ty - p.rAy * tx, p.rtB = p.rBx * ty - p.rBy * tx;
            p.rdA = p.rAx * c.nx + p.rAy * c.ny, p.rdB = p.rBx * c.nx + p.rBy * c.ny;
            p.normalMass = inverseOrZero((mA + mB) + (iA * p.rnA * p.rnA + iB * p.rnB * p.rnB));
            p.tangentMass = inverseOrZero((mA + mB) + (iA * p.rtA * p.rtA + iB * p.rtB * p.rtB));
            p.maxNormalImpulse = Wide{};
            // (vB + wB x rB) - (vA + wA x rA), along n; w x r = (-w r.y, w r.x).
            const Wide dvx = (g.vBx + -g.wB * p.rBy) - (g.vAx + -g.wA * p.rAy);
            const Wide dvy = (g.vBy + g.wB * p.rBx) - (g.vAy + g.wA * p.rAx);
            p.relativeVelocity = dvx * c.nx + dvy * c.ny;
        }
        const WidePoint &p1 = c.p[0], &p2 = c.p[1];
        const Wide k11 = mA + mB + iA * p1.rnA * p1.rnA + iB * p1.rnB * p1.rnB;
        const Wide k22 = mA + mB + iA * p2.rnA * p2.rnA + iB * p2.rnB * p2.rnB;
        const Wide k12 = mA + mB + iA * p1.rnA * p2.rnA + iB * p1.rnB * p2.rnB;
        const Wide det = k11 * k22 - k12 * k12;
        c.block = p2.valid & (k11 * k11 < 1000 * det);  // else the two rows are nearly one
        // The other lanes get a K that divides without trouble (their block rows are masked).
        const Wide one = splat(1);
        c.k11 = c.block ? k11 : one, c.k12 = c.block ? k12 : Wide{}, c.k22 = c.block ? k22 : one;
        c.invDet = c.block ? 1 / det : one;
        c.anyBlock = anyOf(c.block);
    }
}

void warmStartBlocks(const WideBlock* blocks, size_t count, SolverBody* bodies) {
    for (size_t i = 0; i < count; ++i) {
        const WideBlock& c = blocks[i];
        Lanes g = gather(c, bodiesOf(c), false);
        const Wide tx = c.ny, ty = -c.nx;
        for (int q = 0; q < (c.twoPoints ? 2 : 1); ++q) {
            const WidePoint& p = c.p[q];
            // P = lambda n + tau t, and its moments lambda (r x n) + tau (r x t).
            const WideMask on = p.valid & ((p.normalImpulse != 0) | (p.tangentImpulse != 0));
            const Wide Px = p.normalImpulse * c.nx + p.tangentImpulse * tx;
            const Wide Py = p.normalImpulse * c.ny + p.tangentImpulse * ty;
            const Wide mA = p.normalImpulse * p.rnA + p.tangentImpulse * p.rtA;
            const Wide mB = p.normalImpulse * p.rnB + p.tangentImpulse * p.rtB;
            g.vAx = on ? g.vAx - c.invMassA * Px : g.vAx;
            g.vAy = on ? g.vAy - c.invMassA * Py : g.vAy;
            g.wA = on ? g.wA - c.invIA * mA : g.wA;
            g.vBx = on ? g.vBx + c.invMassB * Px : g.vBx;
            g.vBy = on ? g.vBy + c.invMassB * Py : g.vBy;
            g.wB = on ? g.wB + c.invIB * mB : g.wB;
            g.pushed |= on;
        }
        scatter(c, g, bodies);
    }
}

// One pass over the blocks, made twice: with the bias a constant, the relax pass's rows (mass
// scale 1, impulse scale 0) fold to the rigid rows, x * 1 being x to the bit.
template <bool useBias>
void solvePass(WideBlock* blocks, size_t count, SolverBody* bodies, const ContactSolveSettings& s) {
    const bool friction = s.friction && !useBias;
    for (size_t i = 0; i < count; ++i) {
        WideBlock& c = blocks[i];
        Lanes g = gather(c, bodiesOf(c), true);
        // A block's rows that no lane needs are skipped: a lane without them would do nothing.
        const int points = c.twoPoints ? 2 : 1;
        // Each point's separation now, once for the pass (the bodies' poses do not change in it),
        // so that the turns and the centres' shift need not stay in registers past here.
        Wide separation[2];
        for (int k = 0; k < points; ++k) separation[k] = separationOf(c.p[k], g);
        WideMask blocked{};
        if (c.anyBlock) blocked = solveBlockRows(c, g, s, useBias, c.block, separation);
        const WideMask single = ~blocked;
        if (anyOf(single & c.p[0].valid))
            for (int k = 0; k < points; ++k) {
                const int q = s.reverse ? points - 1 - k : k;
                solveNormalRow(c, c.p[q], g, s, useBias, single & c.p[q].valid, separation[q]);
            }
        if (friction && c.anyFriction) {
            const WideMask rough = c.friction != 0;
            for (int k = 0; k < points; ++k) {
                WidePoint& p = c.p[s.reverse ? points - 1 - k : k];
                solveFrictionRow(c, p, g, rough & p.valid);
            }
        }
        scatter<useBias>(c, g, bodies);  // SolverBody::pushed: marked by the biased pass only
    }
}

void solveBlocks(WideBlock* blocks, size_t count, SolverBody* bodies, const ContactSolveSettings& s, bool useBias) {
    if (useBias) solvePass<true>(blocks, count, bodies, s);
    else solvePass<false>(blocks, count, bodies, s);
}

}  // namespace
