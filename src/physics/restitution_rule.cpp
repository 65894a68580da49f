#include "restitution_rule.hpp"

#include <algorithm>

namespace impulse {

double combinedRestitution(double e1, double e2, RestitutionRule rule) {
    switch (rule) {
        case RestitutionRule::Min: return std::min(e1, e2);
        case RestitutionRule::Max: return std::max(e1, e2);
        case RestitutionRule::Mean: return 0.5 * (e1 + e2);
        case RestitutionRule::Product: return e1 * e2;
    }
    return std::max(e1, e2);
}

const char* restitutionRuleFormula(RestitutionRule rule) {
    switch (rule) {
        case RestitutionRule::Min: return "min(e1, e2)";
        case RestitutionRule::Max: return "max(e1, e2)";
        case RestitutionRule::Mean: return "(e1 + e2) / 2";
        case RestitutionRule::Product: return "e1 e2";
    }
    return "max(e1, e2)";
}

}  // namespace impulse
