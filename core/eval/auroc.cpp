#include "auroc.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace failurespot {

double auroc(const std::vector<double> &scores, const std::vector<int> &labels)
{
    // Mann-Whitney U with mid-ranks for ties.
    const size_t n = scores.size();
    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), size_t(0));
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return scores[a] < scores[b]; });
    double positiveRankSum = 0.0;
    size_t positives = 0;
    for (size_t i = 0; i < n;) {
        size_t j = i;
        while (j < n && scores[order[j]] == scores[order[i]])
            ++j;
        const double midRank = 0.5 * double(i + 1 + j); // ranks i+1 .. j
        for (size_t k = i; k < j; ++k) {
            if (labels[order[k]] != 0) {
                positiveRankSum += midRank;
                ++positives;
            }
        }
        i = j;
    }
    const size_t negatives = n - positives;
    if (positives == 0 || negatives == 0)
        return std::numeric_limits<double>::quiet_NaN();
    const double u = positiveRankSum - double(positives) * double(positives + 1) / 2.0;
    return u / (double(positives) * double(negatives));
}

} // namespace failurespot
