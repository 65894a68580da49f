// What a member of a hinged chain received in an impact, from the record: the contact's impulse
// (if it was the struck member) and each pin's reaction, each with its arm from the member's
// centre, and their sum and moment. The worked solution and the sheet both write each member's
// impulse-momentum equations from it.
#pragma once

#include <vector>

#include "physics/trace.hpp"

namespace impulse {

struct MemberBalance {
    struct Term {
        Vec2 arm;      // m, from the member's centre to where the impulse acts
        Vec2 impulse;  // N s
    };
    std::vector<Term> terms;
    Vec2 sum = Vec2::Zero();  // N s: m (v+ - v-)
    double moment = 0;        // N m s: I (w+ - w-)
};

// contactImpulse: the impulse the contact gave this side of the record, at `contact`.
MemberBalance memberBalance(const ChainTrace& chain, size_t member, const Vec2& contact, const Vec2& contactImpulse);

}  // namespace impulse
