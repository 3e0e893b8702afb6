#pragma once

// Several Qt Test suites in one executable (cmake/FsTest.cmake, FS_SUITE_BUNDLES). The suites of
// a tests/ folder that link the same libraries are compiled a few at a time as one translation
// unit: each suite's own code is small, and parsing the headers it includes once per batch
// instead of once per suite halves the suites' compile time (docs/performance.md). The unity
// file includes this header before every suite, so each suite's QTEST_MAIN (or
// QTEST_GUILESS_MAIN, QTEST_APPLESS_MAIN) registers the suite under its file's name instead of
// defining main(); bundlemain.cpp runs the one ctest names. A suite's source is unchanged and
// still builds alone with FS_SUITE_BUNDLES=OFF.

#include <QtTest/qtest.h>

namespace failurespot::suitebundle {

using SuiteMain = int (*)(int argc, char *argv[]);

// Registers `main` under the base name of `sourceFile` ("tst_labelstore" for
// ".../tst_labelstore.cpp"); two suites of one name in a bundle abort at start-up.
bool registerSuite(const char *sourceFile, SuiteMain main);

} // namespace failurespot::suitebundle

// Qt's QTEST_MAIN, QTEST_GUILESS_MAIN and QTEST_APPLESS_MAIN all expand this one macro
// (qtest.h); the body is Qt's, in a function of the suite's own name rather than main().
#undef QTEST_MAIN_WRAPPER
#define QTEST_MAIN_WRAPPER(TestObject, ...)                                                             \
    static int fsSuiteMain_##TestObject(int argc, char *argv[])                                         \
    {                                                                                                    \
        TESTLIB_SELFCOVERAGE_START(#TestObject)                                                          \
        QT_PREPEND_NAMESPACE(QTest::Internal::callInitMain)<TestObject>();                              \
        __VA_ARGS__                                                                                      \
        TestObject tc;                                                                                   \
        QTEST_SET_MAIN_SOURCE_PATH                                                                       \
        return QTest::qExec(&tc, argc, argv);                                                            \
    }                                                                                                    \
    [[maybe_unused]] static const bool fsSuiteRegistered_##TestObject =                                 \
        ::failurespot::suitebundle::registerSuite(__FILE__, &fsSuiteMain_##TestObject);
