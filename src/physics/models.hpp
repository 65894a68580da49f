// Which physical models a scene needs. The scene's content decides; the solver runs only these.
#pragma once

namespace impulse {

struct Models {
    bool gravity = false;       // constant acceleration of every moving body
    bool rotation = false;      // spin and moment-of-inertia terms (needed for a moving box,
                                // or when friction can spin a ball)
    bool friction = false;      // Coulomb friction at contacts, with sticking
    bool staticBodies = false;  // bodies of infinite mass (walls, floors)
};

}  // namespace impulse
