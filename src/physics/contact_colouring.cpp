#include "contact_colouring.hpp"

namespace impulse {

void colourContacts(const std::vector<ContactConstraint>& contacts, const std::vector<char>& moving,
                    ContactColours& out, std::vector<std::uint64_t>& used) {
    constexpr int K = ContactColours::kColours;
    const size_t words = (moving.size() + 63) / 64;
    used.assign(K * words, 0);
    auto taken = [&](int k, int body) { return moving[body] && (used[k * words + body / 64] >> (body % 64) & 1); };
    auto take = [&](int k, int body) {
        if (moving[body]) used[k * words + body / 64] |= std::uint64_t(1) << (body % 64);
    };
    // Colour of each contact, K for the overflow; then a counting sort into order. No
    // allocation once the vectors have grown.
    std::vector<int>& colour = out.colour;
    colour.resize(contacts.size());
    int count[K + 1] = {};
    for (size_t i = 0; i < contacts.size(); ++i) {
        const int a = contacts[i].a, b = contacts[i].b;
        int k = 0;
        while (k < K && (taken(k, a) || taken(k, b))) ++k;
        if (k < K) take(k, a), take(k, b);
        colour[i] = k;
        ++count[k];
    }
    out.start.resize(K + 2);
    out.start[0] = 0;
    for (int k = 0; k <= K; ++k) out.start[k + 1] = out.start[k] + count[k];
    int fill[K + 1];
    for (int k = 0; k <= K; ++k) fill[k] = out.start[k];
    out.order.resize(contacts.size());
    for (size_t i = 0; i < contacts.size(); ++i) out.order[fill[colour[i]]++] = int(i);
}

}  // namespace impulse
