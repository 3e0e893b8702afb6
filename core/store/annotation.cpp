#include "annotation.h"

#include <array>

namespace failurespot {

namespace {

template <typename E, size_t N>
std::optional<E> parse(const QString &name, const std::array<std::pair<E, const char *>, N> &table)
{
    for (const auto &[value, text] : table)
        if (name == QLatin1String(text))
            return value;
    return std::nullopt;
}

template <typename E, size_t N>
QString print(E value, const std::array<std::pair<E, const char *>, N> &table)
{
    for (const auto &[v, text] : table)
        if (v == value)
            return QLatin1String(text);
    return {};
}

const std::array<std::pair<Outcome, const char *>, 3> kOutcomes = {{
    {Outcome::CleanSuccess, "clean success"}, {Outcome::Recovered, "recovered"}, {Outcome::Failure, "failure"}}};
const std::array<std::pair<AnnotationStatus, const char *>, 5> kStatuses = {{
    {AnnotationStatus::Unlabeled, "unlabeled"}, {AnnotationStatus::Labeled, "labeled"}, {AnnotationStatus::Skipped, "skipped"},
    {AnnotationStatus::Unclear, "unclear"}, {AnnotationStatus::NeedsReview, "needs review"}}};
const std::array<std::pair<AnnotationSource, const char *>, 3> kSources = {{
    {AnnotationSource::Human, "human"}, {AnnotationSource::Simulated, "simulated"}, {AnnotationSource::Imported, "imported"}}};

} // namespace

QString outcomeName(Outcome outcome) { return print(outcome, kOutcomes); }

const QStringList &failureModeNames()
{
    static const QStringList names = {QStringLiteral("repeated-grasp"), QStringLiteral("stagnation"), QStringLiteral("swinging"),
                                      QStringLiteral("drop"), QStringLiteral("other")};
    return names;
}

QString failureModeTitle(const QString &mode)
{
    if (mode == QLatin1String("repeated-grasp"))
        return QStringLiteral("repeated ineffective actions");
    if (mode == QLatin1String("swinging"))
        return QStringLiteral("large-amplitude motion");
    if (mode == QLatin1String("drop"))
        return QStringLiteral("missed or dropped object");
    return mode;
}
std::optional<Outcome> parseOutcome(const QString &name) { return parse(name, kOutcomes); }
QString statusName(AnnotationStatus status) { return print(status, kStatuses); }
std::optional<AnnotationStatus> parseStatus(const QString &name) { return parse(name, kStatuses); }
QString sourceName(AnnotationSource source) { return print(source, kSources); }
std::optional<AnnotationSource> parseSource(const QString &name) { return parse(name, kSources); }

bool Annotation::sameLabel(const Annotation &o) const
{
    return outcome == o.outcome && tDev == o.tDev && tRec == o.tRec && status == o.status && note == o.note &&
           failureMode == o.failureMode;
}

} // namespace failurespot
