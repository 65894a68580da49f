// Graph colouring of the stepped solver's contacts (Box2D v3's constraint graph): contacts are
// put in colours so that no two contacts of one colour share a moving body. Within a colour
// the contacts are then independent: solving them in any order, or several at once in the
// lanes of a SIMD register, gives the same bits. Static bodies take no colour (their velocity
// never changes), so a whole row of boxes on the ground can share one.
#pragma once

#include <cstdint>
#include <vector>

#include "contact_solver.hpp"

namespace impulse {

struct ContactColours {
    // Contact indices colour by colour: colour k is order[start[k] .. start[k + 1]), its
    // two-point contacts first, each run in contact order (so that the wide solver's blocks
    // hold alike contacts: a block of one-point contacts skips the second point's rows). The
    // last colour is the overflow: contacts that found no free colour among the first
    // kColours, solved one after the other in contact order (they may share bodies).
    std::vector<int> order;
    std::vector<int> start;
    std::vector<int> colour;  // of each contact (kColours: the overflow)
    static constexpr int kColours = 24;  // Box2D v3's b2_graphColorCount
    int colourCount() const { return int(start.size()) - 1; }
};

// Greedy colouring in contact order: each contact takes the first colour in which neither of
// its moving bodies is yet used. `moving[i]` is false for static bodies. Deterministic: it
// depends on the contacts' order and bodies only. `used` is scratch kept between calls.
void colourContacts(const std::vector<ContactConstraint>& contacts, const std::vector<char>& moving,
                    ContactColours& out, std::vector<std::uint64_t>& used);

}  // namespace impulse
