#include "state_hash.hpp"

#include <cstring>

namespace impulse {

std::uint64_t stateHash(const std::vector<Body>& bodies) {
    std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a 64-bit offset basis
    auto feed = [&h](double x) {
        unsigned char bytes[sizeof x];
        std::memcpy(bytes, &x, sizeof x);
        for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;  // the FNV prime
    };
    for (const Body& b : bodies)
        for (double x : {b.position.x(), b.position.y(), b.angle, b.velocity.x(), b.velocity.y(), b.angularVelocity})
            feed(x);
    return h;
}

}  // namespace impulse
