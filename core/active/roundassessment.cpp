#include "roundjobs.h"

#include "active/strategybandit.h"
#include "active/auditestimates.h"
#include "active/recordedversions.h"

#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

// Auto's arm for this model's round, and the reward of the previous round's arm (the change of
// the audit AUROC from the previous version to this model, both scored on today's labels).
SelectionStrategy drawAutoArm(const RoundRequest &request, const std::vector<double> &rescored, double aurocNow,
                              RoundModel &m)
{
    const std::vector<RecordedVersion> &versions = request.versions;
    StrategyBandit bandit = replayBandit(versions);
    const std::vector<SelectionStrategy> &arms = bandit.arms();
    SelectionStrategy arm;
    if (request.scoreOnly && !versions.empty() && versions.back().autoArm) {
        arm = *versions.back().autoArm; // the loaded version's round goes on
    } else {
        // A reward only when the round added labels to learn from: a retrain on the same labels,
        // or the start model on the way to its fine-tuning, says nothing about the arm.
        const int armed = lastArmedVersion(versions, versions.size());
        if (!request.scoreOnly && !request.intermediate && armed >= 0 && m.labels > versions[size_t(armed)].labels) {
            const auto it = std::find(arms.begin(), arms.end(), *versions[size_t(armed)].autoArm);
            if (it != arms.end()) {
                m.autoReward = StrategyBandit::rewardFor(rescored[size_t(armed)], aurocNow);
                bandit.update(int(it - arms.begin()), *m.autoReward);
            }
        }
        const int round = int(versions.size()) + (request.scoreOnly ? 0 : 1);
        arm = arms[size_t(bandit.choose(autoDraw(request.fingerprint, round)))];
        if (!request.scoreOnly && !request.intermediate)
            m.autoArm = arm;
    }
    m.banditShares = bandit.describe();
    return arm;
}

} // namespace

SelectionStrategy assessRoundModel(const DatasetArrays &d, const AuditSet &audit, const KnownLabels &labels,
                                       const RoundRequest &request, const std::atomic<bool> *cancel, RoundModel &m)
{
    AuditBand band = calibrateOnAuditSuccesses(d, audit, labels, m.scores, request.alpha, request.seed);
    m.band = std::move(band.band);
    m.bandNote = band.note;
    for (const Eigen::VectorXf &s : m.scores)
        m.detectedOnset.push_back(m.band ? m.band->firstAlarm(s) : -1);
    m.estimates = estimateOnAudit(d, audit, labels, m.scores, m.band, request.alpha, request.seed);

    std::vector<char> trainedOn(d.failed.size(), 0);
    if (m.labels > 0 || m.phase == TrainingPhase::Loaded) // a loaded version was tuned on the labels there are
        for (int i : audit.others)
            trainedOn[size_t(i)] = labels.human.count(i) > 0;
    m.truth = evaluateOnUntrainedTruth(d, trainedOn, m.scores);

    // This model's place among the versions: a loaded one is the last of them, a trained one
    // comes after them.
    const std::vector<RecordedVersion> &versions = request.versions;
    const std::vector<double> rescored = rescoreVersions(d, audit, labels, versions, cancel);
    for (size_t k = 0; k < versions.size(); ++k)
        if (std::isfinite(rescored[k]))
            m.versionAuroc[versions[k].id] = rescored[k];
    const double aurocNow = auditAurocValue(d, audit, labels, m.scores);
    const int here = int(versions.size()) - (request.scoreOnly && !versions.empty() ? 1 : 0);
    constexpr int rounds = 2;
    const int then = here - rounds;
    const double secondsNow = request.scoreOnly && !versions.empty()
                                  ? versions.back().trainingSeconds + versions.back().auditSeconds
                                  : m.trainingSeconds + m.auditSeconds;
    m.stopping = then < 0 ? stoppingHint(aurocNow, std::nan(""), secondsNow, 0.0, rounds, -then, m.auditLabels)
                          : stoppingHint(aurocNow, rescored[size_t(then)], secondsNow,
                                         versions[size_t(then)].trainingSeconds + versions[size_t(then)].auditSeconds, rounds, 0,
                                         m.auditLabels);

    if (request.strategy != SelectionStrategy::Auto)
        return request.strategy;
    return drawAutoArm(request, rescored, aurocNow, m);
}

} // namespace failurespot
