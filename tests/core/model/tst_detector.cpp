#include "detectorloaderror.h"
#include "modelmetatypes.h"

#include "data/dataerror.h"
#include "model/onlinemonitor.h"
#include "model/trainer.h"
#include "model/trainingdata.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <random>

using namespace failurespot;

// Training, the model file and the online monitor on a small synthetic problem whose failure
// signal is a shift of two features after an onset.
class TestDetector : public QObject
{
    Q_OBJECT

private:
    RowMatrixXf m_features;
    TrainingSet m_set;
    QTemporaryDir m_dir;

    void buildProblem()
    {
        std::mt19937 rng(5);
        std::normal_distribution<float> normal;
        const int trajectories = 24, F = 12;
        std::vector<int> lengths;
        for (int i = 0; i < trajectories; ++i)
            lengths.push_back(20 + (i * 7) % 15);
        m_set.offsets = {0};
        for (int T : lengths)
            m_set.offsets.push_back(m_set.offsets.back() + T);
        m_features.resize(m_set.offsets.back(), F);
        m_set.targets = Eigen::VectorXf::Zero(m_features.rows());
        for (int i = 0; i < trajectories; ++i) {
            const bool failed = i % 2;
            const int T = lengths[size_t(i)], onset = T / 2;
            const Eigen::VectorXf y = timestepLabels(T, failed, failed ? onset : -1, -1);
            for (int t = 0; t < T; ++t) {
                const int r = m_set.offsets[size_t(i)] + t;
                for (int f = 0; f < F; ++f)
                    m_features(r, f) = 3.0f + normal(rng) + (f < 2 ? 1.5f * y[t] : 0.0f);
                m_set.targets[r] = y[t];
            }
            m_set.failed.push_back(failed);
            m_set.labeled.push_back(1);
        }
        m_set.features = &m_features;
    }

    static DetectorConfig config(DetectorKind kind)
    {
        DetectorConfig c;
        c.kind = kind;
        c.hiddenLayers = {16};
        c.lstmHidden = 8;
        return c;
    }

private Q_SLOTS:
    void initTestCase() { buildProblem(); }

    void learnsAndIsDeterministic_data()
    {
        QTest::addColumn<DetectorKind>("kind");
        QTest::newRow("mlp") << DetectorKind::Mlp;
        QTest::newRow("lstm") << DetectorKind::Lstm;
    }
    void learnsAndIsDeterministic()
    {
        QFETCH(DetectorKind, kind);
        TrainingOptions options;
        options.epochs = 25;
        options.batchRows = 64;
        options.batchTrajectories = 4;
        options.learningRate = 1e-2f;
        options.seed = 9;
        const TrainingResult a = trainDetector(config(kind), LabelSource::Timestamp, m_set, &m_set, options);
        const TrainingResult b = trainDetector(config(kind), LabelSource::Timestamp, m_set, &m_set, options);
        QCOMPARE(a.detector.parameters, b.detector.parameters);
        QVERIFY2(a.history.back().validation > 0.9, qPrintable(QString::number(a.history.back().validation)));
        QVERIFY(a.history.back().loss < a.history.front().loss);
        options.seed = 10;
        const TrainingResult c = trainDetector(config(kind), LabelSource::Timestamp, m_set, &m_set, options);
        QVERIFY(c.detector.parameters != a.detector.parameters);
    }

    void saveLoadReproducesScoresBitForBit_data() { learnsAndIsDeterministic_data(); }
    void saveLoadReproducesScoresBitForBit()
    {
        QFETCH(DetectorKind, kind);
        TrainingOptions options;
        options.epochs = 3;
        TrainingResult r = trainDetector(config(kind), LabelSource::Weak, m_set, nullptr, options);
        r.detector.weak.sLow = 0.25;
        r.detector.weak.sHigh = 2.5;
        const QString path = m_dir.filePath(QStringLiteral("m.fsmodel"));
        r.detector.save(path);
        const Detector loaded = Detector::load(path);
        QCOMPARE(loaded.parameters, r.detector.parameters);
        QCOMPARE(loaded.scaler.mean, r.detector.scaler.mean);
        QCOMPARE(loaded.weak.sHigh, 2.5);
        const auto rows = m_features.topRows(20);
        const Eigen::VectorXf p = r.detector.score(rows);
        const Eigen::VectorXf q = loaded.score(rows);
        QCOMPARE(q, p);
    }

    void badModelFiles()
    {
        TrainingOptions options;
        options.epochs = 1;
        const TrainingResult r = trainDetector(config(DetectorKind::Mlp), LabelSource::Weak, m_set, nullptr, options);
        const QString path = m_dir.filePath(QStringLiteral("c.fsmodel"));
        r.detector.save(path);
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadWrite));
        QByteArray bytes = f.readAll();
        bytes[bytes.size() - 10] = char(bytes[bytes.size() - 10] ^ 0x55);
        f.seek(0);
        f.write(bytes);
        f.close();
        const QString corrupt = detectorLoadError(path);
        QVERIFY2(!corrupt.isEmpty(), "a corrupt file must not load");
        QVERIFY(corrupt.contains(QStringLiteral("corrupt")));
        QVERIFY(corrupt.contains(path));
        const QString foreign = m_dir.filePath(QStringLiteral("foreign.fsmodel"));
        QFile g(foreign);
        QVERIFY(g.open(QIODevice::WriteOnly));
        g.write("PK\x03\x04 this is a zip file");
        g.close();
        const QString refused = detectorLoadError(foreign);
        QVERIFY2(!refused.isEmpty(), "a foreign file must not load");
        QVERIFY(refused.contains(QStringLiteral("not a FailureSpot model")));
    }

    void monitorMatchesBatchScoring_data()
    {
        QTest::addColumn<DetectorKind>("kind");
        QTest::addColumn<LabelSource>("source");
        QTest::newRow("mlp") << DetectorKind::Mlp << LabelSource::Timestamp;
        QTest::newRow("lstm") << DetectorKind::Lstm << LabelSource::Timestamp;
        QTest::newRow("mlp cumulative (SAFE-MLP)") << DetectorKind::Mlp << LabelSource::Cumulative;
    }
    void monitorMatchesBatchScoring()
    {
        QFETCH(DetectorKind, kind);
        QFETCH(LabelSource, source);
        TrainingOptions options;
        options.epochs = 3;
        const TrainingResult r = trainDetector(config(kind), source, m_set, nullptr, options);
        OnlineMonitor monitor(r.detector);
        for (int i = 0; i < 3; ++i) {
            const auto rows = m_features.middleRows(m_set.offsets[size_t(i)], m_set.offsets[size_t(i) + 1] - m_set.offsets[size_t(i)]);
            const Eigen::VectorXf batch = r.detector.score(rows);
            const Eigen::VectorXf p = r.detector.probabilities(rows);
            monitor.reset();
            for (Eigen::Index t = 0; t < rows.rows(); ++t) {
                QVERIFY(std::abs(monitor.step(rows.row(t)) - batch[t]) < 1e-6f * std::max(1.0f, batch[t]));
                QVERIFY(std::abs(monitor.lastProbability() - p[t]) < 1e-6f);
            }
        }
    }

    void cumulativeDetectorsScoreTheRunningSum()
    {
        // SAFE-MLP's score is s_t = sum_{tau<=t} p_tau: what its loss trains and its band calibrates.
        TrainingOptions options;
        options.epochs = 2;
        const Detector d = trainDetector(config(DetectorKind::Mlp), LabelSource::Cumulative, m_set, nullptr, options).detector;
        QVERIFY(d.scoresCumulatively());
        const auto rows = m_features.middleRows(m_set.offsets[1], m_set.offsets[2] - m_set.offsets[1]);
        const Eigen::VectorXf p = d.probabilities(rows), s = d.score(rows);
        double sum = 0.0;
        for (Eigen::Index t = 0; t < p.size(); ++t) {
            sum += p[t];
            QVERIFY(std::abs(s[t] - sum) < 1e-5);
        }
        QCOMPARE(d.scoreFromProbabilities(p), s); // the one-pass form callers use for both
        const Detector bce = trainDetector(config(DetectorKind::Mlp), LabelSource::Trajectory, m_set, nullptr, options).detector;
        QVERIFY(!bce.scoresCumulatively());
        QCOMPARE(bce.score(rows), bce.probabilities(rows));
    }

    void cancellingKeepsTheBestWeights()
    {
        TrainingOptions options;
        options.epochs = 50;
        options.learningRate = 1e-2f;
        int calls = 0;
        const TrainingResult r = trainDetector(config(DetectorKind::Mlp), LabelSource::Timestamp, m_set, &m_set, options,
                                               [&](const TrainingProgress &) { return ++calls < 4; });
        QVERIFY(r.cancelled);
        QCOMPARE(int(r.history.size()), 4);
        QVERIFY(r.bestEpoch >= 1 && r.bestEpoch <= 4);
        double best = -1.0;
        for (const auto &p : r.history)
            best = std::max(best, p.validation);
        QCOMPARE(r.history[size_t(r.bestEpoch - 1)].validation, best);

        std::atomic<bool> stop{true};
        options.cancel = &stop;
        const TrainingResult s = trainDetector(config(DetectorKind::Mlp), LabelSource::Timestamp, m_set, &m_set, options);
        QVERIFY(s.cancelled);
        QVERIFY(s.history.empty());
    }

    void fineTuningKeepsNormalisation()
    {
        TrainingOptions options;
        options.epochs = 2;
        TrainingResult pre = trainDetector(config(DetectorKind::Mlp), LabelSource::Weak, m_set, nullptr, options);
        pre.detector.weak.sLow = 0.5;
        TrainingSet partial = m_set;
        std::fill(partial.labeled.begin(), partial.labeled.end(), 0);
        partial.labeled[1] = partial.labeled[3] = 1; // only two trajectories carry labels
        const TrainingResult tuned = trainDetector(config(DetectorKind::Lstm), LabelSource::Timestamp, partial, nullptr, options, {}, &pre.detector);
        QCOMPARE(tuned.detector.config.kind, DetectorKind::Mlp); // the start model's architecture
        QCOMPARE(tuned.detector.scaler.mean, pre.detector.scaler.mean);
        QCOMPARE(tuned.detector.weak.sLow, 0.5);
        QVERIFY(tuned.detector.parameters != pre.detector.parameters);
    }

    void cumulativeLossRaisesFailureScores()
    {
        TrainingOptions options;
        options.epochs = 20;
        options.learningRate = 1e-2f;
        const TrainingResult r = trainDetector(config(DetectorKind::Mlp), LabelSource::Cumulative, m_set, nullptr, options);
        // Late timesteps of failures (after the shift) must score higher than successes'.
        const Eigen::VectorXf fail = r.detector.score(m_features.middleRows(m_set.offsets[1], m_set.offsets[2] - m_set.offsets[1]));
        const Eigen::VectorXf ok = r.detector.score(m_features.middleRows(m_set.offsets[0], m_set.offsets[1] - m_set.offsets[0]));
        QVERIFY(fail.tail(5).mean() > ok.tail(5).mean());
    }
};

QTEST_GUILESS_MAIN(TestDetector)
#include "tst_detector.moc"
