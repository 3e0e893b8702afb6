#include "palette.h"

#include <QApplication>
#include <QStyle>

#include <QTest>

#include <cmath>

using namespace failurespot;

namespace {

// WCAG relative-luminance contrast ratio; 4.5 is the usual minimum for body text.
double contrast(const QColor &a, const QColor &b)
{
    const auto luminance = [](const QColor &c) {
        const auto channel = [](double v) { return v <= 0.03928 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
        return 0.2126 * channel(c.redF()) + 0.7152 * channel(c.greenF()) + 0.0722 * channel(c.blueF());
    };
    const double la = luminance(a) + 0.05;
    const double lb = luminance(b) + 0.05;
    return la > lb ? la / lb : lb / la;
}

} // namespace

class TestPalette : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void themeNamesRoundTrip_data();
    void themeNamesRoundTrip();
    void darkPaletteIsReadable();
    void applyThemeSwitchesPalette();
};

void TestPalette::themeNamesRoundTrip_data()
{
    QTest::addColumn<Theme>("theme");
    QTest::newRow("system") << Theme::System;
    QTest::newRow("light") << Theme::Light;
    QTest::newRow("dark") << Theme::Dark;
}

void TestPalette::themeNamesRoundTrip()
{
    QFETCH(Theme, theme);
    QCOMPARE(parseTheme(themeName(theme)), theme);
    QCOMPARE(parseTheme(themeName(theme).toUpper()), theme);
    QCOMPARE(parseTheme(QStringLiteral("sepia")), Theme::System);
}

void TestPalette::darkPaletteIsReadable()
{
    const QPalette dark = darkPalette();
    QVERIFY(isDark(dark));
    QVERIFY(!isDark(lightPalette()));
    QVERIFY(contrast(dark.color(QPalette::Text), dark.color(QPalette::Base)) >= 7.0);
    QVERIFY(contrast(dark.color(QPalette::WindowText), dark.color(QPalette::Window)) >= 7.0);
    QVERIFY(contrast(dark.color(QPalette::Link), dark.color(QPalette::Base)) >= 4.5);
    QVERIFY(contrast(dark.color(QPalette::HighlightedText), dark.color(QPalette::Highlight)) >= 4.0);
    // Disabled text must look disabled, yet stay legible.
    const double enabled = contrast(dark.color(QPalette::Active, QPalette::Text), dark.color(QPalette::Base));
    const double disabled = contrast(dark.color(QPalette::Disabled, QPalette::Text), dark.color(QPalette::Base));
    QVERIFY(disabled < enabled);
    QVERIFY(disabled >= 3.0);
}

void TestPalette::applyThemeSwitchesPalette()
{
    const bool platformDark = isDark(QGuiApplication::palette());
    applyTheme(Theme::Dark);
    QVERIFY(isDark(QApplication::palette()));
    QCOMPARE(QApplication::style()->name().toLower(), QStringLiteral("fusion"));
    applyTheme(Theme::Light);
    QVERIFY(!isDark(QApplication::palette()));
    // System must judge the platform's palette, not the dark one applied a moment ago.
    applyTheme(Theme::Dark);
    applyTheme(Theme::System);
    QCOMPARE(isDark(QApplication::palette()), platformDark);
}

QTEST_MAIN(TestPalette)
#include "tst_palette.moc"
