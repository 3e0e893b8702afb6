#include "data/principalcomponents.h"

#include <Eigen/QR>
#include <QTest>

#include <cmath>
#include <random>
#include <stdexcept>

using namespace failurespot;

namespace {

// Data with known principal components: three orthonormal directions in R^d with centred,
// mutually orthogonal latent scores of decreasing spread, plus an offset and optional noise.
// Without noise the components are exactly the directions and the variances exactly the
// latent scores' sample variances.
struct KnownData
{
    RowMatrixXf rows;
    Eigen::MatrixXd directions; // d x 3
    Eigen::Vector3d variances;
    Eigen::VectorXd offset;
};

KnownData makeKnown(int n, int d, double noise, unsigned seed = 7)
{
    std::mt19937 generator(seed);
    std::normal_distribution<double> normal;
    auto random = [&](int rows, int cols) {
        Eigen::MatrixXd m(rows, cols);
        for (Eigen::Index i = 0; i < m.size(); ++i)
            m.data()[i] = normal(generator);
        return m;
    };
    KnownData k;
    k.directions = Eigen::HouseholderQR<Eigen::MatrixXd>(random(d, 3)).householderQ() * Eigen::MatrixXd::Identity(d, 3);
    Eigen::MatrixXd latent = random(n, 3);
    latent.rowwise() -= latent.colwise().mean();
    latent = Eigen::HouseholderQR<Eigen::MatrixXd>(latent).householderQ() * Eigen::MatrixXd::Identity(n, 3); // orthonormal columns, still centred
    const Eigen::Vector3d spread(5.0, 3.0, 1.5);
    latent = latent * spread.asDiagonal() * std::sqrt(double(n - 1));
    k.variances = spread.cwiseAbs2();
    k.offset = random(d, 1);
    Eigen::MatrixXd x = latent * k.directions.transpose();
    x.rowwise() += k.offset.transpose();
    x += noise * random(n, d);
    k.rows = x.cast<float>();
    return k;
}

} // namespace

// The PCA behind the workbench's features view: the axes every trajectory is drawn on.
class TestPrincipalComponents : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void recoversKnownComponents_data()
    {
        QTest::addColumn<int>("n");
        QTest::addColumn<int>("d");
        QTest::addColumn<double>("noise");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("more rows than features") << 400 << 20 << 0.0 << 1e-4;
        QTest::newRow("fewer rows than features") << 12 << 50 << 0.0 << 1e-4;
        QTest::newRow("1024-d like the real hidden states") << 300 << 1024 << 0.0 << 1e-4;
        QTest::newRow("with noise") << 500 << 30 << 0.05 << 2e-2;
    }
    void recoversKnownComponents()
    {
        QFETCH(int, n);
        QFETCH(int, d);
        QFETCH(double, noise);
        QFETCH(double, tolerance);
        const KnownData known = makeKnown(n, d, noise);
        const PrincipalComponents pc = fitPrincipalComponents(known.rows, 3);
        QCOMPARE(pc.count(), 3);
        QCOMPARE(pc.dimension(), d);
        QCOMPARE(pc.sampleCount, n);
        for (int j = 0; j < 3; ++j) {
            const Eigen::VectorXd component = pc.components.row(j).transpose().cast<double>();
            QVERIFY2(std::abs(component.norm() - 1.0) < 1e-5, qPrintable(QString::number(component.norm())));
            const double alignment = std::abs(component.dot(known.directions.col(j)));
            QVERIFY2(alignment > 1.0 - tolerance, qPrintable(QStringLiteral("component %1: |cos| %2").arg(j).arg(alignment, 0, 'g', 10)));
            const double variance = pc.variance(j);
            QVERIFY2(std::abs(variance - known.variances(j)) < tolerance * known.variances(j) + noise * noise * 2,
                     qPrintable(QStringLiteral("variance %1: %2, expected %3").arg(j).arg(variance).arg(known.variances(j))));
            // The sign rule: the largest-magnitude coordinate is positive.
            Eigen::Index largest = 0;
            component.cwiseAbs().maxCoeff(&largest);
            QVERIFY(component(largest) > 0.0);
        }
        QVERIFY((pc.mean.cast<double>() - known.offset).cwiseAbs().maxCoeff() < 1e-3 + noise);
        const double explained = pc.explainedByFirst(8);
        QCOMPARE(explained, pc.explained(0) + pc.explained(1) + pc.explained(2));
        if (noise == 0.0)
            QVERIFY2(std::abs(explained - 1.0) < 1e-4, qPrintable(QString::number(explained)));
        QVERIFY(pc.explained(0) > pc.explained(1) && pc.explained(1) > pc.explained(2));
    }

    void rankLimitsTheComponentCount()
    {
        // Three directions of variance: asking for eight gives three, not five noise axes.
        const PrincipalComponents pc = fitPrincipalComponents(makeKnown(100, 20, 0.0).rows, 8);
        QCOMPARE(pc.count(), 3);
        // n - 1 directions at most: four rows span three.
        QCOMPARE(fitPrincipalComponents(makeKnown(100, 20, 0.1).rows.topRows(4), 8).count(), 3);
    }

    void degenerateInputsGiveNoComponents()
    {
        QCOMPARE(fitPrincipalComponents(RowMatrixXf(0, 5), 3).count(), 0);
        QCOMPARE(fitPrincipalComponents(RowMatrixXf::Ones(1, 5), 3).count(), 0);
        const PrincipalComponents constant = fitPrincipalComponents(RowMatrixXf::Constant(10, 5, 2.5f), 3);
        QCOMPARE(constant.count(), 0);
        QCOMPARE(constant.dimension(), 5);
        QCOMPARE(constant.mean(0), 2.5f);
    }

    void projectionsAreScoresAlongTheComponents()
    {
        const KnownData known = makeKnown(200, 10, 0.0);
        const PrincipalComponents pc = fitPrincipalComponents(known.rows, 3);
        RowMatrixXf points(2, 10);
        points.row(0) = pc.mean.transpose();
        points.row(1) = pc.mean.transpose() + 2.0f * pc.components.row(0) - 0.5f * pc.components.row(2);
        const RowMatrixXf scores = projectOntoComponents(pc, points);
        QCOMPARE(scores.rows(), 2);
        QCOMPARE(scores.cols(), 3);
        QVERIFY(scores.row(0).cwiseAbs().maxCoeff() < 1e-5f);
        QVERIFY(std::abs(scores(1, 0) - 2.0f) < 1e-4f);
        QVERIFY(std::abs(scores(1, 1)) < 1e-4f);
        QVERIFY(std::abs(scores(1, 2) + 0.5f) < 1e-4f);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, projectOntoComponents(pc, RowMatrixXf::Zero(1, 9)));
    }

    void standardizedScoresHaveUnitSpreadOnTheSample()
    {
        const KnownData known = makeKnown(300, 15, 0.02);
        const PrincipalComponents pc = fitPrincipalComponents(known.rows, 4);
        const RowMatrixXf z = standardizedScores(pc, known.rows);
        QCOMPARE(z.cols(), pc.count());
        for (int j = 0; j < pc.count(); ++j) {
            const double mean = z.col(j).cast<double>().mean();
            const double sd = std::sqrt((z.col(j).cast<double>().array() - mean).square().sum() / double(z.rows() - 1));
            QVERIFY2(std::abs(mean) < 1e-4, qPrintable(QString::number(mean)));
            QVERIFY2(std::abs(sd - 1.0) < 1e-3, qPrintable(QStringLiteral("component %1: sd %2").arg(j).arg(sd)));
        }
    }

    void sameDataGivesTheSameAxes()
    {
        const RowMatrixXf rows = makeKnown(150, 40, 0.1).rows;
        const PrincipalComponents a = fitPrincipalComponents(rows, 5);
        const PrincipalComponents b = fitPrincipalComponents(rows, 5);
        QCOMPARE(a.count(), 5);
        QVERIFY(a.components == b.components);
        QVERIFY(a.variance == b.variance);
    }
};

QTEST_GUILESS_MAIN(TestPrincipalComponents)
#include "tst_principalcomponents.moc"
