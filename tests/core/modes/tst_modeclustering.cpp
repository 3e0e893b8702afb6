#include "modes/modeclustering.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace failurespot;

namespace {

using Partition = std::vector<int>;

ModeFeatures point(const std::vector<std::pair<ModeFeature, double>> &set)
{
    ModeFeatures f;
    f.values.assign(size_t(kModeFeatureCount), 0.0);
    for (const auto &[feature, value] : set)
        f.values[size_t(feature)] = value;
    return f;
}

// Three tight blobs, 5 apart along different features. Only those features carry noise: the
// z-scoring would blow pure-noise features up to unit variance and bury the blobs.
std::vector<ModeFeatures> blobs(unsigned seed, std::vector<int> &truth)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.1);
    const ModeFeature axes[] = {ModeFeature::Repetition, ModeFeature::PathLength, ModeFeature::ConsistencyMean};
    std::vector<ModeFeatures> out;
    truth.clear();
    for (int b = 0; b < 3; ++b) {
        for (int i = 0; i < 25; ++i) {
            ModeFeatures f = point({{axes[b], 5.0}});
            for (const ModeFeature axis : axes)
                f.values[size_t(axis)] += noise(rng);
            out.push_back(f);
            truth.push_back(b);
        }
    }
    return out;
}

Eigen::VectorXd centroid(const std::vector<std::pair<ModeFeature, double>> &set)
{
    const ModeFeatures f = point(set);
    return Eigen::Map<const Eigen::VectorXd>(f.values.data(), kModeFeatureCount);
}

} // namespace

Q_DECLARE_METATYPE(Partition)
Q_DECLARE_METATYPE(Eigen::VectorXd)

class TestModeClustering : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void purity()
    {
        // Cluster 0 holds a, a, b (majority 2), cluster 1 holds b, b, b (3): 5 of 6.
        const std::vector<QString> truth = {QStringLiteral("a"), QStringLiteral("a"), QStringLiteral("b"),
                                            QStringLiteral("b"), QStringLiteral("b"), QStringLiteral("b")};
        QCOMPARE(clusterPurity({0, 0, 0, 1, 1, 1}, truth), 5.0 / 6.0);
        QCOMPARE(clusterPurity({0, 0, 1, 1, 1, 1}, truth), 1.0);
        QCOMPARE(clusterPurity({0, 0, 0, 0, 0, 0}, truth), 4.0 / 6.0);
    }

    void ari_data()
    {
        QTest::addColumn<Partition>("a");
        QTest::addColumn<Partition>("b");
        QTest::addColumn<double>("expected");
        QTest::newRow("identical") << Partition{0, 0, 1, 1, 2, 2} << Partition{0, 0, 1, 1, 2, 2} << 1.0;
        QTest::newRow("relabelled") << Partition{0, 0, 1, 1, 2, 2} << Partition{2, 2, 0, 0, 1, 1} << 1.0;
        // cells 2,1 | 0,3: sum C(n_ij,2) = 4; rows 3+3 = 6; cols 1+6 = 7; C(6,2) = 15;
        // expected 6*7/15 = 2.8; max 6.5; (4 - 2.8) / (6.5 - 2.8) = 12/37.
        QTest::newRow("2x2 table") << Partition{0, 0, 0, 1, 1, 1} << Partition{0, 0, 1, 1, 1, 1} << 12.0 / 37.0;
        // scikit-learn's documented example: 4/7.
        QTest::newRow("split one block") << Partition{0, 0, 1, 1} << Partition{0, 0, 1, 2} << 4.0 / 7.0;
        // Crossed halves: index 0, expected 4/6, max 2: -0.5.
        QTest::newRow("crossed") << Partition{0, 0, 1, 1} << Partition{0, 1, 0, 1} << -0.5;
        QTest::newRow("both one block") << Partition{0, 0, 0} << Partition{5, 5, 5} << 1.0;
    }
    void ari()
    {
        QFETCH(Partition, a);
        QFETCH(Partition, b);
        QFETCH(double, expected);
        QVERIFY2(qAbs(adjustedRandIndex(a, b) - expected) < 1e-12, qPrintable(QString::number(adjustedRandIndex(a, b))));
        QVERIFY(qAbs(adjustedRandIndex(b, a) - expected) < 1e-12);
    }

    void ariOfLabels()
    {
        const std::vector<QString> labels = {QStringLiteral("x"), QStringLiteral("x"), QStringLiteral("y"),
                                             QStringLiteral("y")};
        QCOMPARE(adjustedRandIndex({1, 1, 0, 0}, labels), 1.0);
        QVERIFY(qAbs(adjustedRandIndex({0, 1, 0, 1}, labels) + 0.5) < 1e-12);
    }

    void recoversThreeBlobs()
    {
        std::vector<int> truth;
        const std::vector<ModeFeatures> features = blobs(7, truth);
        const ModeClustering c = clusterModes(features, 42);
        QCOMPARE(c.k, 3);
        QCOMPARE(adjustedRandIndex(c.assignment, truth), 1.0);
        QVERIFY2(c.silhouette > 0.8, qPrintable(QString::number(c.silhouette)));
        QVERIFY(c.criterion.contains(QStringLiteral("silhouette")));
        QCOMPARE(c.centroids.rows(), 3);
        QCOMPARE(c.centroids.cols(), kModeFeatureCount);
        QCOMPARE(int(c.names.size()), 3);
        // The repetition blob is named after its dominant statistic.
        const int repeating = c.assignment.front();
        QCOMPARE(c.names[size_t(repeating)], QStringLiteral("repeated-grasp"));
        QVERIFY2(c.descriptions[size_t(repeating)].startsWith(QStringLiteral("high repetition (+")),
                 qPrintable(c.descriptions[size_t(repeating)]));
    }

    void deterministicForSeed()
    {
        // Overlapping blobs, so restarts can disagree and the seed matters.
        std::mt19937 rng(3);
        std::normal_distribution<double> noise(0.0, 1.0);
        std::vector<ModeFeatures> features;
        for (int i = 0; i < 60; ++i) {
            ModeFeatures f = point({});
            for (double &v : f.values)
                v = noise(rng);
            features.push_back(f);
        }
        const ModeClustering a = clusterModes(features, 11), b = clusterModes(features, 11);
        QCOMPARE(a.k, b.k);
        QCOMPARE(a.assignment, b.assignment);
        QCOMPARE(a.silhouette, b.silhouette);
    }

    void tooFewInputsGiveOneCluster()
    {
        const std::vector<ModeFeatures> features = {point({{ModeFeature::PathLength, 1.0}}),
                                                    point({{ModeFeature::PathLength, 3.0}})};
        const ModeClustering c = clusterModes(features, 1);
        QCOMPARE(c.k, 1);
        QCOMPARE(c.assignment, (std::vector<int>{0, 0}));
        QCOMPARE(int(c.names.size()), 1);
        QVERIFY(clusterModes({}, 1).assignment.empty());
    }

    // Failures whose actions say nothing (no chunks: every statistic 0) once left k-means with
    // empty clusters, a NaN silhouette for every k and no assignment at all, and the workbench
    // crashed on the real pi0 statistics. Every input must get a cluster.
    void identicalInputsGiveOneCluster_data()
    {
        QTest::addColumn<int>("count");
        QTest::addColumn<double>("value");
        QTest::newRow("zeros, 4") << 4 << 0.0;
        QTest::newRow("zeros, 40") << 40 << 0.0;
        QTest::newRow("same nonzero, 12") << 12 << 2.5;
    }

    void identicalInputsGiveOneCluster()
    {
        QFETCH(int, count);
        QFETCH(double, value);
        const std::vector<ModeFeatures> features(size_t(count), point({{ModeFeature::PathLength, value},
                                                                       {ModeFeature::Repetition, value}}));
        const ModeClustering c = clusterModes(features, 3);
        QCOMPARE(c.k, 1);
        QCOMPARE(c.assignment, std::vector<int>(size_t(count), 0));
        QCOMPARE(int(c.names.size()), 1);
        QVERIFY(std::isfinite(c.silhouette));
        QCOMPARE(suggestModes(c, std::vector<QString>(size_t(count))).size(), size_t(count));
    }

    // Two distinct points repeated: k = 2 separates them perfectly, nothing is NaN.
    void duplicatedPointsStillCluster()
    {
        std::vector<ModeFeatures> features;
        for (int i = 0; i < 10; ++i)
            features.push_back(point({{ModeFeature::PathLength, i < 5 ? 1.0 : 4.0}}));
        const ModeClustering c = clusterModes(features, 3);
        QCOMPARE(c.k, 2);
        QCOMPARE(int(c.assignment.size()), 10);
        QVERIFY(c.assignment[0] != c.assignment[9]);
        QVERIFY(std::isfinite(c.silhouette));
    }

    void names_data()
    {
        QTest::addColumn<Eigen::VectorXd>("z");
        QTest::addColumn<QString>("expected");
        QTest::newRow("repetition") << centroid({{ModeFeature::Repetition, 1.8}}) << QStringLiteral("repeated-grasp");
        QTest::newRow("gripper toggling") << centroid({{ModeFeature::GripperToggling, 1.2}})
                                          << QStringLiteral("repeated-grasp");
        QTest::newRow("frozen") << centroid({{ModeFeature::PathLength, -1.5}, {ModeFeature::ExecMagnitudeMean, -1.0}})
                                << QStringLiteral("stagnation");
        QTest::newRow("swinging") << centroid({{ModeFeature::PathLength, 2.0}, {ModeFeature::ExecMagnitudeVar, 1.5},
                                               {ModeFeature::Straightness, -0.8}})
                                  << QStringLiteral("swinging");
        QTest::newRow("straight") << centroid({{ModeFeature::Straightness, 1.9}, {ModeFeature::PathLength, -0.7}})
                                  << QStringLiteral("drop");
        QTest::newRow("average") << centroid({{ModeFeature::Repetition, 0.2}}) << QStringLiteral("other");
    }
    void names()
    {
        QFETCH(Eigen::VectorXd, z);
        QFETCH(QString, expected);
        QCOMPARE(clusterModeName(z), expected);
    }

    void describesDominantStatistics()
    {
        const QString d = describeCentroid(
            centroid({{ModeFeature::Repetition, 1.8}, {ModeFeature::GripperToggling, 1.2}, {ModeFeature::PathLength, -0.1}}));
        QCOMPARE(d, QStringLiteral("high repetition (+1.8 sd), high gripper toggling (+1.2 sd)"));
        QCOMPARE(describeCentroid(centroid({})), QStringLiteral("close to the average"));
    }

    void suggestionsFollowTheTaggedMajority()
    {
        ModeClustering c;
        c.k = 3;
        c.assignment = {0, 0, 0, 0, 1, 1, 2, 2};
        c.names = {QStringLiteral("stagnation"), QStringLiteral("swinging"), QStringLiteral("other")};
        const QString drop = QStringLiteral("drop"), grasp = QStringLiteral("repeated-grasp"), none;
        // Cluster 0: two drops beat one grasp; cluster 1: untagged, its name; cluster 2: a tie
        // goes to the alphabetically first tag.
        const std::vector<QString> tags = {drop, grasp, drop, none, none, none, grasp, drop};
        const std::vector<QString> expected = {drop, drop, drop, drop, QStringLiteral("swinging"),
                                               QStringLiteral("swinging"), drop, drop};
        QCOMPARE(suggestModes(c, tags), expected);
    }
};

QTEST_GUILESS_MAIN(TestModeClustering)
#include "tst_modeclustering.moc"
