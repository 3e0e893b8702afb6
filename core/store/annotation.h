#pragma once

#include <QDateTime>
#include <QString>
#include <QStringList>

#include <optional>

namespace failurespot {

enum class Outcome { CleanSuccess, Recovered, Failure };
enum class AnnotationStatus { Unlabeled, Labeled, Skipped, Unclear, NeedsReview };
enum class AnnotationSource { Human, Simulated, Imported };

QString outcomeName(Outcome outcome);             // "clean success", "recovered", "failure"
std::optional<Outcome> parseOutcome(const QString &name);
QString statusName(AnnotationStatus status);      // "unlabeled", "labeled", "skipped", "unclear", "needs review"
std::optional<AnnotationStatus> parseStatus(const QString &name);
QString sourceName(AnnotationSource source);      // "human", "simulated", "imported"
std::optional<AnnotationSource> parseSource(const QString &name);

// The failure modes an annotation may carry (the ids stored and exported), in display order,
// and their titles: "repeated-grasp" is "repeated ineffective actions", "swinging" is
// "large-amplitude motion", "drop" is "missed or dropped object".
const QStringList &failureModeNames();
QString failureModeTitle(const QString &mode);

// One annotator's label of one trajectory. Timestamps are 0-based indices; -1 = no value.
struct Annotation
{
    qint64 id = 0;                 // 0 until stored
    QString dataset;               // content fingerprint of the dataset
    QString trajectory;            // trajectory key
    std::optional<Outcome> outcome;
    int tDev = -1;
    int tRec = -1;
    AnnotationStatus status = AnnotationStatus::Unlabeled;
    QString annotator;
    QString note;
    QString failureMode;           // empty, or "repeated-grasp", "stagnation", "swinging", "drop", "other"
    double secondsSpent = 0.0;
    // The "frames watched", counted in policy timesteps so that files without video
    // count too: the distinct timesteps that were on screen (the timestep of each video frame
    // shown, or of the score chart's cursor without video) while the trajectory was open, in
    // [0, T]. On a later visit the workbench keeps the larger of the stored and the new count.
    int timestepsWatched = 0;
    AnnotationSource source = AnnotationSource::Human;
    QDateTime created;             // UTC, set by the store
    QDateTime updated;

    bool sameLabel(const Annotation &other) const; // outcome, t_dev, t_rec, status, note
};

} // namespace failurespot
