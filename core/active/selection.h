#pragma once

#include <Eigen/Core>
#include <QString>

#include <optional>
#include <vector>

namespace failurespot {

enum class SelectionStrategy { Entropy, LeastConfidence, Margin, Random, Diverse };

QString strategyName(SelectionStrategy s);
std::optional<SelectionStrategy> parseStrategy(const QString &name);

// H(p) = -p log p - (1 - p) log(1 - p), natural log, 0 at p = 0 or 1.
double binaryEntropy(double p);

// The trajectory score a strategy ranks by (higher = ask a human first):
//  entropy: U_i = mean_t H(p_t); least confidence: mean_t (1 - max(p_t, 1 - p_t));
//  margin: mean_t (1 - |2 p_t - 1|); random and diverse use entropy as their reported score.
double trajectoryUncertainty(const Eigen::Ref<const Eigen::VectorXf> &p, SelectionStrategy strategy);

struct Candidate
{
    int index = 0;            // caller's trajectory index
    Eigen::VectorXf scores;   // p_t
    Eigen::VectorXf embedding; // for the diverse strategy: e.g. the mean feature vector
};

struct RankedTrajectory
{
    int index = 0;
    double uncertainty = 0.0; // U_i under the strategy
};

// Budget as a fraction of `seenTrajectories`, rounded to nearest (0.15 x 90 = 13.5 -> 14).
int selectionBudget(double fraction, int seenTrajectories);

// Ranks the candidates (already-labeled trajectories must be left out by the caller) and
// returns the top `budget`. Random shuffles with `seed`. Diverse picks greedily by
// U_i - lambda * max cosine similarity to the trajectories already picked, lambda = `diversity`
// times the spread (max - min) of U over the candidates.
std::vector<RankedTrajectory> selectTrajectories(const std::vector<Candidate> &candidates, int budget,
                                                 SelectionStrategy strategy, unsigned seed = 0,
                                                 double diversity = 0.5);

} // namespace failurespot
