#include "auditestimates.h"

#include "data/rolloutdataset.h"
#include "eval/auroc.h"
#include "model/datasetarrays.h"

#include <QStringList>

#include <algorithm>

namespace failurespot {

namespace {

std::vector<int> labeledMembers(const AuditSet &audit, const KnownLabels &labels)
{
    std::vector<int> out;
    for (int i : audit.members)
        if (labels.human.count(i))
            out.push_back(i);
    return out;
}

int longestCurve(const std::vector<Eigen::VectorXf> &scores)
{
    int longest = 0;
    for (const Eigen::VectorXf &s : scores)
        longest = std::max(longest, int(s.size()));
    return longest;
}

} // namespace

double auditAurocValue(const DatasetArrays &d, const AuditSet &audit, const KnownLabels &labels,
                       const std::vector<Eigen::VectorXf> &scores)
{
    std::vector<Eigen::VectorXf> s, y;
    for (int i : labeledMembers(audit, labels)) {
        s.push_back(scores[size_t(i)]);
        y.push_back(labels.labels(d, i));
    }
    return auditTimestampAuroc(s, y, 0, 0).value;
}

AuditBand calibrateOnAuditSuccesses(const DatasetArrays &d, const AuditSet &audit, const KnownLabels &labels,
                                    const std::vector<Eigen::VectorXf> &scores, double alpha, unsigned seed, int excluded)
{
    AuditBand b;
    std::vector<Eigen::VectorXf> curves;
    for (int i : audit.members)
        if (i != excluded && !labels.failed(d, i) && (labels.human.count(i) || d.dataset->trajectory(i).hasSuccess))
            curves.push_back(scores[size_t(i)]);
    if (curves.size() < 4) {
        b.note = QStringLiteral("no band: %1 audit success(es) to calibrate it on, at least 4 are needed (a larger audit "
                                "share gives more)")
                     .arg(curves.size());
        return b;
    }
    const int longest = longestCurve(scores);
    b.band = calibrateBand(curves, alpha, BandQuantile::Rank, seed, longest);
    b.note = QStringLiteral("calibrated on %1 audit successes (rank quantile, alpha = %2)").arg(curves.size()).arg(alpha);
    if (!std::isfinite(b.band->h)) {
        // Too few calibration curves for the finite-sample rank at this alpha: the band would
        // be infinite and never alarm. The interpolated quantile still gives one.
        b.band = calibrateBand(curves, alpha, BandQuantile::Linear, seed, longest);
        b.note = QStringLiteral("calibrated on %1 audit successes (linear quantile, alpha = %2: too few "
                                "for the rank quantile's guarantee)")
                     .arg(curves.size()).arg(alpha);
    }
    return b;
}

AuditEstimates estimateOnAudit(const DatasetArrays &d, const AuditSet &audit, const KnownLabels &labels,
                               const std::vector<Eigen::VectorXf> &scores, const std::optional<ConformalBand> &band,
                               double alpha, unsigned seed)
{
    AuditEstimates e;
    const std::vector<int> labeled = labeledMembers(audit, labels);
    e.members = int(audit.members.size());
    e.labeled = int(labeled.size());
    QStringList notes;

    std::vector<Eigen::VectorXf> s, y;
    std::vector<double> trajectoryScores;
    std::vector<int> outcomes;
    for (int i : labeled) {
        const Eigen::VectorXf &p = scores[size_t(i)];
        s.push_back(p);
        y.push_back(labels.labels(d, i));
        // As the experiments: the max score before the task's shortest rollout, so length alone
        // does not separate failures (which run to the step limit) from successes.
        const auto limit = d.taskMinSteps.find(d.task[size_t(i)]);
        const Eigen::Index upTo = limit == d.taskMinSteps.end() ? p.size() : std::min<Eigen::Index>(p.size(), limit->second);
        trajectoryScores.push_back(upTo > 0 ? double(p.head(upTo).maxCoeff()) : 0.0);
        outcomes.push_back(labels.failed(d, i));
    }
    if (e.labeled < kMinimumAuditLabels) {
        e.neededForAuroc = kMinimumAuditLabels - e.labeled;
    } else {
        e.timestampAuroc = auditTimestampAuroc(s, y, seed);
        e.trajectoryAuroc = auroc(trajectoryScores, outcomes);
        if (!e.timestampAuroc.defined()) {
            e.neededForAuroc = 1;
            notes << QStringLiteral("the audit labels have only one class of timesteps: an audit failure (or success) is needed");
        }
    }

    if (band) {
        std::vector<bool> alarmed, failed;
        for (int i : labeled) {
            const bool isFailure = labels.failed(d, i);
            std::optional<ConformalBand> judge = band;
            if (!isFailure) {
                judge = calibrateOnAuditSuccesses(d, audit, labels, scores, alpha, seed, i).band;
                if (!judge)
                    continue; // too few other successes to judge this one without its own curve
            }
            alarmed.push_back(judge->firstAlarm(scores[size_t(i)]) >= 0);
            failed.push_back(isFailure);
        }
        e.alarms = auditAlarmQuality(alarmed, failed);
        if (e.alarms.precision.n == 0)
            notes << QStringLiteral("no alarm on an audit trajectory yet, so no precision");
        if (e.alarms.recall.n == 0)
            notes << QStringLiteral("no labeled audit failure yet, so no recall");
    }
    e.note = notes.join(QStringLiteral("; "));
    return e;
}

TruthEvaluation evaluateOnUntrainedTruth(const DatasetArrays &d, const std::vector<char> &trainedOn,
                                         const std::vector<Eigen::VectorXf> &scores)
{
    TruthEvaluation t;
    if (!d.hasTimestampLabels)
        return t;
    std::vector<double> s;
    std::vector<int> y;
    for (int i = 0; i < int(d.failed.size()); ++i) {
        if (trainedOn[size_t(i)])
            continue;
        const Eigen::VectorXf truth = d.groundTruth.segment(d.features.offsets[size_t(i)], d.rows(i));
        for (Eigen::Index k = 0; k < truth.size(); ++k) {
            s.push_back(scores[size_t(i)][k]);
            y.push_back(truth[k] >= 0.5f);
        }
        ++t.trajectories;
    }
    t.timestampAuroc = auroc(s, y);
    return t;
}

StoppingHint stoppingHint(double aurocNow, double aurocThen, double secondsNow, double secondsThen, int rounds,
                          int roundsMissing, int auditLabels)
{
    StoppingHint h;
    h.rounds = rounds;
    if (roundsMissing > 0) {
        h.sentence = QStringLiteral("No stopping hint yet: it compares this model with the one %1 rounds ago, "
                                    "%2 more round(s) needed.")
                         .arg(rounds).arg(roundsMissing);
        return h;
    }
    if (!std::isfinite(aurocNow) || !std::isfinite(aurocThen)) {
        h.sentence = QStringLiteral("No stopping hint yet: the audit labels do not give both models an AUROC "
                                    "(they need failing and healthy timesteps, and the older model's file).");
        return h;
    }
    h.gain = aurocNow - aurocThen;
    h.minutes = (secondsNow - secondsThen) / 60.0;
    if (!std::isfinite(h.minutes) || h.minutes <= 0.0) {
        h.sentence = QStringLiteral("No stopping hint: no labeled time was added in the last %1 rounds.").arg(rounds);
        return h;
    }
    h.pointsPerHour = 100.0 * h.gain / (h.minutes / 60.0);
    const QString verdict = h.pointsPerHour < kWorthwhilePointsPerHour
                                ? QStringLiteral("below %1 point per hour, more labels in this order add little: consider stopping")
                                      .arg(kWorthwhilePointsPerHour)
                                : QStringLiteral("labeling still pays off");
    h.sentence = QStringLiteral("The last %1 rounds added %2 AUROC points per labeled hour (%3 points in %4 labeled minutes, "
                                "on %5 audit labels); %6.")
                     .arg(rounds)
                     .arg(QString::asprintf("%+.1f", h.pointsPerHour))
                     .arg(QString::asprintf("%+.1f", 100.0 * h.gain))
                     .arg(h.minutes, 0, 'f', 1)
                     .arg(auditLabels)
                     .arg(verdict);
    return h;
}

} // namespace failurespot
