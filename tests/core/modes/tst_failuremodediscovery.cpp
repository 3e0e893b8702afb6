#include "data/rolloutdataset.h"
#include "modes/modeclustering.h"
#include "signals/weaksupervision.h"
#include "sim/rolloutsimulator.h"

#include <QTemporaryDir>
#include <QTest>

#include <map>

using namespace failurespot;

namespace {

// The failed rollouts of one simulated policy, with their features at the true onset.
struct PolicyFailures
{
    QString policy;
    std::vector<ModeFeatures> features;
    std::vector<QString> modes; // gtMode
};

QString countsText(const std::map<QString, int> &counts)
{
    QStringList parts;
    for (const auto &[mode, n] : counts)
        parts << QStringLiteral("%1 %2").arg(mode).arg(n);
    return parts.join(QStringLiteral(", "));
}

QString dominant(const std::vector<QString> &labels)
{
    std::map<QString, int> counts;
    for (const QString &l : labels)
        ++counts[l];
    const auto best = std::max_element(counts.begin(), counts.end(),
                                       [](const auto &a, const auto &b) { return a.second < b.second; });
    return best == counts.end() ? QString() : best->first;
}

} // namespace

class TestFailureModeDiscovery : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    std::vector<PolicyFailures> m_policies;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        for (const QString &policy : {QStringLiteral("pi0"), QStringLiteral("pi0-fast"), QStringLiteral("openvla")}) {
            SimulationOptions o;
            o.policy = policy;
            o.tasks = 10;
            o.rolloutsPerTask = 20;
            // FS_MODE_SEED re-measures on another seed; the floors below are for seed 0.
            o.seed = std::uint64_t(qEnvironmentVariableIntValue("FS_MODE_SEED"));
            o.featureDim = 0;
            o.frameSize = 0;
            o.threads = 0;
            const QString path = m_dir.filePath(policy + QStringLiteral(".h5"));
            RolloutSimulator(o).write(path);
            // Read back from the file, as the workbench does: gt_mode and t_dev from disk.
            const std::unique_ptr<RolloutDataset> ds = openRolloutDataset(path);
            PolicyFailures p;
            p.policy = policy;
            for (int i = 0; i < ds->size(); ++i) {
                const TrajectoryInfo &info = ds->trajectory(i);
                if (info.success || info.gtMode == QLatin1String("none"))
                    continue;
                const TrajectoryData data = ds->loadTrajectory(i);
                const ActionSignals s = signalsForTrajectory(ds->info(), info, data);
                p.features.push_back(modeFeatures(data, s, info.gtTDev));
                p.modes.push_back(info.gtMode);
            }
            std::map<QString, int> counts;
            for (const QString &m : p.modes)
                ++counts[m];
            qInfo("%s: %d failures: %s", qPrintable(policy), int(p.modes.size()), qPrintable(countsText(counts)));
            m_policies.push_back(std::move(p));
        }
    }

    // The paper's finding holds in the simulated ground truth.
    void dominantModePerPolicy()
    {
        QCOMPARE(dominant(m_policies[0].modes), QStringLiteral("repeated-grasp"));
        QCOMPARE(dominant(m_policies[1].modes), QStringLiteral("swinging"));
        QCOMPARE(dominant(m_policies[2].modes), QStringLiteral("stagnation"));
    }

    void pooledClustersMatchTheInjectedModes()
    {
        std::vector<ModeFeatures> features;
        std::vector<QString> modes;
        for (const PolicyFailures &p : m_policies) {
            features.insert(features.end(), p.features.begin(), p.features.end());
            modes.insert(modes.end(), p.modes.begin(), p.modes.end());
        }
        const ModeClustering c = clusterModes(features, 1);
        const double purity = clusterPurity(c.assignment, modes);
        const double ari = adjustedRandIndex(c.assignment, modes);
        const std::vector<QString> suggested = suggestModes(c, std::vector<QString>(modes.size()));
        double named = 0.0;
        for (size_t i = 0; i < modes.size(); ++i)
            named += suggested[i] == modes[i];
        named /= double(modes.size());
        qInfo("pooled: %d failures, %s; purity %.3f, ARI %.3f, named right %.3f", int(modes.size()),
              qPrintable(c.criterion), purity, ari, named);
        for (int j = 0; j < c.k; ++j) {
            std::map<QString, int> members;
            for (size_t i = 0; i < modes.size(); ++i)
                if (c.assignment[i] == j)
                    ++members[modes[i]];
            qInfo("  cluster %d \"%s\": %s | %s", j, qPrintable(c.names[size_t(j)]), qPrintable(countsText(members)),
                  qPrintable(c.descriptions[size_t(j)]));
        }
        // Per policy, with the pooled clusters' names as suggestions.
        size_t offset = 0;
        for (const PolicyFailures &p : m_policies) {
            const std::vector<int> part(c.assignment.begin() + long(offset), c.assignment.begin() + long(offset + p.modes.size()));
            const std::vector<QString> mine(suggested.begin() + long(offset), suggested.begin() + long(offset + p.modes.size()));
            qInfo("  %s: purity %.3f, ARI %.3f, most suggested %s", qPrintable(p.policy), clusterPurity(part, p.modes),
                  adjustedRandIndex(part, p.modes), qPrintable(dominant(mine)));
            // The paper's finding, recovered from the actions alone without any tag.
            QCOMPARE(dominant(mine), dominant(p.modes));
            offset += p.modes.size();
        }
        // Measured (seed 0, 10 tasks x 20 rollouts per policy, 216 failures): k = 4, purity
        // 1.000, ARI 1.000, cluster names right for 1.000 of the failures. On seeds 1-4: purity
        // 0.990-1.000, ARI 0.929-1.000. Floors a little below.
        QVERIFY2(purity >= 0.95, qPrintable(QString::number(purity)));
        QVERIFY2(ari >= 0.90, qPrintable(QString::number(ari)));
        QVERIFY2(named >= 0.95, qPrintable(QString::number(named)));
    }

    void perPolicyClusters_data()
    {
        QTest::addColumn<int>("policy");
        QTest::addColumn<double>("floor");
        // Measured on seed 0: pi0 0.639 (on its 36 failures the silhouette prefers k = 2, which
        // merges modes; 0.97-1.00 on seeds 1-4), pi0-fast 0.889 (k = 3), openvla 1.000 (k = 5).
        // Pooling the policies (above) is the better way to discover modes.
        QTest::newRow("pi0") << 0 << 0.60;
        QTest::newRow("pi0-fast") << 1 << 0.85;
        QTest::newRow("openvla") << 2 << 0.95;
    }
    void perPolicyClusters()
    {
        QFETCH(int, policy);
        QFETCH(double, floor);
        const PolicyFailures &p = m_policies[size_t(policy)];
        const ModeClustering c = clusterModes(p.features, 1);
        const double purity = clusterPurity(c.assignment, p.modes);
        qInfo("%s alone: k %d, purity %.3f, ARI %.3f", qPrintable(p.policy), c.k, purity,
              adjustedRandIndex(c.assignment, p.modes));
        QVERIFY2(purity >= floor, qPrintable(QString::number(purity)));
    }
};

QTEST_GUILESS_MAIN(TestFailureModeDiscovery)
#include "tst_failuremodediscovery.moc"
