// How the coefficients of restitution of two bodies combine into the e of their collision.
//
// The coefficient of restitution is a property of a pair of surfaces, not of one body; when a
// scene gives each body its own e, some rule must pick the pair's. Engines differ: Box2D takes
// the larger (so a bouncy ball bounces on anything), Bullet and PhysX can multiply, others take
// the smaller or the mean. impulse defaults to Max, like Box2D, so `impulse compare` runs both
// engines on the same pairs' e.
#pragma once

namespace impulse {

enum class RestitutionRule {
    Min,      // min(e1, e2): the less elastic surface decides
    Max,      // max(e1, e2): the more elastic surface decides (Box2D's b2MixRestitution)
    Mean,     // (e1 + e2) / 2
    Product,  // e1 e2 (Bullet's default)
};

// The e of a collision between bodies whose own coefficients are e1 and e2 (each in [0, 1]).
double combinedRestitution(double e1, double e2, RestitutionRule rule);

// The rule as a formula, for explanations: "max(e1, e2)", "e1 e2", ...
const char* restitutionRuleFormula(RestitutionRule rule);

}  // namespace impulse
