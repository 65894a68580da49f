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
    // Colour of each contact, K for the overflow; then a counting sort into order.
    std::vector<int>& order = out.order;
    order.resize(contacts.size());
    int count[K + 1] = {};
    for (size_t i = 0; i < contacts.size(); ++i) {
        const int a = contacts[i].a, b = contacts[i].b;
        int k = 0;
        while (k < K && (taken(k, a) || taken(k, b))) ++k;
        if (k < K) take(k, a), take(k, b);
        order[i] = k;
        ++count[k];
    }
    out.start.assign(K + 2, 0);
    for (int k = 0; k <= K; ++k) out.start[k + 1] = out.start[k] + count[k];
    std::vector<int> fill(out.start.begin(), out.start.end() - 1);
    std::vector<int> sorted(contacts.size());
    for (size_t i = 0; i < contacts.size(); ++i) sorted[fill[order[i]]++] = int(i);
    order.swap(sorted);
}

}  // namespace impulse
