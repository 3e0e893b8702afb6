#pragma once

#include "active/selection.h"
#include "active/strategybandit.h"
#include "active/auditset.h"
#include "active/knownlabels.h"

#include <QString>

#include <atomic>
#include <cmath>
#include <optional>
#include <vector>

namespace failurespot {

// A recorded model version as the loop reads it back: to score it again on today's audit labels
// (the stopping hint, auto's reward, the learning curve) and to replay auto's bandit.
struct RecordedVersion
{
    qint64 id = 0;
    QString detectorFile;
    int labels = 0;                  // non-audit labels it was fine-tuned on
    double trainingSeconds = std::nan(""); // annotator time of those labels; NaN: not recorded
    double auditSeconds = 0.0;       // and of the audit labels there were
    std::optional<SelectionStrategy> autoArm; // the arm its round was ranked by
    std::optional<double> autoReward;         // the reward of the previous version's arm, computed when this one was trained
};

// The timestamp AUROC of each version's detector on today's audit labels, NaN where its file is
// missing or unreadable (another machine's) or the labels lack a class. Stops early on `cancel`.
std::vector<double> rescoreVersions(const DatasetArrays &d, const AuditSet &audit, const KnownLabels &labels,
                                    const std::vector<RecordedVersion> &versions, const std::atomic<bool> *cancel = nullptr);

// The bandit after every recorded reward, in version order: the reward on a version belongs to
// the arm of the newest earlier version that drew one (start models on the way to a fine-tuning
// draw none), so a project reopened anywhere continues where it stopped.
StrategyBandit replayBandit(const std::vector<RecordedVersion> &versions);
// The newest of the first `count` versions that drew an arm, -1 when none: whose arm a reward is for.
int lastArmedVersion(const std::vector<RecordedVersion> &versions, size_t count);

// The uniform draw in [0, 1) that picks auto's arm for `round` (1-based version number): a
// mt19937 seeded from the dataset fingerprint and the round, so a replay draws the same arms.
double autoDraw(const QString &fingerprint, int round);

} // namespace failurespot
