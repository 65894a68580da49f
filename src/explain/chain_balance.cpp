#include "chain_balance.hpp"

namespace impulse {

MemberBalance memberBalance(const ChainTrace& chain, size_t member, const Vec2& contact, const Vec2& contactImpulse) {
    const ChainMemberTrace& m = chain.members.at(member);
    MemberBalance b;
    if (int(member) == chain.struck) b.terms.push_back({contact - m.centre, contactImpulse});
    for (const HingeTrace& h : chain.hinges) {
        if (h.body1 == m.body) b.terms.push_back({h.point - m.centre, h.impulse});
        else if (h.body2 == m.body) b.terms.push_back({h.point - m.centre, -h.impulse});
    }
    for (const MemberBalance::Term& t : b.terms) {
        b.sum += t.impulse;
        b.moment += cross(t.arm, t.impulse);
    }
    return b;
}

}  // namespace impulse
