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
    // Colour of each contact, K for the overflow; then a counting sort into order, by colour
    // and within a colour the two-point contacts first (bucket 2k, then 2k + 1; the overflow,
    // whose contacts may share bodies, keeps the contacts' order). No allocation
    // once the vectors have grown.
    std::vector<int>& bucket = out.colour;
    bucket.resize(contacts.size());
    int count[2 * (K + 1)] = {};
    for (size_t i = 0; i < contacts.size(); ++i) {
        const int a = contacts[i].a, b = contacts[i].b;
        int k = 0;
        while (k < K && (taken(k, a) || taken(k, b))) ++k;
        if (k < K) take(k, a), take(k, b);
        bucket[i] = 2 * k + (k < K && contacts[i].pointCount != 2 ? 1 : 0);  // the overflow in contact order
        ++count[bucket[i]];
    }
    int fill[2 * (K + 1)];
    out.start.resize(K + 2);
    int at = 0;
    for (int k = 0; k < 2 * (K + 1); ++k) {
        if (k % 2 == 0) out.start[k / 2] = at;
        fill[k] = at;
        at += count[k];
    }
    out.start[K + 1] = at;
    out.order.resize(contacts.size());
    for (size_t i = 0; i < contacts.size(); ++i) out.order[fill[bucket[i]]++] = int(i);
    for (int& b : bucket) b /= 2;
}

}  // namespace impulse
