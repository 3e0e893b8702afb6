#pragma once

#include <Eigen/Core>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace failurespot {

// How the queue and the active-learning rounds rank unlabeled trajectories (docs/method.md,
// "Selection strategies"). Entropy is the paper's; OnsetEntropy, Stratified and Mixed are
// ours, each answering why entropy loses on our data: the weak model is uncertain on
// ambiguous-but-healthy approaches, so per-step uncertainty spends labels on them.
enum class SelectionStrategy {
    Entropy,         // mean_t H(p_t)
    LeastConfidence, // mean_t (1 - max(p_t, 1 - p_t))
    Margin,          // mean_t (1 - |2 p_t - 1|)
    Random,          // a seeded shuffle
    Diverse,         // entropy minus a penalty for cosine similarity to those picked before
    OnsetEntropy,    // entropy of the predicted onset time (or "never"), not of p_t
    Stratified,      // entropy within k-means clusters of trajectory embeddings, fewest labels first
    Mixed,           // random (exploration) for a share of the budget that shrinks as labels grow
    EntropyPerSecond,// cost-aware: mean entropy per predicted annotator-second (Candidate::cost)
    // A bandit over strategies chosen while labeling (StrategyBandit): the caller's bandit picks
    // the round's arm (SelectionContext::autoArm) and this ranks by that arm.
    Auto,
};

QString strategyName(SelectionStrategy s);
// The queue's default and `select`'s: the strategy the measured learning curves favour
// (docs/results.md, "Label efficiency", says which and why).
SelectionStrategy defaultStrategy();
std::optional<SelectionStrategy> parseStrategy(const QString &name);
const std::vector<SelectionStrategy> &allStrategies();
QStringList strategyNames();
// One sentence for menus and tooltips.
QString strategyDescription(SelectionStrategy s);

// H(p) = -p log p - (1 - p) log(1 - p), natural log, 0 at p = 0 or 1.
double binaryEntropy(double p);

// The onset distribution the scores imply: F_t = max_{s<=t} p_s read as P(onset <= t), mass
// F_t - F_{t-1} at each t and 1 - F_{T-1} on "never". Its entropy divided by log(T + 1), in [0, 1].
double onsetEntropy(const Eigen::Ref<const Eigen::VectorXf> &p);

// The trajectory's uncertainty under a strategy (higher = ask a human first): least confidence
// and margin as above, onset entropy for OnsetEntropy, mean binary entropy for the others.
double trajectoryUncertainty(const Eigen::Ref<const Eigen::VectorXf> &p, SelectionStrategy strategy);

struct Candidate
{
    int index = 0;             // caller's trajectory index
    Eigen::VectorXf scores;    // p_t
    Eigen::VectorXf embedding; // diverse and stratified: e.g. the mean feature vector
    double cost = 1.0;         // entropy-per-second: predicted annotator-seconds (AnnotationCostModel)
};

// What a ranking may take into account besides the candidates.
struct SelectionContext
{
    unsigned seed = 0;
    double diversity = 0.5;  // diverse: lambda as a multiple of the spread of U
    // mixed: labels so far as a share of the campaign's final budget, in [0, 1]; the round's
    // random share is 1 - progress.
    double progress = 0.0;
    // stratified: embeddings of the trajectories already labeled (clusters holding fewer of
    // them are asked first) and the number of clusters (0: round(sqrt(n / 2)), n = candidates
    // plus labeled, at least 2).
    std::vector<Eigen::VectorXf> labeledEmbeddings;
    int clusters = 0;
    // auto: the strategy the caller's bandit drew for this round (never Auto itself).
    SelectionStrategy autoArm = SelectionStrategy::Entropy;
};

// One ranked trajectory and why it is where it is.
struct RankedTrajectory
{
    int index = 0;
    double uncertainty = 0.0; // U_i under the strategy's uncertainty measure
    double score = 0.0;       // what the ranking ordered by (U_i, or U_i minus the diversity penalty)
    double similarity = 0.0;  // diverse: max cosine similarity to the trajectories ranked above
    int cluster = -1;         // stratified: its cluster, and that cluster's labels so far
    int clusterLabels = 0;
    bool explored = false;    // mixed and random: drawn at random rather than for its uncertainty
    double cost = 0.0;        // entropy-per-second: the predicted seconds it was divided by
};

// Budget as a fraction of `seenTrajectories`, rounded to nearest (0.15 x 90 = 13.5 -> 14).
int selectionBudget(double fraction, int seenTrajectories);

// Ranks the candidates (already-labeled trajectories must be left out by the caller) and
// returns the top `budget` in order. Deterministic for a context's seed; ties keep the
// caller's order.
std::vector<RankedTrajectory> selectTrajectories(const std::vector<Candidate> &candidates, int budget,
                                                 SelectionStrategy strategy, const SelectionContext &context = {});

} // namespace failurespot
