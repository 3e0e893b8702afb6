#pragma once

#include "scorepanel.h"

#include <QtTest>

// The base of the score panel's suites: every test gets a new panel, shown at the same size, so
// the plot area and the pixels a test clicks are the same from test to test.
class ScorePanelTest : public QObject
{
    Q_OBJECT

protected:
    failurespot::ScorePanel *m_panel = nullptr;

private Q_SLOTS:
    void init()
    {
        m_panel = new failurespot::ScorePanel;
        m_panel->resize(900, 300);
        m_panel->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_panel));
    }

    void cleanup()
    {
        delete m_panel;
        m_panel = nullptr;
    }
};
