// A fingerprint of a scene's state, for determinism checks: same input, same bits.
#pragma once

#include <cstdint>
#include <vector>

#include "body.hpp"

namespace impulse {

// FNV-1a (64 bit) over the bit patterns (IEEE 754, as stored) of every body's position x, y,
// angle, velocity x, y and angular velocity, body by body in order. Any change in any bit of
// any of them changes the hash (with overwhelming probability); -0.0 and 0.0 differ.
std::uint64_t stateHash(const std::vector<Body>& bodies);

}  // namespace impulse
