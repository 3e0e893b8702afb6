#include "model/tasknormalizer.h"
#include "model/taskprojection.h"

#include <QJsonArray>
#include <QTest>

#include <random>

using namespace failurespot;

// The per-task normaliser against statistics computed directly from all rows at once.
class TestTaskNormalizer : public QObject
{
    Q_OBJECT

private:
    // n rows of width f, feature j with mean `offset` * (j + 1) and std (j + 1) * spread.
    static RowMatrixXf rows(int n, int f, float offset, float spread, unsigned seed)
    {
        std::mt19937 rng(seed);
        std::normal_distribution<float> normal;
        RowMatrixXf x(n, f);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < f; ++j)
                x(i, j) = offset * float(j + 1) + spread * float(j + 1) * normal(rng);
        return x;
    }

    static TaskNormalizer::Options mode(TaskNormalization m)
    {
        TaskNormalizer::Options o;
        o.mode = m;
        return o;
    }

    static void expectStandard(const RowMatrixXf &y, double meanTolerance, double stdTolerance)
    {
        const Eigen::RowVectorXd mean = y.cast<double>().colwise().mean();
        const Eigen::MatrixXd centred = y.cast<double>().rowwise() - mean;
        const Eigen::RowVectorXd sd = (centred.cwiseProduct(centred).colwise().sum() / double(y.rows() - 1)).cwiseSqrt();
        QVERIFY2(mean.cwiseAbs().maxCoeff() < meanTolerance, qPrintable(QString::number(mean.cwiseAbs().maxCoeff())));
        QVERIFY2((sd.array() - 1.0).abs().maxCoeff() < stdTolerance, qPrintable(QString::number((sd.array() - 1.0).abs().maxCoeff())));
    }

private Q_SLOTS:
    void batchesGiveTheStatisticsOfAllRows()
    {
        const RowMatrixXf x = rows(300, 5, 2.0f, 1.5f, 1);
        TaskNormalizer whole(5, mode(TaskNormalization::Whiten));
        whole.observe(QStringLiteral("a"), x);
        TaskNormalizer parts(5, mode(TaskNormalization::Whiten));
        parts.observe(QStringLiteral("a"), x.topRows(1));
        parts.observe(QStringLiteral("a"), x.middleRows(1, 120));
        parts.observe(QStringLiteral("a"), x.bottomRows(179));
        const TaskStatistics &a = whole.tasks().at(QStringLiteral("a"));
        const TaskStatistics &b = parts.tasks().at(QStringLiteral("a"));
        QCOMPARE(b.count, 300);
        QVERIFY((a.mean - b.mean).cwiseAbs().maxCoeff() < 1e-9);
        QVERIFY((a.m2 - b.m2).cwiseAbs().maxCoeff() < 1e-6 * a.m2.maxCoeff());
        QVERIFY((a.comoment - b.comoment).cwiseAbs().maxCoeff() < 1e-6 * a.comoment.cwiseAbs().maxCoeff());
        const Eigen::VectorXd direct = x.cast<double>().colwise().mean().transpose();
        QVERIFY((a.mean - direct).cwiseAbs().maxCoeff() < 1e-5);
    }

    void standardiseMapsEachTaskToZeroMeanUnitStd()
    {
        const RowMatrixXf a = rows(400, 4, 3.0f, 2.0f, 2), b = rows(250, 4, -5.0f, 0.5f, 3);
        TaskNormalizer n(4, mode(TaskNormalization::Standardise));
        n.observe(QStringLiteral("a"), a);
        n.observe(QStringLiteral("b"), b);
        n.finalize();
        RowMatrixXf ya = a, yb = b;
        n.applyTo(QStringLiteral("a"), ya);
        n.applyTo(QStringLiteral("b"), yb);
        expectStandard(ya, 1e-4, 1e-4);
        expectStandard(yb, 1e-4, 1e-4);
        // One row through apply() equals the same row of applyTo().
        QVERIFY((n.apply(QStringLiteral("a"), a.row(7)) - ya.row(7)).cwiseAbs().maxCoeff() < 1e-5f);
    }

    void centreKeepsTheScale()
    {
        const RowMatrixXf a = rows(200, 3, 4.0f, 3.0f, 4);
        TaskNormalizer n(3, mode(TaskNormalization::Centre));
        n.observe(QStringLiteral("a"), a);
        n.finalize();
        RowMatrixXf y = a;
        n.applyTo(QStringLiteral("a"), y);
        QVERIFY(y.colwise().mean().cwiseAbs().maxCoeff() < 1e-4f);
        const RowMatrixXf difference = (a - y).rowwise() - (a - y).row(0);
        QVERIFY(difference.cwiseAbs().maxCoeff() < 1e-4f); // a constant shift per feature
    }

    void unknownOrSmallTasksUseThePooledStatistics()
    {
        const RowMatrixXf a = rows(100, 3, 1.0f, 1.0f, 5), b = rows(100, 3, 9.0f, 1.0f, 6);
        TaskNormalizer::Options o = mode(TaskNormalization::Standardise);
        o.minRows = 10;
        TaskNormalizer n(3, o);
        n.observe(QStringLiteral("a"), a);
        n.observe(QStringLiteral("b"), b);
        n.observe(QStringLiteral("small"), b.topRows(3));
        n.finalize();
        QVERIFY(n.hasTask(QStringLiteral("a")));
        QVERIFY(!n.hasTask(QStringLiteral("small")));
        QVERIFY(!n.hasTask(QStringLiteral("new")));
        QCOMPARE(n.rowCount(QStringLiteral("small")), 3);
        QCOMPARE(n.pooled().count, 203);
        const Eigen::RowVectorXf r = a.row(0);
        QCOMPARE(n.apply(QStringLiteral("new"), r), n.apply(QStringLiteral("small"), r));
        QVERIFY((n.apply(QStringLiteral("new"), r) - n.apply(QStringLiteral("a"), r)).cwiseAbs().maxCoeff() > 0.5f);
    }

    void whitenDecorrelates()
    {
        // Correlated features: x2 = x0 + x1 + noise.
        RowMatrixXf x = rows(2000, 3, 0.0f, 1.0f, 7);
        x.col(2) = x.col(0) + x.col(1) + 0.3f * x.col(2);
        TaskNormalizer::Options o = mode(TaskNormalization::Whiten);
        o.shrinkage = 0.0;
        TaskNormalizer n(3, o);
        n.observe(QStringLiteral("a"), x);
        n.finalize();
        n.applyTo(QStringLiteral("a"), x);
        const Eigen::MatrixXd c = (x.cast<double>().transpose() * x.cast<double>()) / double(x.rows() - 1);
        QVERIFY2((c - Eigen::MatrixXd::Identity(3, 3)).cwiseAbs().maxCoeff() < 1e-3, qPrintable(QString::number((c - Eigen::MatrixXd::Identity(3, 3)).cwiseAbs().maxCoeff())));
    }

    void projectionLeavesNoComponentAlongItsDirections()
    {
        // Two tasks apart in features 0 and 1 only: the fitted projection removes (nearly all
        // of) those two and keeps the others.
        RowMatrixXf a = rows(300, 4, 1.0f, 1.0f, 8), b = rows(300, 4, 1.0f, 1.0f, 11);
        b.leftCols(2).array() += 5.0f;
        RowMatrixXf both(600, 4);
        both << a, b;
        TaskProjection::Options o;
        o.maxDirections = 2;
        const TaskProjection p = TaskProjection::fit(both, {0, 300, 600}, {0, 1}, o);
        QVERIFY(p.removedDirections() >= 1 && p.removedDirections() <= 2); // two tasks: one direction a round
        auto taskGap = [&](const TaskProjection &mapping) {
            RowMatrixXf y = both;
            mapping.applyTo(y);
            return (y.bottomRows(300).colwise().mean() - y.topRows(300).colwise().mean()).norm();
        };
        const TaskProjection zscoreOnly(p.mean(), p.scale(), Eigen::MatrixXf());
        QVERIFY2(taskGap(p) < 0.25f * taskGap(zscoreOnly), qPrintable(QStringLiteral("%1 vs %2").arg(taskGap(p)).arg(taskGap(zscoreOnly))));
        // The removed span lies (nearly) in features 0 and 1.
        QVERIFY2(p.directions().bottomRows(2).squaredNorm() < 0.1f * float(p.removedDirections()),
                 qPrintable(QString::number(p.directions().bottomRows(2).squaredNorm())));
        // Given directions: no component along their span is left.
        const TaskProjection given(Eigen::RowVectorXf::Zero(4), Eigen::RowVectorXf::Ones(4), Eigen::MatrixXf::Identity(4, 2));
        RowMatrixXf z = a;
        given.applyTo(z);
        QVERIFY(z.leftCols(2).cwiseAbs().maxCoeff() < 1e-6f);
        QCOMPARE(z.rightCols(2), a.rightCols(2));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TaskProjection(Eigen::RowVectorXf::Zero(4), -Eigen::RowVectorXf::Ones(4), Eigen::MatrixXf()));
    }

    void jsonRoundTripKeepsTransformsAndUpdates()
    {
        for (TaskNormalization m : {TaskNormalization::Centre, TaskNormalization::Standardise, TaskNormalization::Whiten}) {
            const RowMatrixXf a = rows(120, 3, 2.0f, 1.0f, 9), b = rows(80, 3, -1.0f, 2.0f, 10);
            TaskNormalizer n(3, mode(m));
            n.observe(QStringLiteral("a"), a);
            n.finalize();
            TaskNormalizer loaded = TaskNormalizer::fromJson(n.toJson());
            QCOMPARE(loaded.options().mode, m);
            QVERIFY(loaded.isFinalized());
            QVERIFY((loaded.apply(QStringLiteral("a"), b.row(0)) - n.apply(QStringLiteral("a"), b.row(0))).cwiseAbs().maxCoeff() < 1e-5f);
            // Updating the loaded one equals updating the original.
            n.observe(QStringLiteral("b"), b);
            loaded.observe(QStringLiteral("b"), b);
            n.finalize();
            loaded.finalize();
            QVERIFY((loaded.apply(QStringLiteral("b"), a.row(3)) - n.apply(QStringLiteral("b"), a.row(3))).cwiseAbs().maxCoeff() < 1e-5f);
        }
    }

    void badInputIsRefusedWithAMessage()
    {
        TaskNormalizer n(3, mode(TaskNormalization::Standardise));
        QVERIFY_THROWS_EXCEPTION(std::logic_error, n.finalize());
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, n.observe(QStringLiteral("a"), RowMatrixXf::Zero(2, 4)));
        RowMatrixXf bad = RowMatrixXf::Zero(2, 3);
        bad(1, 2) = std::numeric_limits<float>::quiet_NaN();
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, n.observe(QStringLiteral("a"), bad));
        n.observe(QStringLiteral("a"), RowMatrixXf::Ones(4, 3)); // constant: the floor keeps it finite
        QVERIFY_THROWS_EXCEPTION(std::logic_error, n.apply(QStringLiteral("a"), Eigen::RowVectorXf::Zero(3)));
        n.finalize();
        QVERIFY(n.apply(QStringLiteral("a"), Eigen::RowVectorXf::Zero(3)).allFinite());
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, n.apply(QStringLiteral("a"), Eigen::RowVectorXf::Zero(2)));
        QJsonObject json = n.toJson();
        QJsonObject tasks = json.value(QStringLiteral("tasks")).toObject();
        QJsonObject a = tasks.value(QStringLiteral("a")).toObject();
        a.insert(QStringLiteral("mean"), QJsonArray{1.0});
        tasks.insert(QStringLiteral("a"), a);
        json.insert(QStringLiteral("tasks"), tasks);
        try {
            TaskNormalizer::fromJson(json);
            QFAIL("a truncated mean was accepted");
        } catch (const std::invalid_argument &e) {
            QVERIFY(QString::fromUtf8(e.what()).contains(QLatin1String("'mean'")));
        }
        json.insert(QStringLiteral("mode"), QStringLiteral("rotate"));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, TaskNormalizer::fromJson(json));
    }
};

QTEST_GUILESS_MAIN(TestTaskNormalizer)
#include "tst_tasknormalizer.moc"
