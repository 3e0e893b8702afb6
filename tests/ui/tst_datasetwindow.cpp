#include "datasetwindow.h"

#include <QApplication>
#include <QFile>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QTest>

using namespace failurespot;

class TestDatasetWindow : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void listsRealTrajectories()
    {
        const QString folder = QStringLiteral(FS_SHARED_DATA_DIR "/robosuite-demos/robosuite__SawyerLift_demo.hdf5");
        if (!QFile::exists(folder))
            QSKIP("../shared/data is absent");
        DatasetWindow window;
        window.show();
        QVERIFY(window.openDataset(folder));
        QVERIFY(window.trajectoryCount() > 0);
    }

    void corruptFileShowsErrorAndStaysUsable()
    {
        QTemporaryDir dir;
        const QString bad = dir.filePath(QStringLiteral("bad.h5"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("not hdf5 at all");
        f.close();
        DatasetWindow window;
        window.show();
        QVERIFY(!window.openDataset(bad));
        QTRY_VERIFY(window.findChild<QMessageBox *>() != nullptr);
        QVERIFY(window.findChild<QMessageBox *>()->text().contains(bad));
        window.findChild<QMessageBox *>()->close();
        const QString good = QStringLiteral(FS_SHARED_DATA_DIR "/robosuite-demos/robosuite__lift_panda_demo.hdf5");
        if (QFile::exists(good))
            QVERIFY(window.openDataset(good));
    }
};

QTEST_MAIN(TestDatasetWindow)
#include "tst_datasetwindow.moc"
