#include "shape.hpp"

#include <cmath>

namespace impulse {

double inertiaPerUnitMass(const Shape& shape) {
    if (const auto* c = std::get_if<Circle>(&shape)) return 0.5 * c->radius * c->radius;
    const auto& b = std::get<Box>(shape);
    return (b.width * b.width + b.height * b.height) / 12.0;
}

double boundingRadius(const Shape& shape) {
    if (const auto* c = std::get_if<Circle>(&shape)) return c->radius;
    return std::get<Box>(shape).halfExtents().norm();
}

}  // namespace impulse
