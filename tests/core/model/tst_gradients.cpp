#include "modelmetatypes.h"

#include "model/loss.h"
#include "model/network.h"

#include <QTest>

#include <random>

using namespace failurespot;

// Back-propagation against central finite differences, every architecture and loss mode.
class TestGradients : public QObject
{
    Q_OBJECT

private:
    struct Problem
    {
        Batch batch;
        Eigen::VectorXf targets, weights;
        std::vector<int> failed;
    };

    static Problem makeProblem(std::mt19937 &rng)
    {
        std::normal_distribution<float> normal;
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        Problem p;
        p.batch.offsets = {0, 4, 5, 9}; // three segments of lengths 4, 1, 4
        p.batch.inputs.resize(9, 5);
        for (Eigen::Index i = 0; i < p.batch.inputs.size(); ++i)
            p.batch.inputs.data()[i] = normal(rng);
        p.targets.resize(9);
        p.weights.resize(9);
        for (int r = 0; r < 9; ++r) {
            p.targets[r] = unit(rng);
            p.weights[r] = 0.05f + 0.1f * unit(rng);
        }
        p.failed = {1, 0, 1};
        return p;
    }

    static double loss(Network &net, LabelSource source, const Problem &p)
    {
        Eigen::VectorXf d;
        return batchLoss(source, net.forward(p.batch, false, nullptr), p.targets, p.weights, p.batch.offsets, p.failed, d);
    }

private Q_SLOTS:
    void matchesFiniteDifferences_data()
    {
        QTest::addColumn<DetectorKind>("kind");
        QTest::addColumn<std::vector<int>>("layers");
        QTest::addColumn<LabelSource>("source");
        for (LabelSource s : {LabelSource::Weak, LabelSource::Timestamp, LabelSource::Trajectory, LabelSource::Cumulative}) {
            const QByteArray name = labelSourceName(s).toUtf8();
            QTest::newRow(("mlp one hidden, " + name).constData()) << DetectorKind::Mlp << std::vector<int>{6} << s;
            QTest::newRow(("mlp two hidden, " + name).constData()) << DetectorKind::Mlp << std::vector<int>{6, 3} << s;
            QTest::newRow(("mlp linear, " + name).constData()) << DetectorKind::Mlp << std::vector<int>{} << s;
            QTest::newRow(("lstm, " + name).constData()) << DetectorKind::Lstm << std::vector<int>{} << s;
        }
    }
    void matchesFiniteDifferences()
    {
        QFETCH(DetectorKind, kind);
        QFETCH(std::vector<int>, layers);
        QFETCH(LabelSource, source);
        DetectorConfig config;
        config.kind = kind;
        config.inputDim = 5;
        config.hiddenLayers = layers;
        config.lstmHidden = 3;
        std::mt19937 rng(42);
        auto net = Network::create(config);
        net->initialise(rng);
        net->parameters() *= 2.0f; // larger weights exercise the nonlinearities
        const Problem p = makeProblem(rng);

        Eigen::VectorXf dLogits, gradient;
        batchLoss(source, net->forward(p.batch, false, nullptr), p.targets, p.weights, p.batch.offsets, p.failed, dLogits);
        net->backward(dLogits, gradient);
        QCOMPARE(gradient.size(), net->parameters().size());

        // ReLU is not differentiable at 0: a parameter whose perturbation crosses a kink shows
        // different left and right slopes and is skipped (and counted); smooth networks skip none.
        const float eps = 2e-3f;
        const double centre = loss(*net, source, p);
        double worst = 0.0;
        int kinks = 0;
        for (Eigen::Index k = 0; k < net->parameters().size(); ++k) {
            const float keep = net->parameters()[k];
            net->parameters()[k] = keep + eps;
            const double up = loss(*net, source, p);
            net->parameters()[k] = keep - eps;
            const double down = loss(*net, source, p);
            net->parameters()[k] = keep;
            const double right = (up - centre) / eps, left = (centre - down) / eps;
            if (std::abs(right - left) > 0.02 * (std::abs(left) + std::abs(right)) + 1e-3) {
                ++kinks;
                continue;
            }
            const double numeric = (up - down) / (2.0 * eps);
            const double error = std::abs(numeric - gradient[k]) / (1e-3 + std::abs(numeric));
            worst = std::max(worst, error);
        }
        if (kind == DetectorKind::Lstm || layers.empty())
            QCOMPARE(kinks, 0);
        QVERIFY2(kinks <= net->parameters().size() / 20, qPrintable(QStringLiteral("%1 kinks").arg(kinks)));
        QVERIFY2(worst < 2e-2, qPrintable(QStringLiteral("worst relative error %1").arg(worst)));
    }
};

QTEST_GUILESS_MAIN(TestGradients)
#include "tst_gradients.moc"
