#include "settingvalue.h"
#include "testsettings.h"
#include "workbenchsettings.h"

#include "active/auditset.h"

#include <QDir>
#include <QFile>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

using namespace failurespot;

namespace {

enum class Fruit { Apple = 1, Pear = 7 };

} // namespace

class TestWorkbenchSettings : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void init();

    void defaults();
    void roundTrip();
    void storedValuesSurviveANewSettingsObject();
    void unparsableValueFallsBackToDefault_data();
    void unparsableValueFallsBackToDefault();
    void resetFollowsDefaultAgain();
    void annotatorNameDefaultsToTheUser();
    void splitterStatesAreSeparate();
    void primaryCameraIsPerDataset();

    void recentFilesMostRecentFirstWithoutDuplicates();
    void recentFilesKeepAtMostTen();
    void recentFilesDropMissingFiles();

private:
    QString touch(const QString &name);
    QTemporaryDir m_dir;
};

void TestWorkbenchSettings::initTestCase()
{
    testing::isolateSettings("tst_workbenchsettings");
    QVERIFY(m_dir.isValid());
}

void TestWorkbenchSettings::init()
{
    QSettings().clear();
}

QString TestWorkbenchSettings::touch(const QString &name)
{
    const QString path = QDir(m_dir.path()).filePath(name);
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        qWarning("cannot create %s", qPrintable(path));
    }
    return path;
}

void TestWorkbenchSettings::defaults()
{
    QCOMPARE(WorkbenchSettings::autoRetrain().get(), true);
    QCOMPARE(WorkbenchSettings::retrainEvery().get(), 5);
    QCOMPARE(WorkbenchSettings::delayedMark().get(), false);
    QCOMPARE(WorkbenchSettings::reactionTimeMs().get(), 300);
    QCOMPARE(WorkbenchSettings::alpha().get(), 0.1);
    QCOMPARE(WorkbenchSettings::budgetFraction().get(), 0.15);
    QCOMPARE(WorkbenchSettings::auditShare().get(), kDefaultAuditShare);
    QCOMPARE(WorkbenchSettings::detectorKind().get(), QStringLiteral("mlp"));
    QCOMPARE(WorkbenchSettings::playbackSpeed().get(), 1.0);
    QCOMPARE(WorkbenchSettings::framesPerSecond().get(), 20.0);
    QCOMPARE(WorkbenchSettings::theme().get(), Theme::System);
    QVERIFY(WorkbenchSettings::windowGeometry().get().isEmpty());
    QVERIFY(WorkbenchSettings::recentFiles().isEmpty());
    QCOMPARE(WorkbenchSettings::retrainEvery().key(), QStringLiteral("labeling/retrainEvery"));
}

void TestWorkbenchSettings::roundTrip()
{
    WorkbenchSettings::retrainEvery().set(12);
    WorkbenchSettings::autoRetrain().set(false);
    WorkbenchSettings::alpha().set(0.05);
    WorkbenchSettings::detectorKind().set(QStringLiteral("lstm"));
    WorkbenchSettings::theme().set(Theme::Dark);
    WorkbenchSettings::windowState().set(QByteArray("\x00\x01state", 7));

    QCOMPARE(WorkbenchSettings::retrainEvery().get(), 12);
    QCOMPARE(WorkbenchSettings::autoRetrain().get(), false);
    QCOMPARE(WorkbenchSettings::alpha().get(), 0.05);
    QCOMPARE(WorkbenchSettings::detectorKind().get(), QStringLiteral("lstm"));
    QCOMPARE(WorkbenchSettings::theme().get(), Theme::Dark);
    QCOMPARE(WorkbenchSettings::windowState().get(), QByteArray("\x00\x01state", 7));
    // Enums are stored as their integer value, so renaming an enumerator keeps old files valid.
    QCOMPARE(QSettings().value(WorkbenchSettings::theme().key()).toInt(), int(Theme::Dark));

    const SettingValue<Fruit> fruit(QStringLiteral("test/fruit"), Fruit::Apple);
    QCOMPARE(fruit.get(), Fruit::Apple);
    fruit.set(Fruit::Pear);
    QCOMPARE(fruit.get(), Fruit::Pear);
}

void TestWorkbenchSettings::storedValuesSurviveANewSettingsObject()
{
    WorkbenchSettings::reactionTimeMs().set(450);
    WorkbenchSettings::delayedMark().set(true);
    QSettings().sync();
    // A file written and read back turns every value into text; the types must survive that.
    const QString file = QSettings().fileName();
    QSettings reread(file, QSettings::NativeFormat);
    QCOMPARE(reread.value(QStringLiteral("labeling/reactionTimeMs")).toInt(), 450);
    QCOMPARE(WorkbenchSettings::reactionTimeMs().get(), 450);
    QCOMPARE(WorkbenchSettings::delayedMark().get(), true);
}

void TestWorkbenchSettings::unparsableValueFallsBackToDefault_data()
{
    QTest::addColumn<QString>("key");
    QTest::newRow("int") << WorkbenchSettings::retrainEvery().key();
    QTest::newRow("double") << WorkbenchSettings::alpha().key();
    QTest::newRow("enum") << WorkbenchSettings::theme().key();
}

void TestWorkbenchSettings::unparsableValueFallsBackToDefault()
{
    QFETCH(QString, key);
    QSettings().setValue(key, QStringLiteral("not a number"));
    QCOMPARE(WorkbenchSettings::retrainEvery().get(), 5);
    QCOMPARE(WorkbenchSettings::alpha().get(), 0.1);
    QCOMPARE(WorkbenchSettings::theme().get(), Theme::System);
}

void TestWorkbenchSettings::resetFollowsDefaultAgain()
{
    WorkbenchSettings::budgetFraction().set(0.3);
    QCOMPARE(WorkbenchSettings::budgetFraction().get(), 0.3);
    WorkbenchSettings::budgetFraction().reset();
    QCOMPARE(WorkbenchSettings::budgetFraction().get(), 0.15);
    QVERIFY(!QSettings().contains(WorkbenchSettings::budgetFraction().key()));
}

void TestWorkbenchSettings::annotatorNameDefaultsToTheUser()
{
    const QByteArray user = qgetenv("USER");
    const QByteArray userName = qgetenv("USERNAME");
    qputenv("USER", "ada");
    QCOMPARE(WorkbenchSettings::annotatorName().get(), QStringLiteral("ada"));
    qunsetenv("USER");
    qputenv("USERNAME", "grace");
    QCOMPARE(WorkbenchSettings::annotatorName().get(), QStringLiteral("grace"));
    qunsetenv("USERNAME");
    QCOMPARE(WorkbenchSettings::annotatorName().get(), QStringLiteral("annotator"));
    WorkbenchSettings::annotatorName().set(QStringLiteral("lin"));
    QCOMPARE(WorkbenchSettings::annotatorName().get(), QStringLiteral("lin"));
    if (!user.isNull()) {
        qputenv("USER", user);
    }
    if (!userName.isNull()) {
        qputenv("USERNAME", userName);
    }
}

void TestWorkbenchSettings::primaryCameraIsPerDataset()
{
    const QString a = QStringLiteral("/data/run-a/rollouts.h5");
    const QString b = QStringLiteral("/data/run-b/rollouts.h5");
    QCOMPARE(WorkbenchSettings::primaryCamera(a), QString());
    WorkbenchSettings::setPrimaryCamera(a, QStringLiteral("wrist"));
    QCOMPARE(WorkbenchSettings::primaryCamera(a), QStringLiteral("wrist"));
    // The same file by another spelling of its path, but not another file.
    QCOMPARE(WorkbenchSettings::primaryCamera(QStringLiteral("/data/run-a/../run-a/rollouts.h5")), QStringLiteral("wrist"));
    QCOMPARE(WorkbenchSettings::primaryCamera(b), QString());
    WorkbenchSettings::setPrimaryCamera(b, QStringLiteral("agentview"));
    QCOMPARE(WorkbenchSettings::primaryCamera(a), QStringLiteral("wrist"));
    QCOMPARE(WorkbenchSettings::primaryCamera(b), QStringLiteral("agentview"));
}

void TestWorkbenchSettings::splitterStatesAreSeparate()
{
    WorkbenchSettings::setSplitterState(QStringLiteral("main"), QByteArray("one"));
    WorkbenchSettings::setSplitterState(QStringLiteral("video"), QByteArray("two"));
    QCOMPARE(WorkbenchSettings::splitterState(QStringLiteral("main")), QByteArray("one"));
    QCOMPARE(WorkbenchSettings::splitterState(QStringLiteral("video")), QByteArray("two"));
    QVERIFY(WorkbenchSettings::splitterState(QStringLiteral("other")).isEmpty());
}

void TestWorkbenchSettings::recentFilesMostRecentFirstWithoutDuplicates()
{
    const QString a = touch(QStringLiteral("a.h5"));
    const QString b = touch(QStringLiteral("b.h5"));
    const QString c = touch(QStringLiteral("c.jsonl"));
    WorkbenchSettings::addRecentFile(a);
    WorkbenchSettings::addRecentFile(b);
    WorkbenchSettings::addRecentFile(c);
    WorkbenchSettings::addRecentFile(a);
    // The same file through a different spelling is still one entry.
    WorkbenchSettings::addRecentFile(m_dir.path() + QStringLiteral("/./b.h5"));
    QCOMPARE(WorkbenchSettings::recentFiles(), (QStringList{b, a, c}));

    // A folder is a valid recent entry too (open folder).
    WorkbenchSettings::addRecentFile(m_dir.path());
    QCOMPARE(WorkbenchSettings::recentFiles().first(), QDir::cleanPath(m_dir.path()));
    WorkbenchSettings::clearRecentFiles();
    QVERIFY(WorkbenchSettings::recentFiles().isEmpty());
}

void TestWorkbenchSettings::recentFilesKeepAtMostTen()
{
    QStringList added;
    for (int i = 0; i < 13; ++i) {
        added.prepend(touch(QStringLiteral("f%1.h5").arg(i)));
        WorkbenchSettings::addRecentFile(added.first());
    }
    const QStringList recent = WorkbenchSettings::recentFiles();
    QCOMPARE(recent.size(), WorkbenchSettings::maxRecentFiles);
    QCOMPARE(recent, added.mid(0, 10));
}

void TestWorkbenchSettings::recentFilesDropMissingFiles()
{
    const QString kept = touch(QStringLiteral("kept.h5"));
    const QString gone = touch(QStringLiteral("gone.h5"));
    WorkbenchSettings::addRecentFile(kept);
    WorkbenchSettings::addRecentFile(gone);
    QVERIFY(QFile::remove(gone));
    QCOMPARE(WorkbenchSettings::recentFiles(), QStringList{kept});
}

QTEST_GUILESS_MAIN(TestWorkbenchSettings)
#include "tst_workbenchsettings.moc"
