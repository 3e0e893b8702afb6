#include "store/annotation.h"
#include "store/failuretaxonomy.h"
#include "store/moderesolver.h"
#include "store/storeerror.h"

#include <QTemporaryDir>
#include <QTest>

#include <QFile>

using namespace failurespot;

// The taxonomy as a value: the built-in seed, the loose matching of foreign names, the keyboard
// cycle over active modes, the checks before a mode joins, and the import's resolver.
class TestFailureTaxonomy : public QObject
{
    Q_OBJECT

private:
    static FailureTaxonomy withSlip()
    {
        FailureTaxonomy t = FailureTaxonomy::builtIn();
        t.append({QStringLiteral("object-slip"), QStringLiteral("object slip"), QString(), t.nextOrder(), false});
        return t;
    }

private Q_SLOTS:
    void builtInIsTheSeedList()
    {
        const FailureTaxonomy t = FailureTaxonomy::builtIn();
        QCOMPARE(t.ids(), failureModeNames());
        for (const ModeDefinition &m : t.modes())
            QCOMPARE(m.name, failureModeTitle(m.id));
        QCOMPARE(t.activeIds(), failureModeNames());
    }

    void matching_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("mode"); // "" = no match
        QTest::newRow("exact id") << "swinging" << "swinging";
        QTest::newRow("paper's name") << "repeated ineffective actions" << "repeated-grasp";
        QTest::newRow("hyphen for space") << "large-amplitude motion" << "swinging";
        QTest::newRow("underscores and case") << "Large_Amplitude_Motion" << "swinging";
        QTest::newRow("id with spaces") << " Repeated Grasp " << "repeated-grasp";
        QTest::newRow("custom by name") << "Object_Slip" << "object-slip";
        QTest::newRow("custom by id") << "objectslip" << "object-slip";
        QTest::newRow("unknown") << "collision" << "";
        QTest::newRow("punctuation matters") << "missed/dropped object" << "";
        QTest::newRow("empty") << "" << "";
    }

    void matching()
    {
        QFETCH(QString, text);
        QFETCH(QString, mode);
        const FailureTaxonomy taxonomy = withSlip();
        const ModeDefinition *m = taxonomy.match(text);
        QCOMPARE(m ? m->id : QString(), mode);
    }

    void idForName_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("id");
        QTest::newRow("spaces") << "Object Slip" << "object-slip";
        QTest::newRow("underscores, runs") << "object__slip_ " << "object-slip";
        QTest::newRow("punctuation") << "missed/dropped (late)" << "missed-dropped-late";
        QTest::newRow("already an id") << "repeated-grasp" << "repeated-grasp";
        QTest::newRow("nothing usable") << " -_- " << "";
    }

    void idForName()
    {
        QFETCH(QString, name);
        QFETCH(QString, id);
        QCOMPARE(FailureTaxonomy::idForName(name), id);
    }

    // F: none -> each active mode in order -> none; retired modes are skipped.
    void cyclesActiveModes()
    {
        FailureTaxonomy t = withSlip();
        ModeDefinition stagnation = *t.find(QStringLiteral("stagnation"));
        stagnation.retired = true;
        QVERIFY(t.replace(stagnation));
        QStringList seen;
        QString mode;
        for (int k = 0; k < 10; ++k) {
            mode = t.nextActive(mode);
            seen << (mode.isEmpty() ? QStringLiteral("none") : mode);
            if (mode.isEmpty())
                break;
        }
        QCOMPARE(seen, (QStringList{QStringLiteral("repeated-grasp"), QStringLiteral("swinging"), QStringLiteral("drop"),
                                    QStringLiteral("other"), QStringLiteral("object-slip"), QStringLiteral("none")}));
        // A label with the retired mode starts the cycle again.
        QCOMPARE(t.nextActive(QStringLiteral("stagnation")), QStringLiteral("repeated-grasp"));
        QCOMPARE(t.displayName(QStringLiteral("stagnation")), QStringLiteral("stagnation"));
        QCOMPARE(t.displayName(QStringLiteral("unknown-id")), QStringLiteral("unknown-id"));
    }

    void problemAdding_data()
    {
        QTest::addColumn<QString>("id");
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("problem"); // a fragment; "" = accepted
        QTest::newRow("new") << "collision" << "collision with the table" << "";
        QTest::newRow("id taken") << "drop" << "dropped it" << "already failure mode 'drop'";
        QTest::newRow("name matches another mode") << "big-swings" << "Large Amplitude Motion" << "already failure mode 'swinging'";
        QTest::newRow("id matches another's name") << "object-slip" << "slipping" << "already failure mode 'object-slip'";
        QTest::newRow("not a slug") << "Object Slip" << "object slip" << "not a mode id";
        QTest::newRow("no name") << "collision" << "  " << "needs a name";
        QTest::newRow("no id") << "" << "collision" << "needs an id";
    }

    void problemAdding()
    {
        QFETCH(QString, id);
        QFETCH(QString, name);
        QFETCH(QString, problem);
        const auto found = withSlip().problemAdding({id, name, QString(), 0, false});
        if (problem.isEmpty())
            QVERIFY2(!found, qPrintable(found.value_or(QString())));
        else
            QVERIFY2(found && found->contains(problem), qPrintable(found.value_or(QStringLiteral("accepted"))));
    }

    // Two spellings of one foreign name give one new mode; a known name adds none; strict adds none.
    void resolverAddsOneModePerName()
    {
        ModeResolver r(FailureTaxonomy::builtIn());
        QCOMPARE(r.resolve(QStringLiteral("Object Slip")), QStringLiteral("object-slip"));
        QCOMPARE(r.resolve(QStringLiteral("object_slip")), QStringLiteral("object-slip"));
        QCOMPARE(r.resolve(QStringLiteral("large-amplitude motion")), QStringLiteral("swinging"));
        QCOMPARE(r.resolve(QString()), QString());
        QCOMPARE(int(r.newModes().size()), 1);
        QCOMPARE(r.newModes().front().name, QStringLiteral("Object Slip"));
        // An id with the file's display name next to it: the name names the new mode.
        QCOMPARE(r.resolve(QStringLiteral("collision"), QStringLiteral("collision with the table")), QStringLiteral("collision"));
        QCOMPARE(r.newModes().back().name, QStringLiteral("collision with the table"));
        QVERIFY(r.taxonomy().find(QStringLiteral("collision")));

        ModeResolver strict(FailureTaxonomy::builtIn(), {}, true);
        QCOMPARE(strict.resolve(QStringLiteral("Object Slip")), QStringLiteral("Object Slip"));
        QCOMPARE(strict.resolve(QStringLiteral("Repeated ineffective actions")), QStringLiteral("repeated-grasp"));
        QVERIFY(strict.newModes().empty());
    }

    void modeMapMapsForeignNames()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("map.csv"));
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("name,mode\nslipped out,drop\nWobble,large-amplitude motion\n");
        f.close();
        const auto map = readModeMap(file, FailureTaxonomy::builtIn());
        ModeResolver r(FailureTaxonomy::builtIn(), map);
        QCOMPARE(r.resolve(QStringLiteral("Slipped_Out")), QStringLiteral("drop"));
        QCOMPARE(r.resolve(QStringLiteral("wobble")), QStringLiteral("swinging"));
        QVERIFY(r.newModes().empty());

        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write("name,mode\nslipped out,sneezing\n");
        f.close();
        try {
            readModeMap(file, FailureTaxonomy::builtIn());
            QFAIL("a map onto an unknown mode must be refused");
        } catch (const StoreError &e) {
            QVERIFY2(e.text().contains(file) && e.text().contains(QStringLiteral("row 1")) && e.text().contains(QStringLiteral("sneezing")),
                     qPrintable(e.text()));
        }
    }
};

QTEST_GUILESS_MAIN(TestFailureTaxonomy)
#include "tst_failuretaxonomy.moc"
