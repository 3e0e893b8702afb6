#include "trainer.h"
#include "adamoptimizer.h"

#include "network.h"

#include "eval/auroc.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>

namespace failurespot {

namespace {


// The trajectory of `set` that holds stacked row `row`.
int trajectoryOfRow(const TrainingSet &set, int row)
{
    return int(std::upper_bound(set.offsets.begin(), set.offsets.end(), row) - set.offsets.begin()) - 1;
}

// Copies the selected rows into a batch and normalises them as `detector` does, each row by
// its own trajectory's task.
void gather(const TrainingSet &set, const Detector &detector, const std::vector<int> &rows, Batch &batch)
{
    batch.inputs.resize(Eigen::Index(rows.size()), set.features->cols());
    for (size_t r = 0; r < rows.size(); ++r)
        batch.inputs.row(Eigen::Index(r)) = set.features->row(rows[r]);
    if (!detector.taskNormalizer) {
        detector.scaler.applyTo(batch.inputs);
        return;
    }
    for (size_t r = 0; r < rows.size(); ++r)
        detector.taskNormalizer->applyTo(set.taskOf(trajectoryOfRow(set, rows[r])), batch.inputs.middleRows(Eigen::Index(r), 1));
}

float classWeight(float y, const TrainingOptions &o)
{
    return y * o.positiveWeight + (1.0f - y) * o.negativeWeight;
}

// Scores every trajectory of `set` and returns the timestamp AUROC over its labeled
// trajectories (targets >= 0.5 are positives); NaN when a class is missing.
double validationAuroc(Network &network, const TrainingSet &set, const Detector &detector)
{
    std::vector<double> scores;
    std::vector<int> labels;
    Batch batch;
    for (int i = 0; i < set.trajectories(); ++i) {
        if (!set.labeled[size_t(i)])
            continue;
        std::vector<int> rows(size_t(set.offsets[size_t(i) + 1] - set.offsets[size_t(i)]));
        std::iota(rows.begin(), rows.end(), set.offsets[size_t(i)]);
        gather(set, detector, rows, batch);
        batch.offsets = {0, int(rows.size())};
        const Eigen::VectorXf logits = network.forward(batch, false, nullptr);
        for (size_t r = 0; r < rows.size(); ++r) {
            scores.push_back(logits[Eigen::Index(r)]);
            labels.push_back(set.targets[rows[r]] >= 0.5f);
        }
    }
    return auroc(scores, labels);
}

// The task keys of `trajectories` as the indices TaskProjection::fit reads, ordered as their
// task ids (a key is taskKey(id); other keys after them, as text), so a TrainingSet orders its
// tasks as the experiment's DatasetArrays does.
std::vector<int> taskIndices(const TrainingSet &set, const std::vector<int> &trajectories)
{
    const auto before = [](const QString &a, const QString &b) {
        bool idA = false, idB = false;
        const long long x = a.toLongLong(&idA), y = b.toLongLong(&idB);
        if (idA && idB)
            return x < y;
        return idA != idB ? idA : a < b;
    };
    std::vector<QString> keys;
    for (int i : trajectories)
        keys.push_back(set.taskOf(i));
    std::vector<QString> distinct = keys;
    std::sort(distinct.begin(), distinct.end(), before);
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    std::vector<int> indices;
    for (const QString &key : keys)
        indices.push_back(int(std::lower_bound(distinct.begin(), distinct.end(), key, before) - distinct.begin()));
    return indices;
}

// `set` with its labeled trajectories' rows projected once, block by block as a trajectory is
// scored (Detector::probabilities), into `storage`.
TrainingSet projectedSet(const TrainingSet &set, const TaskProjection &projection, RowMatrixXf &storage)
{
    storage = *set.features;
    for (int i = 0; i < set.trajectories(); ++i)
        if (set.labeled[size_t(i)])
            projection.applyTo(storage.middleRows(set.offsets[size_t(i)], set.offsets[size_t(i) + 1] - set.offsets[size_t(i)]));
    TrainingSet projected = set;
    projected.features = &storage;
    return projected;
}

} // namespace

TaskProjection fitTaskProjection(const TrainingSet &set)
{
    std::vector<int> trajectories;
    std::map<QString, int> shortest;
    for (int i = 0; i < set.trajectories(); ++i) {
        const int length = set.offsets[size_t(i) + 1] - set.offsets[size_t(i)];
        if (!set.labeled[size_t(i)] || length == 0)
            continue;
        trajectories.push_back(i);
        const auto [it, added] = shortest.emplace(set.taskOf(i), length);
        if (!added)
            it->second = std::min(it->second, length);
    }
    if (trajectories.empty())
        throw std::invalid_argument("task projection: no labeled rows to fit on");
    std::vector<int> offsets{0};
    for (int i : trajectories)
        offsets.push_back(offsets.back() + shortest.at(set.taskOf(i)));
    RowMatrixXf early(offsets.back(), set.features->cols());
    for (size_t k = 0; k < trajectories.size(); ++k)
        early.middleRows(offsets[k], offsets[k + 1] - offsets[k]) =
            set.features->middleRows(set.offsets[size_t(trajectories[k])], offsets[k + 1] - offsets[k]);
    return TaskProjection::fit(early, offsets, taskIndices(set, trajectories), TaskProjection::Options());
}

FeatureScaler fitScaler(const RowMatrixXf &rows, const std::vector<int> *subset)
{
    FeatureScaler s;
    const Eigen::Index count = subset ? Eigen::Index(subset->size()) : rows.rows();
    auto row = [&](Eigen::Index k) { return rows.row(subset ? (*subset)[size_t(k)] : k); };
    const double n = double(std::max<Eigen::Index>(count, 1));
    Eigen::RowVectorXd mean = Eigen::RowVectorXd::Zero(rows.cols());
    for (Eigen::Index k = 0; k < count; ++k)
        mean += row(k).cast<double>();
    mean /= n;
    Eigen::RowVectorXd var = Eigen::RowVectorXd::Zero(rows.cols());
    for (Eigen::Index k = 0; k < count; ++k)
        var += (row(k).cast<double>() - mean).array().square().matrix();
    var /= n;
    s.mean = mean.cast<float>();
    s.inverseStd = (1.0 / var.array().sqrt().max(1e-6)).cast<float>().matrix();
    return s;
}

TaskNormalizer fitTaskNormalizer(const TrainingSet &set, TaskNormalization mode)
{
    TaskNormalizer::Options options;
    options.mode = mode;
    TaskNormalizer normalizer(int(set.features->cols()), options);
    for (int i = 0; i < set.trajectories(); ++i)
        if (set.labeled[size_t(i)])
            normalizer.observe(set.taskOf(i), set.features->middleRows(set.offsets[size_t(i)], set.offsets[size_t(i) + 1] - set.offsets[size_t(i)]));
    normalizer.finalize();
    return normalizer;
}

TrainingResult trainDetector(const DetectorConfig &configIn, LabelSource source, const TrainingSet &given,
                             const TrainingSet *givenValidation, const TrainingOptions &options,
                             const TrainingCallback &callback, const Detector *start)
{
    if (options.taskProjection && options.taskNormalization)
        throw std::invalid_argument("training: a task projection and per-task statistics do not combine");
    DetectorConfig config = start ? start->config : configIn;
    config.inputDim = int(given.features->cols());
    std::mt19937 rng(options.seed);
    auto network = Network::create(config);
    TrainingResult result;
    Detector &best = result.detector;
    best.config = config;
    best.trainedOn = source;
    bool anyTraining = false;
    for (int i = 0; i < given.trajectories() && !anyTraining; ++i)
        anyTraining = given.labeled[size_t(i)] && given.offsets[size_t(i) + 1] > given.offsets[size_t(i)];
    if (start) {
        best.scaler = start->scaler;
        best.taskNormalizer = start->taskNormalizer;
        best.taskProjection = start->taskProjection;
        best.method = start->method;
        best.weak = start->weak;
        network->parameters() = start->parameters;
    } else {
        network->initialise(rng);
        if (options.taskProjection && anyTraining)
            best.taskProjection = fitTaskProjection(given);
    }
    // A projected detector trains on its rows projected once, as it scores them, and its pooled
    // z-scoring is that of the projected rows (the experiment's TaskProject-MLP does the same).
    RowMatrixXf projectedRows, projectedValidationRows;
    const TrainingSet train = best.taskProjection ? projectedSet(given, *best.taskProjection, projectedRows) : given;
    std::optional<TrainingSet> projectedValidation;
    if (best.taskProjection && givenValidation)
        projectedValidation = projectedSet(*givenValidation, *best.taskProjection, projectedValidationRows);
    const TrainingSet *validation = projectedValidation ? &*projectedValidation : givenValidation;
    if (!start) {
        if (options.taskNormalization && anyTraining) {
            // Statistics of the training trajectories only, as below; a task met later gets its
            // own from its unlabeled rollouts (OnlineMonitor::observeUnlabeled).
            best.taskNormalizer = fitTaskNormalizer(train, *options.taskNormalization);
        } else if (options.standardize) {
            // Statistics of the training trajectories only: the stacked matrix may also hold
            // evaluation trajectories, whose statistics must not leak into the model.
            std::vector<int> rowsOfTraining;
            for (int i = 0; i < train.trajectories(); ++i)
                if (train.labeled[size_t(i)])
                    for (int r = train.offsets[size_t(i)]; r < train.offsets[size_t(i) + 1]; ++r)
                        rowsOfTraining.push_back(r);
            if (!rowsOfTraining.empty()) // no rows, no statistics: leave the features as they are
                best.scaler = fitScaler(*train.features, &rowsOfTraining);
        }
    }

    std::vector<int> trajectories;
    for (int i = 0; i < train.trajectories(); ++i)
        if (train.labeled[size_t(i)] && train.offsets[size_t(i) + 1] > train.offsets[size_t(i)])
            trajectories.push_back(i);
    const bool byRows = config.kind == DetectorKind::Mlp && source != LabelSource::Cumulative;
    std::vector<int> rows, rowOwner;
    for (int i : trajectories)
        for (int r = train.offsets[size_t(i)]; r < train.offsets[size_t(i) + 1]; ++r) {
            rows.push_back(r);
            rowOwner.push_back(i);
        }
    std::vector<int> ownerOfRow(size_t(train.features->rows()), -1);
    for (size_t k = 0; k < rows.size(); ++k)
        ownerOfRow[size_t(rows[k])] = rowOwner[k];

    // SAFE's class weights: each trajectory's loss is weighted by the inverse frequency of its
    // outcome in the training set, 1 / ((n_c + 1) / n), so a split with few failures does not
    // learn to keep every score at zero.
    double failureWeight = 1.0, successWeight = 1.0;
    const bool balanced = source == LabelSource::Cumulative || (options.balanceOutcomes && !byRows);
    if (balanced && !trajectories.empty()) {
        double failures = 0.0;
        for (int i : trajectories)
            failures += train.failed[size_t(i)] ? 1.0 : 0.0;
        const double n = double(trajectories.size());
        failureWeight = n / (failures + 1.0);
        successWeight = n / (n - failures + 1.0);
    }

    AdamOptimizer adam;
    Batch batch;
    Eigen::VectorXf gradient, dLogits, targets, weights;
    double bestValidation = -std::numeric_limits<double>::infinity();
    best.parameters = network->parameters();
    auto length = [&](int i) { return float(train.offsets[size_t(i) + 1] - train.offsets[size_t(i)]); };

    for (int epoch = 1; epoch <= options.epochs && !trajectories.empty(); ++epoch) {
        double epochLoss = 0.0;
        int batches = 0;
        std::vector<std::vector<int>> batchRows;
        std::vector<std::vector<int>> batchSegments;
        if (byRows) {
            std::shuffle(rows.begin(), rows.end(), rng);
            for (size_t b = 0; b < rows.size(); b += size_t(options.batchRows))
                batchRows.emplace_back(rows.begin() + long(b), rows.begin() + long(std::min(rows.size(), b + size_t(options.batchRows))));
        } else {
            std::shuffle(trajectories.begin(), trajectories.end(), rng);
            for (size_t b = 0; b < trajectories.size(); b += size_t(options.batchTrajectories)) {
                std::vector<int> segs(trajectories.begin() + long(b),
                                      trajectories.begin() + long(std::min(trajectories.size(), b + size_t(options.batchTrajectories))));
                std::vector<int> r;
                for (int i : segs)
                    for (int k = train.offsets[size_t(i)]; k < train.offsets[size_t(i) + 1]; ++k)
                        r.push_back(k);
                batchRows.push_back(std::move(r));
                batchSegments.push_back(std::move(segs));
            }
        }
        for (size_t b = 0; b < batchRows.size(); ++b) {
            if (options.cancel && options.cancel->load()) {
                result.cancelled = true;
                return result;
            }
            const std::vector<int> &selected = batchRows[b];
            gather(train, best, selected, batch);
            const Eigen::Index n = Eigen::Index(selected.size());
            targets.resize(n);
            weights.resize(n);
            std::vector<int> segmentFailed;
            batch.offsets = {0};
            if (byRows) {
                double norm = 0.0;
                for (Eigen::Index r = 0; r < n; ++r)
                    norm += 1.0 / length(ownerOfRow[size_t(selected[size_t(r)])]);
                for (Eigen::Index r = 0; r < n; ++r) {
                    const int owner = ownerOfRow[size_t(selected[size_t(r)])];
                    targets[r] = train.targets[selected[size_t(r)]];
                    weights[r] = float(classWeight(targets[r], options) / length(owner) / norm);
                }
                batch.offsets.push_back(int(n));
            } else {
                const float segments = float(batchSegments[b].size());
                Eigen::Index r = 0;
                for (int i : batchSegments[b]) {
                    for (int k = train.offsets[size_t(i)]; k < train.offsets[size_t(i) + 1]; ++k, ++r) {
                        targets[r] = train.targets[k];
                        const float outcome = float(train.failed[size_t(i)] ? failureWeight : successWeight);
                        const float cw = source == LabelSource::Cumulative ? outcome
                                                                           : (balanced ? outcome : 1.0f) * classWeight(targets[r], options);
                        weights[r] = cw / length(i) / segments;
                    }
                    batch.offsets.push_back(int(r));
                    segmentFailed.push_back(train.failed[size_t(i)]);
                }
            }
            const Eigen::VectorXf logits = network->forward(batch, true, &rng);
            double loss = batchLoss(source, logits, targets, weights, batch.offsets, segmentFailed, dLogits);
            network->backward(dLogits, gradient);
            if (options.l2 > 0.0f) {
                loss += 0.5 * options.l2 * double(network->parameters().squaredNorm());
                gradient += options.l2 * network->parameters();
            }
            adam.update(network->parameters(), gradient, options.learningRate);
            epochLoss += loss;
            ++batches;
        }
        TrainingProgress progress;
        progress.epoch = epoch;
        progress.epochs = options.epochs;
        progress.loss = epochLoss / std::max(batches, 1);
        const double auc = validation ? validationAuroc(*network, *validation, best) : std::nan("");
        progress.validation = std::isnan(auc) ? -progress.loss : auc;
        progress.improved = progress.validation > bestValidation;
        if (progress.improved) {
            bestValidation = progress.validation;
            best.parameters = network->parameters();
            result.bestEpoch = epoch;
        }
        result.history.push_back(progress);
        if (callback && !callback(progress)) {
            result.cancelled = true;
            break;
        }
    }
    return result;
}

} // namespace failurespot
