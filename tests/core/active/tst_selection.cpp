#include "active/selection.h"

#include <QTest>

#include <cmath>

using namespace failurespot;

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
        QCOMPARE(keys(selectTrajectories(c, 5, SelectionStrategy::Random, 1)), keys(selectTrajectories(c, 5, SelectionStrategy::Random, 1)));
        QVERIFY(keys(selectTrajectories(c, 5, SelectionStrategy::Random, 1)) != keys(selectTrajectories(c, 5, SelectionStrategy::Random, 2)));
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
};

QTEST_GUILESS_MAIN(TestSelection)
#include "tst_selection.moc"
