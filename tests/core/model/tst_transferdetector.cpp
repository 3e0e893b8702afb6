#include "detectorloaderror.h"

#include "data/dataerror.h"
#include "model/onlinemonitor.h"
#include "model/trainer.h"
#include "model/trainingdata.h"
#include "model/trajectorymethod.h"

#include <QCryptographicHash>
#include <QDataStream>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cstring>
#include <functional>
#include <random>

using namespace failurespot;

// A detector trained with per-task statistics (TaskNorm-SAFE-MLP): the model file with and
// without that state, a damaged state refused, and a new task's statistics updated from its
// unlabeled rollouts through the monitor. And one trained by the recommended transfer method,
// TaskProject-MLP: its projection in the model file (version 3), applied alike to every task.
class TestTransferDetector : public QObject
{
    Q_OBJECT

private:
    RowMatrixXf m_features;
    TrainingSet m_set;
    Detector m_detector; // trained once on tasks "0" and "1"
    Detector m_projected; // the recommended method on the same rollouts
    QTemporaryDir m_dir;

    static constexpr int kF = 10;
    static constexpr float kTaskOneOffset = 4.0f; // task "1" sits elsewhere in feature space

    // Rows of trajectory i (T x F), in the stacked matrix.
    auto rowsOf(int i) const { return m_features.middleRows(m_set.offsets[size_t(i)], m_set.offsets[size_t(i) + 1] - m_set.offsets[size_t(i)]); }

    // Two tasks whose rows differ by a constant offset and a scale; a failure shifts the first
    // two features after its onset in both.
    void buildProblem()
    {
        std::mt19937 rng(17);
        std::normal_distribution<float> normal;
        const int trajectories = 32;
        m_set.offsets = {0};
        for (int i = 0; i < trajectories; ++i)
            m_set.offsets.push_back(m_set.offsets.back() + 18 + (i * 5) % 9);
        m_features.resize(m_set.offsets.back(), kF);
        m_set.targets = Eigen::VectorXf::Zero(m_features.rows());
        for (int i = 0; i < trajectories; ++i) {
            const bool failed = i % 3 == 0;
            const int task = (i / 2) % 2, T = m_set.offsets[size_t(i) + 1] - m_set.offsets[size_t(i)];
            for (int t = 0; t < T; ++t)
                for (int f = 0; f < kF; ++f) {
                    const float shift = failed && t >= T / 2 && f < 2 ? 1.5f : 0.0f;
                    m_features(m_set.offsets[size_t(i)] + t, f) =
                        (normal(rng) + shift) * (task ? 2.0f : 1.0f) + (task ? kTaskOneOffset : 0.0f);
                }
            m_set.targets.segment(m_set.offsets[size_t(i)], T).setConstant(float(failed));
            m_set.failed.push_back(failed);
            m_set.labeled.push_back(1);
            m_set.tasks.push_back(taskKey(task));
        }
        m_set.features = &m_features;
    }

    // The file's header (version) and payload, for tests that damage one of them. The payload
    // is checksummed, so `edit` changes it and the checksum is recomputed: what is refused is
    // the content, not a checksum mismatch.
    static void rewrite(const QString &path, quint32 version, const std::function<void(QByteArray &)> &edit)
    {
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QDataStream in(&file);
        char magic[8];
        QCOMPARE(in.readRawData(magic, 8), 8);
        quint32 oldVersion = 0;
        QByteArray digest, payload;
        in >> oldVersion >> digest >> payload;
        file.close();
        if (edit)
            edit(payload);
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        QDataStream out(&file);
        out.writeRawData(magic, 8);
        out << version << QCryptographicHash::hash(payload, QCryptographicHash::Sha256) << payload;
    }

    static quint32 versionOf(const QString &path)
    {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly))
            return 0;
        QDataStream in(&file);
        char magic[8];
        in.readRawData(magic, 8);
        quint32 version = 0;
        in >> version;
        return version;
    }

    Detector trainBy(const QString &name) const
    {
        const TrajectoryMethod method = *findTrajectoryMethod(name);
        DetectorConfig config;
        config.hiddenLayers = {16};
        TrainingOptions options;
        options.epochs = 20;
        options.batchTrajectories = 8;
        options.learningRate = 1e-2f;
        method.configure(options);
        Detector d = trainDetector(config, method.loss, m_set, nullptr, options).detector;
        d.method = method.name;
        return d;
    }

    // The projection's part of a version 3 payload, from its end: the mean and scale (a count
    // and F floats each), the direction count, the directions (a count and F x r floats).
    static qsizetype projectionOffset(const QByteArray &payload, const QByteArray &part, int directions)
    {
        const qsizetype directionsBytes = 8 + 4 * qsizetype(kF) * directions;
        const qsizetype scaleAt = payload.size() - directionsBytes - 4 - (8 + 4 * kF);
        if (part == "mean")
            return scaleAt - (8 + 4 * kF) + 8;
        if (part == "scale")
            return scaleAt + 8;
        if (part == "count")
            return payload.size() - directionsBytes - 4;
        return payload.size() - directionsBytes + 8; // the first direction's first value
    }

private Q_SLOTS:
    void initTestCase()
    {
        buildProblem();
        m_detector = trainBy(QStringLiteral("TaskNorm-SAFE-MLP"));
        QVERIFY(m_detector.taskNormalizer);
        m_projected = trainBy(recommendedTrajectoryMethod());
    }

    void trainingFitsEachTasksStatistics()
    {
        QVERIFY(m_detector.taskNormalizer);
        QVERIFY(!m_detector.scaler.enabled()); // the per-task statistics replace the pooled z-scoring
        QCOMPARE(int(m_detector.taskNormalizer->tasks().size()), 2);
        // Task "1"'s rows are mapped by its own mean: standardised, its first rows centre near 0.
        RowMatrixXf mapped = rowsOf(2); // trajectory 2 is task "1"
        QCOMPARE(m_set.tasks[2], QStringLiteral("1"));
        m_detector.normalise(mapped, QStringLiteral("1"));
        QVERIFY2(std::abs(mapped.rightCols(kF - 2).mean()) < 0.5, qPrintable(QString::number(mapped.mean())));
        // By the pooled statistics the same rows sit about half the offset away.
        RowMatrixXf pooled = rowsOf(2);
        m_detector.normalise(pooled, QString());
        QVERIFY(pooled.rightCols(kF - 2).mean() > mapped.rightCols(kF - 2).mean() + 0.4);
    }

    void fileRoundTripWithTaskStatistics()
    {
        const QString path = m_dir.filePath(QStringLiteral("transfer.fsdet"));
        m_detector.save(path);
        QCOMPARE(versionOf(path), quint32(2));
        const Detector loaded = Detector::load(path);
        QCOMPARE(loaded.method, QStringLiteral("TaskNorm-SAFE-MLP"));
        QVERIFY(loaded.taskNormalizer);
        QCOMPARE(loaded.taskNormalizer->tasks().size(), m_detector.taskNormalizer->tasks().size());
        QCOMPARE(loaded.taskNormalizer->pooled().count, m_detector.taskNormalizer->pooled().count);
        for (const QString &task : {QStringLiteral("0"), QStringLiteral("1"), QStringLiteral("never seen")})
            QCOMPARE(loaded.score(rowsOf(3), task), m_detector.score(rowsOf(3), task)); // bit for bit
    }

    void fileWithoutTaskStatisticsIsVersionOne()
    {
        // A detector without the state writes the version every earlier build reads.
        Detector plain = m_detector;
        plain.taskNormalizer.reset();
        plain.method.clear();
        plain.scaler = fitScaler(m_features);
        const QString path = m_dir.filePath(QStringLiteral("plain.fsdet"));
        plain.save(path);
        QCOMPARE(versionOf(path), quint32(1));
        const Detector loaded = Detector::load(path);
        QVERIFY(!loaded.taskNormalizer);
        QVERIFY(loaded.method.isEmpty());
        QCOMPARE(loaded.score(rowsOf(0)), plain.score(rowsOf(0)));
    }

    void unknownVersionIsRefused()
    {
        const QString path = m_dir.filePath(QStringLiteral("future.fsdet"));
        m_detector.save(path);
        rewrite(path, 4, {});
        const QString error = detectorLoadError(path);
        QVERIFY2(error.contains(QStringLiteral("version 4 is not supported")) && error.contains(path), qPrintable(error));
    }

    void damagedStateIsRefusedNamingTheField_data()
    {
        QTest::addColumn<QByteArray>("field");      // where in the state's JSON
        QTest::addColumn<QByteArray>("replacement"); // what replaces the first number there
        QTest::addColumn<QString>("expected");
        QTest::newRow("NaN mean (written as null)") << QByteArray("\"mean\":[") << QByteArray("null") << QStringLiteral("'mean'[0] is not a number");
        // Qt's JSON reader refuses a number that overflows a double before the statistics are read.
        QTest::newRow("overflowing mean") << QByteArray("\"mean\":[") << QByteArray("1e999") << QStringLiteral("illegal number");
        QTest::newRow("negative m2") << QByteArray("\"m2\":[") << QByteArray("-5") << QStringLiteral("m2 holds a negative or non-finite value");
        QTest::newRow("wrong width") << QByteArray("\"width\":") << QByteArray("7") << QStringLiteral("task_normalizer");
    }
    void damagedStateIsRefusedNamingTheField()
    {
        QFETCH(QByteArray, field);
        QFETCH(QByteArray, replacement);
        QFETCH(QString, expected);
        const QString path = m_dir.filePath(QStringLiteral("damaged.fsdet"));
        m_detector.save(path);
        rewrite(path, 2, [&](QByteArray &payload) {
            // The state's JSON is the payload's last part: replace the first number after `field`
            // by text of the same length (JSON allows the padding spaces), so the framing holds.
            const qsizetype at = payload.lastIndexOf(field);
            QVERIFY(at > 0);
            const qsizetype start = at + field.size();
            qsizetype end = start;
            while (end < payload.size() && payload[end] != ',' && payload[end] != ']' && payload[end] != '}')
                ++end;
            QVERIFY2(end - start >= replacement.size(), payload.mid(start, end - start).constData());
            payload.replace(start, end - start, replacement + QByteArray(end - start - replacement.size(), ' '));
        });
        const QString error = detectorLoadError(path);
        QVERIFY2(error.contains(expected) && error.contains(QStringLiteral("task_normalizer")) && error.contains(path), qPrintable(error));
    }

    void unlabeledRolloutsOfANewTaskUpdateItsScores()
    {
        // A new task "7": task "0"'s very trajectories moved by a constant. Before any of its
        // rollouts is observed it is scored by the pooled statistics; once the same rollouts
        // task "0" was fitted on are observed (no labels), its statistics are task "0"'s moved
        // by the same constant, so it scores as task "0" does.
        const QString fresh = QStringLiteral("7");
        const Eigen::RowVectorXf move = Eigen::RowVectorXf::Constant(kF, 9.0f);
        std::vector<int> taskZero;
        for (int i = 0; i < m_set.trajectories(); ++i)
            if (m_set.tasks[size_t(i)] == QLatin1String("0"))
                taskZero.push_back(i);
        const int probe = taskZero.front(); // a failure (index 0)
        QVERIFY(m_set.failed[size_t(probe)]);
        const RowMatrixXf moved = rowsOf(probe).rowwise() + move;
        const Eigen::VectorXf asTaskZero = m_detector.score(rowsOf(probe), QStringLiteral("0"));

        OnlineMonitor monitor(m_detector, fresh);
        auto streamed = [&] {
            monitor.reset(fresh);
            Eigen::VectorXf s(moved.rows());
            for (Eigen::Index t = 0; t < moved.rows(); ++t)
                s[t] = monitor.step(moved.row(t));
            return s;
        };
        const Eigen::VectorXf before = streamed();
        QVERIFY2((before - asTaskZero).cwiseAbs().maxCoeff() > 0.05f * std::max(1.0f, asTaskZero.cwiseAbs().maxCoeff()),
                 "the pooled statistics must not already place the moved task where task 0 is");
        for (int i : taskZero)
            monitor.observeUnlabeled(fresh, RowMatrixXf(rowsOf(i).rowwise() + move));
        QVERIFY(monitor.detector().taskNormalizer->hasTask(fresh));
        const Eigen::VectorXf after = streamed();
        for (Eigen::Index t = 0; t < after.size(); ++t)
            QVERIFY2(std::abs(after[t] - asTaskZero[t]) < 1e-3f * std::max(1.0f, std::abs(asTaskZero[t])),
                     qPrintable(QStringLiteral("t=%1: %2 vs %3").arg(t).arg(after[t]).arg(asTaskZero[t])));
        // The update is the monitor's own: the detector it was made from still uses the pooled ones.
        QVERIFY(!m_detector.taskNormalizer->hasTask(fresh));
        // And it travels: the monitor's detector saved and loaded scores the new task the same way.
        const QString path = m_dir.filePath(QStringLiteral("updated.fsdet"));
        monitor.detector().save(path);
        const Eigen::VectorXf reloaded = Detector::load(path).score(moved, fresh);
        QVERIFY((reloaded - after).cwiseAbs().maxCoeff() < 1e-5f * std::max(1.0f, after.cwiseAbs().maxCoeff()));
    }

    void monitorMatchesBatchScoringPerTask()
    {
        for (int i : {0, 2}) {
            const QString task = m_set.tasks[size_t(i)];
            const Eigen::VectorXf batch = m_detector.score(rowsOf(i), task);
            OnlineMonitor monitor(m_detector, task);
            for (Eigen::Index t = 0; t < batch.size(); ++t)
                QVERIFY(std::abs(monitor.step(rowsOf(i).row(t)) - batch[t]) < 1e-5f * std::max(1.0f, batch[t]));
        }
    }

    void observingWithoutTaskStatisticsIsRefused()
    {
        Detector plain = m_detector;
        plain.taskNormalizer.reset();
        plain.scaler = fitScaler(m_features);
        OnlineMonitor monitor(plain);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, monitor.observeUnlabeled(QStringLiteral("0"), rowsOf(0)));
        OnlineMonitor normalised(m_detector);
        RowMatrixXf bad = rowsOf(0);
        bad(1, 3) = std::numeric_limits<float>::quiet_NaN();
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, normalised.observeUnlabeled(QStringLiteral("0"), bad));
    }

    void theRecommendedMethodProjectsOutTheTaskDirections()
    {
        QCOMPARE(m_projected.method, QStringLiteral("TaskProject-MLP"));
        QVERIFY(m_projected.taskProjection);
        QVERIFY(!m_projected.taskNormalizer);
        const TaskProjection &p = *m_projected.taskProjection;
        QCOMPARE(p.width(), kF);
        QVERIFY(p.removedDirections() >= 1 && p.removedDirections() <= kF / 4);
        // Task "1" sits kTaskOneOffset away in every feature: after the projection the two
        // tasks' mean rows are far closer than after the z-scoring alone.
        const TaskProjection zscoreOnly(p.mean(), p.scale(), Eigen::MatrixXf());
        auto taskGap = [&](const TaskProjection &mapping) {
            Eigen::RowVectorXd sum[2] = {Eigen::RowVectorXd::Zero(kF), Eigen::RowVectorXd::Zero(kF)};
            double count[2] = {0, 0};
            for (int i = 0; i < m_set.trajectories(); ++i) {
                RowMatrixXf rows = rowsOf(i);
                mapping.applyTo(rows);
                const int task = m_set.tasks[size_t(i)] == QLatin1String("1");
                sum[task] += rows.cast<double>().colwise().sum();
                count[task] += double(rows.rows());
            }
            return (sum[1] / count[1] - sum[0] / count[0]).norm();
        };
        QVERIFY2(taskGap(p) < 0.2 * taskGap(zscoreOnly), qPrintable(QStringLiteral("%1 vs %2").arg(taskGap(p)).arg(taskGap(zscoreOnly))));
        // Its scores need no task: every key maps alike.
        QCOMPARE(m_projected.score(rowsOf(3), QStringLiteral("1")), m_projected.score(rowsOf(3), QString()));
        QCOMPARE(m_projected.score(rowsOf(3), QStringLiteral("never seen")), m_projected.score(rowsOf(3), QString()));
    }

    void projectionRoundTripsThroughTheFile()
    {
        const QString path = m_dir.filePath(QStringLiteral("projected.fsdet"));
        m_projected.save(path);
        QCOMPARE(versionOf(path), quint32(3));
        const Detector loaded = Detector::load(path);
        QCOMPARE(loaded.method, m_projected.method);
        QVERIFY(loaded.taskProjection);
        QCOMPARE(loaded.taskProjection->mean(), m_projected.taskProjection->mean());
        QCOMPARE(loaded.taskProjection->scale(), m_projected.taskProjection->scale());
        QCOMPARE(loaded.taskProjection->directions(), m_projected.taskProjection->directions());
        QCOMPARE(loaded.scaler.mean, m_projected.scaler.mean);
        for (int i : {0, 3})
            QCOMPARE(loaded.score(rowsOf(i)), m_projected.score(rowsOf(i))); // bit for bit
        // A file without the projection's part is refused, not scored unprojected.
        const QString truncated = m_dir.filePath(QStringLiteral("projected-cut.fsdet"));
        m_projected.save(truncated);
        rewrite(truncated, 3, [](QByteArray &payload) { payload.chop(8); });
        QVERIFY2(detectorLoadError(truncated).contains(QStringLiteral("task_projection")), qPrintable(detectorLoadError(truncated)));
    }

    void projectedMonitorMatchesBatchScoringAndHasNoTaskStatistics()
    {
        const Eigen::VectorXf batch = m_projected.score(rowsOf(2), QStringLiteral("1"));
        OnlineMonitor monitor(m_projected, QStringLiteral("5"));
        for (Eigen::Index t = 0; t < batch.size(); ++t)
            QVERIFY(std::abs(monitor.step(rowsOf(2).row(t)) - batch[t]) < 1e-5f * std::max(1.0f, batch[t]));
        try {
            monitor.observeUnlabeled(QStringLiteral("5"), rowsOf(2));
            QFAIL("a projected detector has no task statistics to update");
        } catch (const std::invalid_argument &e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("needs nothing of a new task")), e.what());
        }
    }

    void damagedProjectionIsRefusedNamingTheField_data()
    {
        QTest::addColumn<QByteArray>("part");
        QTest::addColumn<QByteArray>("value"); // 4 bytes: a float as written raw (native order), the count big-endian
        QTest::addColumn<QString>("expected");
        const float nan = std::numeric_limits<float>::quiet_NaN(), negative = -1.0f;
        auto bytes = [](float v) {
            char raw[4];
            std::memcpy(raw, &v, 4);
            return QByteArray(raw, 4);
        };
        QTest::newRow("NaN mean") << QByteArray("mean") << bytes(nan) << QStringLiteral("task_projection.mean");
        QTest::newRow("negative scale") << QByteArray("scale") << bytes(negative) << QStringLiteral("task_projection.scale[0] is not a positive number");
        QTest::newRow("NaN direction") << QByteArray("directions") << bytes(nan) << QStringLiteral("task_projection.directions holds a non-finite value");
        QTest::newRow("count beyond F") << QByteArray("count") << QByteArray("\0\0\0\x7f", 4) << QStringLiteral("task_projection.directions holds");
    }
    void damagedProjectionIsRefusedNamingTheField()
    {
        QFETCH(QByteArray, part);
        QFETCH(QByteArray, value);
        QFETCH(QString, expected);
        const QString path = m_dir.filePath(QStringLiteral("projected-damaged.fsdet"));
        m_projected.save(path);
        const int directions = m_projected.taskProjection->removedDirections();
        rewrite(path, 3, [&](QByteArray &payload) { payload.replace(projectionOffset(payload, part, directions), 4, value); });
        const QString error = detectorLoadError(path);
        QVERIFY2(error.contains(expected) && error.contains(path), qPrintable(error));
    }

    void fineTuningKeepsTheTaskStatisticsAndMethod()
    {
        TrainingOptions options;
        options.epochs = 2;
        const TrainingResult tuned = trainDetector(m_detector.config, LabelSource::Timestamp, m_set, nullptr, options, {}, &m_detector);
        QVERIFY(tuned.detector.taskNormalizer);
        QCOMPARE(tuned.detector.method, m_detector.method);
        QCOMPARE(tuned.detector.taskNormalizer->pooled().mean, m_detector.taskNormalizer->pooled().mean);
        // And the projection: fine-tuning trains on the rows it projects, as it scores them.
        const TrainingResult projected = trainDetector(m_projected.config, LabelSource::Timestamp, m_set, nullptr, options, {}, &m_projected);
        QVERIFY(projected.detector.taskProjection);
        QCOMPARE(projected.detector.taskProjection->directions(), m_projected.taskProjection->directions());
        QCOMPARE(projected.detector.scaler.mean, m_projected.scaler.mean);
    }
};

QTEST_GUILESS_MAIN(TestTransferDetector)
#include "tst_transferdetector.moc"
