// Shows whether Qt Test's watchdog times each test function or the whole suite
// (cmake/FsTest.cmake relies on the answer). Three functions of 3 s each under a 5 s
// QTEST_FUNCTION_TIMEOUT: a per-function clock passes all three; Qt 6.4.2's (Debian 12) fires in
// b() at 5 s of total time, since it restarts only if its thread wakes between two functions.
//   dir=$(mktemp -d) && moc tests/sanitizers/watchdogclock.cpp -o $dir/watchdogclock.moc &&
//   c++ -std=c++17 -fPIC -I$dir tests/sanitizers/watchdogclock.cpp -o $dir/watchdogclock \
//       $(pkg-config --cflags --libs Qt6Test) && QTEST_FUNCTION_TIMEOUT=5000 $dir/watchdogclock
// (moc is /usr/lib/qt6/libexec/moc on Debian.)
#include <QTest>

class WatchdogClock : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void a() { QTest::qSleep(3000); }
    void b() { QTest::qSleep(3000); }
    void c() { QTest::qSleep(3000); }
};

QTEST_GUILESS_MAIN(WatchdogClock)
#include "watchdogclock.moc"
