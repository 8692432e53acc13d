#include <algorithm>
#include <cctype>

#include "core/dictionary/Dictionary.hpp"

namespace op {

std::size_t editDistance(const std::string& a, const std::string& b) {
    // Long strings are never keys; cap the work so a pathological input cannot stall a message.
    const std::string x = a.substr(0, 128), y = b.substr(0, 128);
    std::vector<std::size_t> prev(y.size() + 1), cur(y.size() + 1);
    for (std::size_t j = 0; j <= y.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= x.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= y.size(); ++j)
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (x[i - 1] == y[j - 1] ? 0 : 1)});
        std::swap(prev, cur);
    }
    return prev[y.size()] + (a.size() - x.size()) + (b.size() - y.size());
}

std::string nearestMatch(const std::string& word, const std::vector<std::string>& candidates) {
    auto lower = [](std::string s) {
        for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return s;
    };
    const std::string w = lower(word);
    std::string best;
    std::size_t bestDistance = std::string::npos;
    for (const std::string& c : candidates) {
        if (c == word) continue;
        std::size_t d = editDistance(w, lower(c));
        std::size_t len = std::max(w.size(), c.size());
        std::size_t limit = len <= 2 ? 0 : std::max<std::size_t>(1, len / 3);
        if (d > limit) continue;
        if (d < bestDistance || (d == bestDistance && c < best)) {
            best = c;
            bestDistance = d;
        }
    }
    return best;
}

}  // namespace op
