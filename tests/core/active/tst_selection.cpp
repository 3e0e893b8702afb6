#include "active/embeddingclusters.h"
#include "active/rankingexplanation.h"
#include "active/selection.h"

#include <QTest>

#include <cmath>

using namespace failurespot;

static SelectionContext seeded(unsigned seed)
{
    SelectionContext c;
    c.seed = seed;
    return c;
}

class TestSelection : public QObject
{
    Q_OBJECT

private:
    static Candidate candidate(int index, std::initializer_list<float> p, std::initializer_list<float> embedding = {1.0f})
    {
        Candidate c;
        c.index = index;
        c.scores = Eigen::Map<const Eigen::VectorXf>(p.begin(), Eigen::Index(p.size()));
        c.embedding = Eigen::Map<const Eigen::VectorXf>(embedding.begin(), Eigen::Index(embedding.size()));
        return c;
    }

private Q_SLOTS:
    void entropy()
    {
        QCOMPARE(binaryEntropy(0.0), 0.0);
        QCOMPARE(binaryEntropy(1.0), 0.0);
        QVERIFY(std::abs(binaryEntropy(0.5) - std::log(2.0)) < 1e-12);
        // H(0.1) = -0.1 ln 0.1 - 0.9 ln 0.9 = 0.325083
        QVERIFY(std::abs(binaryEntropy(0.1) - 0.3250829734) < 1e-9);
        Eigen::VectorXf p(3);
        p << 0.5f, 0.0f, 1.0f;
        QVERIFY(std::abs(trajectoryUncertainty(p, SelectionStrategy::Entropy) - std::log(2.0) / 3.0) < 1e-7);
        QVERIFY(std::abs(trajectoryUncertainty(p, SelectionStrategy::LeastConfidence) - 0.5 / 3.0) < 1e-7);
        QVERIFY(std::abs(trajectoryUncertainty(p, SelectionStrategy::Margin) - 1.0 / 3.0) < 1e-7);
    }

    void budgetRoundsToNearest()
    {
        QCOMPARE(selectionBudget(0.15, 90), 14);  // 13.5
        QCOMPARE(selectionBudget(0.15, 30), 5);   // 4.5
        QCOMPARE(selectionBudget(0.15, 20), 3);
        QCOMPARE(selectionBudget(0.0, 90), 0);
    }

    void ranksByUncertainty()
    {
        const std::vector<Candidate> c = {candidate(10, {0.01f, 0.02f}), candidate(11, {0.5f, 0.45f}), candidate(12, {0.2f, 0.9f}),
                                          candidate(13, {0.5f, 0.5f})};
        const auto top = selectTrajectories(c, 2, SelectionStrategy::Entropy);
        QCOMPARE(top.size(), size_t(2));
        QCOMPARE(top[0].index, 13);
        QCOMPARE(top[1].index, 11);
        QVERIFY(top[0].uncertainty >= top[1].uncertainty);
        QCOMPARE(selectTrajectories(c, 99, SelectionStrategy::Margin).size(), size_t(4));
    }

    void randomIsSeeded()
    {
        std::vector<Candidate> c;
        for (int i = 0; i < 20; ++i)
            c.push_back(candidate(i, {0.5f}));
        auto keys = [](const std::vector<RankedTrajectory> &r) {
            std::vector<int> k;
            for (const auto &x : r)
                k.push_back(x.index);
            return k;
        };
        QCOMPARE(keys(selectTrajectories(c, 5, SelectionStrategy::Random, seeded(1))), keys(selectTrajectories(c, 5, SelectionStrategy::Random, seeded(1))));
        QVERIFY(keys(selectTrajectories(c, 5, SelectionStrategy::Random, seeded(1))) != keys(selectTrajectories(c, 5, SelectionStrategy::Random, seeded(2))));
    }

    void diverseAvoidsNearDuplicates()
    {
        // 0 and 1 are the most uncertain and identical in embedding; 2 is a little less
        // uncertain but different: entropy takes 0 and 1, diverse takes 0 and 2.
        const std::vector<Candidate> c = {candidate(0, {0.5f}, {1, 0}), candidate(1, {0.49f}, {1, 0}), candidate(2, {0.4f}, {0, 1}),
                                          candidate(3, {0.05f}, {1, 1})};
        const auto plain = selectTrajectories(c, 2, SelectionStrategy::Entropy);
        QCOMPARE(plain[1].index, 1);
        const auto diverse = selectTrajectories(c, 2, SelectionStrategy::Diverse);
        QCOMPARE(diverse[0].index, 0);
        QCOMPARE(diverse[1].index, 2);
    }
    void onsetEntropyIsOfTheOnsetTime()
    {
        // p = 0 everywhere: all mass on "never", entropy 0. p = (0.5, 0.5): mass 0.5 at t = 0 and
        // 0.5 on never: ln 2 / ln 3. p = (0.25, 0.5, 0.75): 0.25 at each of t = 0, 1, 2 and
        // never: ln 4 / ln 4 = 1.
        QCOMPARE(onsetEntropy(Eigen::VectorXf::Zero(4)), 0.0);
        Eigen::VectorXf half(2);
        half << 0.5f, 0.5f;
        QVERIFY(std::abs(onsetEntropy(half) - std::log(2.0) / std::log(3.0)) < 1e-7);
        Eigen::VectorXf ramp(3);
        ramp << 0.25f, 0.5f, 0.75f;
        QVERIFY(std::abs(onsetEntropy(ramp) - 1.0) < 1e-7);
        // A dip does not add mass: F is a running maximum.
        Eigen::VectorXf dip(3);
        dip << 0.5f, 0.1f, 0.5f;
        QVERIFY(std::abs(onsetEntropy(dip) - std::log(2.0) / std::log(4.0)) < 1e-7);
        QCOMPARE(trajectoryUncertainty(ramp, SelectionStrategy::OnsetEntropy), onsetEntropy(ramp));
    }

    void embeddingClustersSeparateGroups()
    {
        std::vector<Eigen::VectorXf> e;
        for (int i = 0; i < 6; ++i)
            e.push_back((Eigen::VectorXf(2) << (i < 3 ? 1.0f : 0.0f), (i < 3 ? 0.05f * float(i) : 1.0f)).finished());
        const std::vector<int> a = clusterEmbeddings(e, 2, 7);
        QCOMPARE(a, clusterEmbeddings(e, 2, 7));
        QCOMPARE(a[0], a[1]);
        QCOMPARE(a[1], a[2]);
        QCOMPARE(a[3], a[4]);
        QVERIFY(a[0] != a[3]);
    }

    void stratifiedAsksTheLeastLabeledClusterFirst()
    {
        // Two clusters, {0, 1} along x and {2, 3} along y; the x cluster is more uncertain but
        // already holds two labels, so the first pick comes from the y cluster, then x, then y.
        const std::vector<Candidate> c = {candidate(0, {0.5f}, {1, 0}), candidate(1, {0.45f}, {1, 0.01f}), candidate(2, {0.2f}, {0, 1}),
                                          candidate(3, {0.1f}, {0.01f, 1})};
        SelectionContext context;
        context.clusters = 2;
        context.labeledEmbeddings = {(Eigen::VectorXf(2) << 1, 0).finished(), (Eigen::VectorXf(2) << 1, 0.02f).finished()};
        const auto picked = selectTrajectories(c, 3, SelectionStrategy::Stratified, context);
        QCOMPARE(picked.size(), size_t(3));
        QCOMPARE(picked[0].index, 2);
        QCOMPARE(picked[0].clusterLabels, 0);
        QCOMPARE(picked[1].index, 3); // the y cluster now has 1 label, x has 2
        QCOMPARE(picked[2].index, 0);
        QVERIFY(picked[0].cluster != picked[2].cluster);
        QVERIFY(rankingExplanation(picked[0], SelectionStrategy::Stratified).contains(QLatin1String("0 labels")));
    }

    void mixedExploresEarlyAndExploitsLate()
    {
        std::vector<Candidate> c;
        for (int i = 0; i < 20; ++i)
            c.push_back(candidate(i, {0.5f - 0.02f * float(i)})); // 0 most uncertain
        SelectionContext early = seeded(3), late = seeded(3);
        early.progress = 0.0;
        late.progress = 1.0;
        const auto first = selectTrajectories(c, 4, SelectionStrategy::Mixed, early);
        const auto last = selectTrajectories(c, 4, SelectionStrategy::Mixed, late);
        for (const auto &r : first)
            QVERIFY(r.explored);
        for (int k = 0; k < 4; ++k) {
            QCOMPARE(last[size_t(k)].index, k);
            QVERIFY(!last[size_t(k)].explored);
        }
        SelectionContext middle = seeded(3);
        middle.progress = 0.5;
        const auto half = selectTrajectories(c, 4, SelectionStrategy::Mixed, middle);
        QCOMPARE(half[0].index, 0);
        QCOMPARE(half[1].index, 1);
        QVERIFY(half[2].explored && half[3].explored);
    }

    void everyStrategyHasANameAndAnExplanation()
    {
        QVERIFY(allStrategies().size() >= 8);
        for (SelectionStrategy s : allStrategies()) {
            QCOMPARE(parseStrategy(strategyName(s)), std::optional<SelectionStrategy>(s));
            QVERIFY(!strategyDescription(s).isEmpty());
            QVERIFY(rankingExplanation(RankedTrajectory{}, s).startsWith(strategyName(s)));
        }
        QVERIFY(!parseStrategy(QStringLiteral("coin-flip")));
    }
};

QTEST_GUILESS_MAIN(TestSelection)
#include "tst_selection.moc"
