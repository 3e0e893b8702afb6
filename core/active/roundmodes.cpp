#include "roundjobs.h"

#include "modes/modediscovery.h"

#include <algorithm>
#include <cmath>

namespace failurespot {

void analyseRoundModes(const DatasetArrays &d, const AuditSet &audit, const KnownLabels &labels, unsigned seed,
                           RoundModel &m)
{
    // Discovery after each onset (the annotator's, else the detected one), then the per-mode
    // table over every trajectory the detector was not fine-tuned on whose labels are known
    // (tag, else the simulator's mode, else the suggestion).
    const int n = int(d.failed.size());
    std::vector<char> trainedOn(size_t(n), 0);
    if (m.labels > 0 || m.phase == TrainingPhase::Loaded) // a loaded version was tuned on the labels there are
        for (int i : audit.others)
            trainedOn[size_t(i)] = labels.human.count(i) > 0;
    ModeDiscoveryInput input;
    input.signals = &d.signals;
    input.actions = d.actions.size() == size_t(n) ? &d.actions : nullptr;
    input.seed = seed;
    for (int i = 0; i < n; ++i) {
        const auto human = labels.human.find(i);
        const bool labeled = human != labels.human.end();
        input.deviated.push_back(labeled ? (human->second.failed || human->second.tDev >= 0) : d.failed[size_t(i)] != 0);
        input.onset.push_back(labeled && human->second.tDev >= 0 ? human->second.tDev : m.detectedOnset[size_t(i)]);
        input.tag.push_back(labeled ? human->second.mode : QString());
    }
    m.modes = discoverModes(*d.dataset, input);
    m.suggestedMode = m.modes.suggestionByTrajectory;
    if (!m.band) {
        m.perModeNote = QStringLiteral("no band, so no alarms to count");
        return;
    }
    std::vector<EvaluatedTrajectory> evaluated;
    std::vector<QString> modes;
    for (int i = 0; i < n; ++i) {
        if (trainedOn[size_t(i)] || !labels.known(d, i))
            continue;
        const auto human = labels.human.find(i);
        EvaluatedTrajectory t;
        t.key = d.dataset->trajectory(i).key;
        t.task = d.task[size_t(i)];
        t.failed = labels.failed(d, i);
        t.tDev = labels.tDev(d, i);
        t.scores = m.scores[size_t(i)];
        t.labels = labels.labels(d, i);
        QString mode;
        if (t.failed || t.tDev >= 0) {
            mode = human != labels.human.end() ? human->second.mode : QString();
            const QString &truth = d.dataset->trajectory(i).gtMode;
            if (mode.isEmpty() && !truth.isEmpty() && truth != QLatin1String("none"))
                mode = truth;
            if (mode.isEmpty())
                mode = m.suggestedMode[size_t(i)];
            if (mode.isEmpty())
                mode = QStringLiteral("other");
        }
        evaluated.push_back(std::move(t));
        modes.push_back(mode);
    }
    m.perMode = perModeMetrics(evaluated, modes, *m.band);
}

} // namespace failurespot
