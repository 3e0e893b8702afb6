#include "command.h"
#include "commandoptions.h"
#include "datasetoption.h"

#include "cliprogress.h"
#include "data/dataerror.h"
#include "model/trainingdata.h"
#include "model/trajectorymethod.h"

#include <QCommandLineParser>

#include <numeric>
#include <random>

namespace failurespot::cli {

namespace {

// Fills the targets of `set` for the label source from what the file carries.
void fillTargets(LabelSource source, const RolloutDataset &dataset, const StackedFeatures &stacked,
                 TrainingSet &set, WeakSupervision &weak, const WeakSupervisionOptions &weakOptions)
{
    const int n = set.trajectories();
    if (source == LabelSource::Weak) {
        std::vector<ActionSignals> signals;
        for (int k = 0; k < n; ++k) {
            const int i = stacked.trajectories[size_t(k)];
            signals.push_back(signalsForTrajectory(dataset.info(), dataset.trajectory(i), dataset.loadTrajectory(i)));
        }
        std::vector<int> failed;
        for (int k = 0; k < n; ++k)
            failed.push_back(dataset.trajectory(stacked.trajectories[size_t(k)]).hasSuccess ? set.failed[size_t(k)] : -1);
        weak = fitWeakSupervision(signals, failed, weakOptions);
        for (int k = 0; k < n; ++k)
            set.targets.segment(set.offsets[size_t(k)], set.offsets[size_t(k) + 1] - set.offsets[size_t(k)]) = pseudoLabels(signals[size_t(k)], weak);
        return;
    }
    for (int k = 0; k < n; ++k) {
        const TrajectoryInfo &t = dataset.trajectory(stacked.trajectories[size_t(k)]);
        const int T = set.offsets[size_t(k) + 1] - set.offsets[size_t(k)];
        Eigen::VectorXf y;
        if (source == LabelSource::Timestamp) {
            if (!t.hasGroundTruth)
                throw DataError(dataset.info().path, t.key, QStringLiteral("@gt_t_dev"),
                                QStringLiteral("--labels timestamp needs per-timestep labels; this file has no ground truth for the trajectory (label it in the workbench)"));
            y = timestepLabels(T, set.failed[size_t(k)], t.gtTDev, t.gtTRec);
        } else {
            if (!t.hasSuccess)
                throw DataError(dataset.info().path, t.key, QStringLiteral("@success"),
                                QStringLiteral("trajectory labels need the outcome"));
            y = Eigen::VectorXf::Constant(T, float(set.failed[size_t(k)]));
        }
        set.targets.segment(set.offsets[size_t(k)], T) = y;
    }
}

QString methodNames()
{
    QStringList names;
    for (const TrajectoryMethod &m : trajectoryMethods())
        names << m.name;
    return names.join(QStringLiteral(", "));
}

// The trajectory method `--labels trajectory` trains: --method's, else the recommended one.
// Its loss, head, epochs, normalisation and projection go into the training request; a --model that
// contradicts its head is refused rather than silently overridden.
std::optional<TrajectoryMethod> chooseMethod(const QCommandLineParser &parser, const QCommandLineOption &methodOption,
                                             const QCommandLineOption &modelOption, const QCommandLineOption &epochsOption,
                                             DetectorConfig &config, LabelSource &source, TrainingOptions &options)
{
    const QString name = parser.isSet(methodOption) ? parser.value(methodOption) : recommendedTrajectoryMethod();
    const std::optional<TrajectoryMethod> method = findTrajectoryMethod(name);
    if (!method) {
        err() << QStringLiteral("train: unknown --method '%1' (one of %2)").arg(name, methodNames()) << Qt::endl;
        return std::nullopt;
    }
    if (method->head && parser.isSet(modelOption) && *method->head != config.kind) {
        err() << QStringLiteral("train: --method %1 trains a %2 head, not --model %3 (use --method trajectory-labels for "
                                "that head)")
                     .arg(method->name, detectorKindName(*method->head), parser.value(modelOption))
              << Qt::endl;
        return std::nullopt;
    }
    if (method->head)
        config.kind = *method->head;
    source = method->loss;
    method->configure(options);
    if (!parser.isSet(epochsOption))
        options.epochs = method->epochs;
    return method;
}

} // namespace

int runTrain(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Trains a failure detector on every trajectory of FILE (a held-out fraction validates)."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("rollout file"));
    const QCommandLineOption model(QStringLiteral("model"), QStringLiteral("mlp or lstm (default mlp)"), QStringLiteral("KIND"), QStringLiteral("mlp"));
    const QCommandLineOption labels(QStringLiteral("labels"),
                                    QStringLiteral("weak, timestamp, trajectory (outcomes only: trains --method) or cumulative (default weak)"),
                                    QStringLiteral("SOURCE"), QStringLiteral("weak"));
    const QCommandLineOption method(QStringLiteral("method"),
                                    QStringLiteral("with --labels trajectory (implied): %1 (default %2, the recommended transfer method)")
                                        .arg(methodNames(), recommendedTrajectoryMethod()),
                                    QStringLiteral("NAME"));
    const QCommandLineOption output({QStringLiteral("o"), QStringLiteral("output")}, QStringLiteral("model file to write"), QStringLiteral("M"));
    const QCommandLineOption from(QStringLiteral("from"), QStringLiteral("fine-tune this model (keeps its normalisation)"), QStringLiteral("M"));
    const QCommandLineOption epochs(QStringLiteral("epochs"), QStringLiteral("epochs (default 30; the method's with --labels trajectory)"),
                                    QStringLiteral("N"), QStringLiteral("30"));
    const QCommandLineOption rate(QStringLiteral("lr"), QStringLiteral("Adam learning rate (default 0.001)"), QStringLiteral("X"), QStringLiteral("0.001"));
    const QCommandLineOption hidden(QStringLiteral("hidden"), QStringLiteral("hidden width (default 256)"), QStringLiteral("N"), QStringLiteral("256"));
    const QCommandLineOption l2(QStringLiteral("l2"), QStringLiteral("L2 penalty (default 0)"), QStringLiteral("X"), QStringLiteral("0"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("random seed (default 0)"), QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption validation(QStringLiteral("validation"), QStringLiteral("fraction held out to pick the best epoch (default 0.2)"), QStringLiteral("X"), QStringLiteral("0.2"));
    parser.addOptions({model, labels, method, output, from, epochs, rate, hidden, l2, seed, validation, featuresOption()});
    parser.process(arguments);
    DetectorConfig config;
    LabelSource source{};
    // --method names a way to train from outcomes, so it implies --labels trajectory.
    const QString labelsValue = parser.isSet(method) && !parser.isSet(labels) ? QStringLiteral("trajectory") : parser.value(labels);
    bool ok = positionals(parser, 1) && parser.isSet(output) &&
              parseDetectorKind(parser.value(model), config.kind) && parseLabelSource(labelsValue, source);
    TrainingOptions options;
    bool n1 = false, n2 = false, n3 = false, n4 = false, n5 = false, n6 = false;
    options.epochs = parser.value(epochs).toInt(&n1);
    options.learningRate = parser.value(rate).toFloat(&n2);
    const int width = parser.value(hidden).toInt(&n3);
    options.l2 = parser.value(l2).toFloat(&n4);
    options.seed = parser.value(seed).toUInt(&n5);
    const double held = parser.value(validation).toDouble(&n6);
    if (!ok || !(n1 && n2 && n3 && n4 && n5 && n6) || width < 1 || held < 0 || held >= 1)
        return usage(parser);
    std::optional<TrajectoryMethod> trajectoryMethod;
    if (source == LabelSource::Trajectory) {
        trajectoryMethod = chooseMethod(parser, method, model, epochs, config, source, options);
        if (!trajectoryMethod)
            return usage(parser);
    } else if (parser.isSet(method)) {
        err() << QStringLiteral("train: --method applies to --labels trajectory, not --labels %1").arg(labelsValue) << Qt::endl;
        return usage(parser);
    }
    config.hiddenLayers = {width};
    config.lstmHidden = width;
    try {
        auto dataset = openDataset(parser, parser.positionalArguments().first());
        std::vector<int> all(size_t(dataset->size()));
        std::iota(all.begin(), all.end(), 0);
        std::mt19937 rng(options.seed);
        std::shuffle(all.begin(), all.end(), rng);
        const size_t heldOut = size_t(held * double(all.size()) + 0.5);
        std::vector<int> valIdx(all.begin(), all.begin() + long(heldOut)), trainIdx(all.begin() + long(heldOut), all.end());
        std::sort(valIdx.begin(), valIdx.end());
        std::sort(trainIdx.begin(), trainIdx.end());
        CliProgress progress(QStringLiteral("train"));
        const StackedFeatures trainRows = stackFeatures(*dataset, trainIdx, progress.callback());
        const StackedFeatures valRows = stackFeatures(*dataset, valIdx, progress.callback());
        TrainingSet train = makeTrainingSet(trainRows, *dataset), val = makeTrainingSet(valRows, *dataset);
        Detector start;
        if (parser.isSet(from))
            start = Detector::load(parser.value(from));
        WeakSupervision weak = start.weak;
        fillTargets(source, *dataset, trainRows, train, weak, {});
        if (source == LabelSource::Weak) {
            // Validation pseudo-labels use the training split's percentiles and etas.
            for (int k = 0; k < val.trajectories(); ++k) {
                const int i = valRows.trajectories[size_t(k)];
                val.targets.segment(val.offsets[size_t(k)], val.offsets[size_t(k) + 1] - val.offsets[size_t(k)]) =
                    pseudoLabels(signalsForTrajectory(dataset->info(), dataset->trajectory(i), dataset->loadTrajectory(i)), weak);
            }
        } else {
            WeakSupervision unused;
            fillTargets(source, *dataset, valRows, val, unused, {});
        }
        auto report = progress.callback();
        TrainingResult result = trainDetector(config, source, train, val.trajectories() ? &val : nullptr, options,
                                              [&](const TrainingProgress &p) {
                                                  return report(p.epoch, p.epochs, QStringLiteral("epoch loss %1 validation %2").arg(p.loss, 0, 'f', 4).arg(p.validation, 0, 'f', 4));
                                              },
                                              parser.isSet(from) ? &start : nullptr);
        progress.finish();
        if (result.cancelled)
            return fail(QStringLiteral("train"), QStringLiteral("cancelled; no model written"));
        if (source == LabelSource::Weak || !parser.isSet(from))
            result.detector.weak = weak;
        result.detector.parent = parser.value(from);
        if (trajectoryMethod)
            result.detector.method = trajectoryMethod->name;
        result.detector.save(parser.value(output));
        out() << QStringLiteral("wrote %1 (%2, labels %3%4, best epoch %5, validation %6)")
                     .arg(parser.value(output), result.detector.config.describe(),
                          trajectoryMethod ? QStringLiteral("trajectory") : labelSourceName(source),
                          trajectoryMethod ? QStringLiteral(", method %1").arg(trajectoryMethod->name) : QString())
                     .arg(result.bestEpoch)
                     .arg(result.history.empty() ? 0.0 : result.history[size_t(std::max(result.bestEpoch, 1) - 1)].validation, 0, 'f', 4)
              << Qt::endl;
        return Ok;
    } catch (const DataError &e) {
        return fail(QStringLiteral("train"), e.text());
    } catch (const Cancelled &) {
        return fail(QStringLiteral("train"), QStringLiteral("cancelled; no model written"));
    }
}

} // namespace failurespot::cli
