#include "clusteragreement.h"

#include <algorithm>
#include <map>

namespace failurespot {

namespace {

double choose2(double n)
{
    return 0.5 * n * (n - 1.0);
}

std::vector<int> indices(const std::vector<QString> &labels)
{
    std::map<QString, int> ids;
    std::vector<int> out;
    out.reserve(labels.size());
    for (const QString &l : labels)
        out.push_back(ids.emplace(l, int(ids.size())).first->second);
    return out;
}

} // namespace

double clusterPurity(const std::vector<int> &assignment, const std::vector<QString> &truth)
{
    std::map<int, std::map<QString, int>> table;
    const size_t n = std::min(assignment.size(), truth.size());
    for (size_t i = 0; i < n; ++i)
        ++table[assignment[i]][truth[i]];
    int majority = 0;
    for (const auto &[cluster, counts] : table) {
        int best = 0;
        for (const auto &[label, count] : counts)
            best = std::max(best, count);
        majority += best;
    }
    return n == 0 ? 0.0 : double(majority) / double(n);
}

double adjustedRandIndex(const std::vector<int> &a, const std::vector<int> &b)
{
    const size_t n = std::min(a.size(), b.size());
    std::map<std::pair<int, int>, int> cells;
    std::map<int, int> rows, cols;
    for (size_t i = 0; i < n; ++i) {
        ++cells[{a[i], b[i]}];
        ++rows[a[i]];
        ++cols[b[i]];
    }
    double index = 0.0, sumA = 0.0, sumB = 0.0;
    for (const auto &[cell, count] : cells)
        index += choose2(count);
    for (const auto &[label, count] : rows)
        sumA += choose2(count);
    for (const auto &[label, count] : cols)
        sumB += choose2(count);
    const double expected = n < 2 ? 0.0 : sumA * sumB / choose2(double(n));
    const double maximum = 0.5 * (sumA + sumB);
    if (maximum - expected == 0.0)
        return 1.0; // both trivial and equal: sklearn's convention
    return (index - expected) / (maximum - expected);
}

double adjustedRandIndex(const std::vector<int> &a, const std::vector<QString> &b)
{
    return adjustedRandIndex(a, indices(b));
}

} // namespace failurespot
