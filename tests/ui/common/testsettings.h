#pragma once

#include <QCoreApplication>
#include <QSettings>
#include <QStandardPaths>

namespace failurespot::testing {

// Every test of this folder writes to a throw-away settings file, never the user's real one.
inline void isolateSettings(const char *testName)
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("FailureSpotTest"));
    QCoreApplication::setApplicationName(QLatin1String(testName));
    QSettings().clear();
}

} // namespace failurespot::testing
