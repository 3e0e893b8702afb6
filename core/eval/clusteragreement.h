#pragma once

#include <QString>

#include <vector>

namespace failurespot {

// How well a clustering matches known labels (modeclustering.h re-exports these).

// Fraction of inputs whose truth label is their cluster's most common one.
double clusterPurity(const std::vector<int> &assignment, const std::vector<QString> &truth);

// Hubert-Arabie adjusted Rand index: 1 for the same partition (whatever the labels), about 0 for
// independent ones. Two trivial identical partitions (one block, or all singletons) give 1.
double adjustedRandIndex(const std::vector<int> &a, const std::vector<int> &b);
double adjustedRandIndex(const std::vector<int> &a, const std::vector<QString> &b);

} // namespace failurespot
