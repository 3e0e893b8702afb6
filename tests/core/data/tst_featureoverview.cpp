#include "data/featureoverview.h"
#include "data/rolloutdataset.h"
#include "testfiles.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <set>

using namespace failurespot;

namespace {

// Trajectory i, timestamp t: features whose first coordinate encodes (i, t), so a sampled row
// says where it came from.
std::vector<RowMatrixXf> labelledFeatures(const std::vector<int> &lengths, int width = 3)
{
    std::vector<RowMatrixXf> features;
    for (size_t i = 0; i < lengths.size(); ++i) {
        RowMatrixXf f = RowMatrixXf::Zero(lengths[i], width);
        for (int t = 0; t < lengths[i]; ++t)
            f(t, 0) = float(1000 * int(i) + t);
        features.push_back(f);
    }
    return features;
}

// Two-dimensional features along x = (1, 1) / sqrt 2 mostly: trajectory 0 sits at -a, 1 at +a,
// 2 moves from -a to +a over its length, with a little spread along y = (1, -1) / sqrt 2.
FeatureInputs twoClusters()
{
    FeatureInputs in;
    in.signalNames = {QStringLiteral("chunk_mse"), QStringLiteral("action_norm")};
    const int lengths[] = {20, 20, 21};
    for (int i = 0; i < 3; ++i) {
        RowMatrixXf f(lengths[i], 2);
        Eigen::VectorXf mse(lengths[i]);
        for (int t = 0; t < lengths[i]; ++t) {
            const float along = i == 0 ? -4.0f : i == 1 ? 4.0f : -4.0f + 8.0f * float(t) / float(lengths[i] - 1);
            const float across = 0.3f * std::sin(float(t) + float(i));
            f(t, 0) = (along + across) / std::sqrt(2.0f);
            f(t, 1) = (along - across) / std::sqrt(2.0f);
            mse(t) = float(i * 10 + t);
        }
        in.features.push_back(f);
        in.signals.push_back({{QStringLiteral("chunk_mse"), mse}}); // action_norm missing everywhere
        in.problems.emplace_back();
    }
    // A fourth trajectory could not be read: it keeps its problem and no track.
    in.features.emplace_back();
    in.signals.emplace_back();
    in.problems.push_back(QStringLiteral("demo_3: vla/features: truncated"));
    return in;
}

} // namespace

// The dataset-wide summary behind the features view: one PCA per dataset, every trajectory
// and signal in the dataset's units.
class TestFeatureOverview : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void sampleSpreadsOverEveryTrajectory()
    {
        int contributed = 0;
        const RowMatrixXf sample = sampleFeatureRows(labelledFeatures({10, 20, 70}), 50, &contributed);
        QCOMPARE(contributed, 3);
        QCOMPARE(sample.rows(), 50);
        std::map<int, std::vector<int>> byTrajectory;
        for (Eigen::Index r = 0; r < sample.rows(); ++r)
            byTrajectory[int(sample(r, 0)) / 1000].push_back(int(sample(r, 0)) % 1000);
        // In proportion to length, at the middle of equal stretches: start, middle and end alike.
        QCOMPARE(byTrajectory[0], (std::vector<int>{1, 3, 5, 7, 9}));
        QCOMPARE(byTrajectory[1].size(), size_t(10));
        QCOMPARE(byTrajectory[2].size(), size_t(35));
        QCOMPARE(byTrajectory[2].front(), 1);
        QCOMPARE(byTrajectory[2].back(), 69);
    }

    void smallDatasetsAreSampledWhole()
    {
        const RowMatrixXf sample = sampleFeatureRows(labelledFeatures({4, 0, 3}), 2000);
        QCOMPARE(sample.rows(), 7);
        std::set<float> seen(sample.col(0).begin(), sample.col(0).end());
        QCOMPARE(seen.size(), size_t(7));
        // A short trajectory among long ones still gives at least one row.
        int contributed = 0;
        QCOMPARE(sampleFeatureRows(labelledFeatures({1, 1000}), 100, &contributed).rows(), 101);
        QCOMPARE(contributed, 2);
    }

    void everyTrajectoryIsOnTheDatasetsAxes()
    {
        const FeatureOverview o = summarizeFeatures(twoClusters(), {8, 2000});
        QCOMPARE(o.components.count(), 2); // two features: two components at most
        QCOMPARE(o.sampledTrajectories, 3);
        QCOMPARE(o.tracks.size(), size_t(4));
        // PC1 is the x direction; its sign is fixed (largest coordinate positive), so "+a" is
        // positive in every trajectory: the axes are the dataset's, not the trajectory's.
        const Eigen::Vector2f pc1 = o.components.components.row(0).transpose();
        QVERIFY2(std::abs(std::abs(pc1(0)) - std::sqrt(0.5f)) < 1e-2f && pc1(0) * pc1(1) > 0.0f, qPrintable(QStringLiteral("%1 %2").arg(pc1(0)).arg(pc1(1))));
        QVERIFY(o.components.explained(0) > 0.95);
        const FeatureTrack &low = o.tracks[0], &high = o.tracks[1], &moving = o.tracks[2];
        QCOMPARE(low.length(), 20);
        QCOMPARE(moving.length(), 21);
        QCOMPARE(low.components.cols(), 2);
        QVERIFY(low.components.col(0).maxCoeff() < -0.5f);
        QVERIFY(high.components.col(0).minCoeff() > 0.5f);
        QVERIFY(std::abs(moving.components(10, 0)) < 0.2f);
        QVERIFY(moving.components(0, 0) < -0.5f && moving.components(20, 0) > 0.5f);
        // Same point, same score, whichever trajectory it is in.
        QVERIFY(std::abs(moving.components(0, 0) - low.components(0, 0)) < 0.2f);
        QVERIFY(o.tracks[3].problem.contains(QStringLiteral("truncated")));
        QCOMPARE(o.tracks[3].length(), 0);
        QVERIFY(o.lineLimit >= 1.0 && o.lineLimit <= 3.0);
        QCOMPARE(std::fmod(o.lineLimit * 2.0, 1.0), 0.0);
    }

    void signalsAreStandardizedOverTheDataset()
    {
        const FeatureOverview o = summarizeFeatures(twoClusters());
        QCOMPARE(o.signalNames, (QStringList{QStringLiteral("chunk_mse"), QStringLiteral("action_norm")}));
        QCOMPARE(o.signalScales.size(), size_t(2));
        // chunk_mse = 10 i + t over 61 timestamps.
        double sum = 0.0, squares = 0.0;
        int n = 0;
        for (int i = 0; i < 3; ++i)
            for (int t = 0; t < o.tracks[size_t(i)].length(); ++t) {
                sum += 10 * i + t;
                ++n;
            }
        const double mean = sum / n;
        for (int i = 0; i < 3; ++i)
            for (int t = 0; t < o.tracks[size_t(i)].length(); ++t)
                squares += (10 * i + t - mean) * (10 * i + t - mean);
        const double sd = std::sqrt(squares / (n - 1));
        QVERIFY(std::abs(o.signalScales[0].mean - mean) < 1e-9);
        QVERIFY(std::abs(o.signalScales[0].sd - sd) < 1e-9);
        const FeatureTrack &moving = o.tracks[2];
        QCOMPARE(moving.signals[0](5), 25.0f); // raw values kept for the readout
        QVERIFY(std::abs(moving.signalScores[0](5) - float((25.0 - mean) / sd)) < 1e-5f);
        QVERIFY(moving.signals[1].size() == 0 && moving.signalScores[1].size() == 0);
        QCOMPARE(o.signalScales[1].sd, 0.0);
    }

    void mixedUnitsAreStandardizedWhenAsked()
    {
        // A position in millimetres beside an angle in radians, unrelated: unscaled, the
        // millimetres are the first component and the angle is lost in rounding; standardized,
        // each is a component of about half the variance.
        FeatureInputs in;
        for (int i = 0; i < 3; ++i) {
            RowMatrixXf f(40, 2);
            for (int t = 0; t < 40; ++t) {
                f(t, 0) = 1000.0f * std::sin(0.7f * float(t) + float(i));
                f(t, 1) = std::cos(1.3f * float(t) + 2.0f * float(i));
            }
            in.features.push_back(f);
            in.signals.emplace_back();
            in.problems.emplace_back();
        }
        const FeatureOverview raw = summarizeFeatures(in, {2, 2000, false});
        QVERIFY(!raw.standardizedColumns);
        QVERIFY(raw.components.explained(0) > 0.999);
        QVERIFY(std::abs(raw.components.components(0, 0)) > 0.999f);
        const FeatureOverview scaled = summarizeFeatures(in, {2, 2000, true});
        QVERIFY(scaled.standardizedColumns);
        QCOMPARE(scaled.components.count(), 2);
        QVERIFY2(scaled.components.explained(0) < 0.7, qPrintable(QString::number(scaled.components.explained(0))));
        QVERIFY(std::abs(scaled.components.explainedByFirst(2) - 1.0) < 1e-6);
        // The tracks are on the scaled axes too: the angle's swing shows on a component.
        const Eigen::VectorXf angle = scaled.tracks[0].components.col(0).cwiseAbs().cwiseMax(scaled.tracks[0].components.col(1).cwiseAbs());
        QVERIFY(angle.maxCoeff() > 1.0f);
    }

    void readsAWrittenFile()
    {
        QTemporaryDir dir;
        const QString path = testfiles::writeSample(dir.filePath(QStringLiteral("sample.h5")), testfiles::makeSample(12));
        const std::unique_ptr<RolloutDataset> dataset = openRolloutDataset(path);
        long long lastDone = -1, lastTotal = -1;
        const FeatureOverview o = buildFeatureOverview(*dataset, {4, 2000}, [&](long long done, long long total, const QString &) {
            lastDone = done;
            lastTotal = total;
            return true;
        });
        QCOMPARE(lastDone, 3);
        QCOMPARE(lastTotal, 3);
        QCOMPARE(o.components.dimension(), 12);
        QVERIFY(o.components.count() >= 1 && o.components.count() <= 4);
        QCOMPARE(o.signalNames, QStringList{QStringLiteral("chunk_mse")});
        QCOMPARE(int(o.tracks.size()), dataset->size());
        for (int i = 0; i < dataset->size(); ++i) {
            QVERIFY2(o.tracks[size_t(i)].problem.isEmpty(), qPrintable(o.tracks[size_t(i)].problem));
            QCOMPARE(o.tracks[size_t(i)].length(), dataset->trajectory(i).numTimestamps);
            QCOMPARE(int(o.tracks[size_t(i)].signals[0].size()), dataset->trajectory(i).numTimestamps);
        }
    }

    void cancelStopsReading()
    {
        QTemporaryDir dir;
        const QString path = testfiles::writeSample(dir.filePath(QStringLiteral("sample.h5")), testfiles::makeSample());
        const std::unique_ptr<RolloutDataset> dataset = openRolloutDataset(path);
        int calls = 0;
        QVERIFY_THROWS_EXCEPTION(Cancelled, loadFeatureInputs(*dataset, [&](long long, long long, const QString &) { return ++calls < 2; }));
        QCOMPARE(calls, 2);
    }
};

QTEST_GUILESS_MAIN(TestFeatureOverview)
#include "tst_featureoverview.moc"
