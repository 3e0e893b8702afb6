#pragma once

#include <QString>

#include <vector>

namespace failurespot {

class RolloutDataset;

// Audit labels (docs/method.md, "The workbench's loop"): every trajectory is in the queue, and a
// share of each round is drawn uniformly at random; those labels are never trained on and
// measure the detector. The draw is a hash of (dataset fingerprint, trajectory key) read as a
// number in [0, 1): no seed, no model, nothing stored, so every client of a team database agrees
// and a larger share's set contains a smaller share's.
// The default audit share, for the workbench and the learning curves alike: the top of the
// 10-20 % range, so a 40-trajectory dataset has about 8 audit trajectories and a curve's 36
// labels 7 (docs/method.md, "Learning curves").
inline constexpr double kDefaultAuditShare = 0.2;
inline constexpr double kMaximumAuditShare = 0.5;

// The trajectory's draw in [0, 1): in the audit set of share s when below s.
double auditDraw(const QString &fingerprint, const QString &key);

struct AuditSet
{
    double share = 0.0;
    std::vector<int> members;   // dataset indices in the audit set, by ascending draw: the order they are asked in
    std::vector<int> others;    // every other dataset index, ascending
    std::vector<char> isMember; // per dataset index

    bool contains(int index) const { return index >= 0 && index < int(isMember.size()) && isMember[size_t(index)]; }
};
// `share` is clamped to [0, kMaximumAuditShare].
AuditSet makeAuditSet(const RolloutDataset &dataset, const QString &fingerprint, double share);

// Places of a round's `budget` that go to audit trajectories: round(share x budget), at least 1
// when the share is positive and the budget at least 2 (so a small round still measures).
int auditPlaces(double share, int budget);

} // namespace failurespot
