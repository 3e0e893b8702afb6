#include "crashtrials.h"
#include "workbenchtestdata.h"

#include "data/dataerror.h"
#include "data/rolloutdataset.h"
#include "model/detector.h"
#include "store/labelstore.h"

#include <QDir>
#include <QFileInfo>
#include <QSignalSpy>

#include <algorithm>
#include <map>
#include <set>

using namespace failurespot;
using namespace failurespot::testing;

// kill -9 at random points of the workbench's labeling loop (retrainworker: labels, retrains,
// saves the detector files and records the version), again and again on one project: after
// every kill each acknowledged label and version is in the database, every recorded version's
// files load, the newest version has its selection round, the saved model a reopened project
// adopts is whole, and a window-free workbench opened at the end adopts it without a notice.
// The kill points are seeded and the seed printed (crashtrials.h: FS_CRASH_SEED,
// FS_CRASH_TRIALS).
class TestWorkbenchCrash : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_path;
    const QString m_settings = QStringLiteral("workbenchcrash");

    // What the project holds after a kill, checked against what the worker acknowledged.
    void checkProject(const QString &database, const std::map<QString, int> &ackedLabels,
                      const std::map<qint64, QString> &ackedVersions, const QString &what, int *orphans)
    {
        WorkbenchSession session(m_path, QStringLiteral("tester"), database);
        for (const auto &[key, tDev] : ackedLabels) {
            const std::optional<Annotation> stored = session.annotation(session.dataset()->indexOf(key));
            QVERIFY2(stored && stored->tDev == tDev,
                     qPrintable(QStringLiteral("%1: the acknowledged label of %2 (t_dev %3) is %4")
                                    .arg(what, key).arg(tDev).arg(stored ? QString::number(stored->tDev) : QStringLiteral("missing"))));
        }
        const std::vector<ModelVersion> versions = session.modelVersions();
        std::map<qint64, QString> recorded;
        std::set<QString> referenced;
        for (const ModelVersion &v : versions) {
            recorded[v.id] = v.filePath;
            const QString pretrained = v.config.value(QStringLiteral("pretrained")).toString();
            for (const QString &file : {v.filePath, pretrained}) {
                referenced.insert(QFileInfo(file).fileName());
                try {
                    Detector::load(file);
                } catch (const DataError &e) {
                    QFAIL(qPrintable(QStringLiteral("%1: version %2 is recorded with a file that does not load: %3").arg(what).arg(v.id).arg(QString::fromUtf8(e.what()))));
                }
            }
        }
        for (const auto &[id, file] : ackedVersions)
            QVERIFY2(recorded.count(id) && recorded.at(id) == file,
                     qPrintable(QStringLiteral("%1: acknowledged version %2 (%3) is not recorded").arg(what).arg(id).arg(file)));
        if (versions.empty())
            return;
        const SavedModel saved = session.savedModel();
        QVERIFY2(saved.version && saved.version->id == versions.back().id && saved.request && saved.missingFile.isEmpty() &&
                     saved.loadError.isEmpty(),
                 qPrintable(QStringLiteral("%1: the saved model is not whole: %2%3").arg(what, saved.missingFile, saved.loadError)));
        // The version and the round it starts are one write: a version without its round would
        // reopen with the previous version's budget.
        LabelStore store(database);
        const std::vector<SelectionRound> rounds = store.rounds(session.fingerprint());
        QVERIFY2(!rounds.empty() && rounds.back().modelVersion == versions.back().id,
                 qPrintable(QStringLiteral("%1: version %2 has no selection round (the newest round is of version %3)")
                                .arg(what).arg(versions.back().id).arg(rounds.empty() ? 0 : rounds.back().modelVersion)));
        // Files of versions never recorded (killed before the record) or staging files of a
        // killed save: left on disk, adopted by nothing.
        for (const QFileInfo &f : QDir(session.modelDirectory()).entryInfoList(QDir::Files))
            *orphans += !referenced.count(f.fileName());
    }

private Q_SLOTS:
    void initTestCase()
    {
        useTestSettings(m_settings);
        QVERIFY2(QFile::exists(QStringLiteral(FS_RETRAIN_WORKER)), FS_RETRAIN_WORKER);
        m_path = simulate(m_dir, 2, 8);
    }

    void killedWhileRetrainingAndSaving()
    {
        const QString database = m_dir.filePath(QStringLiteral("labels.db"));
        QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
        environment.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        const QStringList arguments{m_path, database, m_settings + QStringLiteral("-worker")};

        // This machine's time from the start to the second recorded version now: the kill
        // points span opening, the first model, labels and a retrain.
        const QString warmDatabase = m_dir.filePath(QStringLiteral("warm-up.db"));
        QElapsedTimer clock;
        clock.start();
        KilledRun warm;
        for (int wait = 2000; wait <= 64000; wait *= 2) {
            warm = runAndKill(QStringLiteral(FS_RETRAIN_WORKER), {m_path, warmDatabase, m_settings + QStringLiteral("-warm")}, wait,
                              m_dir.filePath(QStringLiteral("warm-up")), environment);
            if (warm.out.filter(QStringLiteral("ack version")).size() >= 2)
                break;
        }
        QVERIFY2(warm.out.filter(QStringLiteral("ack version")).size() >= 2, qPrintable(warm.err.join(u'\n')));
        // Capped so the suite stays near its 30 s; a sanitized tree is slower by its time factor
        // (under AddressSanitizer the second version came after more than the plain cap).
        const qint64 capMs = 8000 * testTimeFactor();
        const int spanMs = int(std::min<qint64>(clock.elapsed(), capMs));

        auto trials = crashTrials("workbench retrain and save", 12);
        std::map<QString, int> ackedLabels;
        std::map<qint64, QString> ackedVersions;
        int killed = 0, withNewVersion = 0, orphans = 0;
        for (int trial = 0; trial < trials.trials; ++trial) {
            const int delay = trials.delayMs(50, spanMs);
            const KilledRun run = runAndKill(QStringLiteral(FS_RETRAIN_WORKER), arguments, delay,
                                             m_dir.filePath(QStringLiteral("trial-%1").arg(trial)), environment);
            QVERIFY(run.started);
            const QString what = QStringLiteral("trial %1 (killed after %2 ms)").arg(trial).arg(delay);
            QVERIFY2(run.killed, qPrintable(what + QStringLiteral(": the worker ended by itself: ") + run.err.join(u'\n')));
            QVERIFY2(run.err.filter(QStringLiteral("error")).isEmpty(), qPrintable(what + u' ' + run.err.join(u'\n')));
            ++killed;
            const size_t versionsBefore = ackedVersions.size();
            for (const QString &line : run.out) {
                const QStringList f = line.split(u' ');
                if (f.size() == 4 && f[1] == QLatin1String("label"))
                    ackedLabels[f[2]] = f[3].toInt();
                else if (f.size() == 4 && f[1] == QLatin1String("version"))
                    ackedVersions[f[2].toLongLong()] = f[3];
                else
                    QFAIL(qPrintable(what + QStringLiteral(": unexpected output ") + line));
            }
            withNewVersion += ackedVersions.size() > versionsBefore;
            int orphansNow = 0;
            checkProject(database, ackedLabels, ackedVersions, what, &orphansNow);
            if (QTest::currentTestFailed())
                return;
            orphans = orphansNow;
        }

        // The restart a user makes: the workbench adopts the newest version without a notice.
        WorkbenchSettings::autoRetrain().set(false);
        WorkbenchController c;
        QSignalSpy adopted(&c, &WorkbenchController::modelAdopted);
        QSignalSpy errors(&c, &WorkbenchController::errorOccurred);
        QStringList notices;
        connect(&c, &WorkbenchController::noticesChanged, this, [&](const QStringList &n) { notices = n; });
        QVERIFY(c.open(m_path, database));
        QVERIFY(QTest::qWaitFor([&] { return !adopted.isEmpty(); }, 60000));
        QVERIFY2(errors.isEmpty(), qPrintable(errors.isEmpty() ? QString() : errors.first().at(1).toString()));
        QVERIFY2(notices.filter(QStringLiteral("Model version")).isEmpty(), qPrintable(notices.join(u'\n')));
        qInfo("workbench retrain (%d ms span): %d trials killed, %d with a new version acknowledged, %zu labels and %zu versions "
              "acknowledged in all, every one found; %d model files adopted by no version",
              spanMs, killed, withNewVersion, ackedLabels.size(), ackedVersions.size(), orphans);
        QVERIFY2(withNewVersion >= trials.trials / 5, "too few kills came after a new version: they did not land mid-work");
    }
};

QTEST_MAIN(TestWorkbenchCrash)
#include "tst_workbenchcrash.moc"
