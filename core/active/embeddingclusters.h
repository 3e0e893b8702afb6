#pragma once

#include <Eigen/Core>

#include <vector>

namespace failurespot {

// k-means++ on unit-normalised embeddings (cosine geometry), Lloyd iterations until no
// assignment changes (at most 50), seeded and deterministic. k is clamped to [1, n]; empty
// embeddings fall in cluster 0. Returns each embedding's cluster in [0, k).
std::vector<int> clusterEmbeddings(const std::vector<Eigen::VectorXf> &embeddings, int k, unsigned seed);

} // namespace failurespot
