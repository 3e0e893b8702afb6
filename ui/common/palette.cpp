#include "palette.h"

#include <QApplication>
#include <QStyle>
#include <QStyleFactory>

#include <optional>

namespace failurespot {

namespace {

std::optional<QPalette> &platformPalette()
{
    static std::optional<QPalette> palette;
    return palette;
}

} // namespace

QString themeName(Theme theme)
{
    switch (theme) {
    case Theme::Light:
        return QStringLiteral("light");
    case Theme::Dark:
        return QStringLiteral("dark");
    case Theme::System:
        break;
    }
    return QStringLiteral("system");
}

Theme parseTheme(const QString &name)
{
    const QString n = name.trimmed().toLower();
    if (n == QLatin1String("light")) {
        return Theme::Light;
    }
    if (n == QLatin1String("dark")) {
        return Theme::Dark;
    }
    return Theme::System;
}

QPalette darkPalette()
{
    const QColor window(0x2b, 0x2b, 0x2b);
    const QColor base(0x23, 0x23, 0x23);
    const QColor text(0xe6, 0xe6, 0xe6);
    const QColor dimText(0x80, 0x80, 0x80);
    const QColor highlight(0x2f, 0x7d, 0xe1);

    QPalette p;
    p.setColor(QPalette::Window, window);
    p.setColor(QPalette::WindowText, text);
    p.setColor(QPalette::Base, base);
    p.setColor(QPalette::AlternateBase, QColor(0x2e, 0x2e, 0x2e));
    p.setColor(QPalette::ToolTipBase, QColor(0x3a, 0x3a, 0x3a));
    p.setColor(QPalette::ToolTipText, text);
    p.setColor(QPalette::PlaceholderText, dimText);
    p.setColor(QPalette::Text, text);
    p.setColor(QPalette::Button, QColor(0x35, 0x35, 0x35));
    p.setColor(QPalette::ButtonText, text);
    p.setColor(QPalette::BrightText, QColor(0xff, 0x6b, 0x6b));
    p.setColor(QPalette::Light, QColor(0x4a, 0x4a, 0x4a));
    p.setColor(QPalette::Midlight, QColor(0x3e, 0x3e, 0x3e));
    p.setColor(QPalette::Mid, QColor(0x30, 0x30, 0x30));
    p.setColor(QPalette::Dark, QColor(0x1c, 0x1c, 0x1c));
    p.setColor(QPalette::Shadow, QColor(0x10, 0x10, 0x10));
    p.setColor(QPalette::Highlight, highlight);
    p.setColor(QPalette::HighlightedText, Qt::white);
    // Qt's default link blue is unreadable on a dark base; these stay above 4.5:1 on #232323.
    p.setColor(QPalette::Link, QColor(0x6c, 0xb4, 0xff));
    p.setColor(QPalette::LinkVisited, QColor(0xb8, 0x94, 0xff));

    p.setColor(QPalette::Disabled, QPalette::WindowText, dimText);
    p.setColor(QPalette::Disabled, QPalette::Text, dimText);
    p.setColor(QPalette::Disabled, QPalette::ButtonText, dimText);
    p.setColor(QPalette::Disabled, QPalette::Highlight, QColor(0x4a, 0x4a, 0x4a));
    p.setColor(QPalette::Disabled, QPalette::HighlightedText, QColor(0xa0, 0xa0, 0xa0));
    p.setColor(QPalette::Disabled, QPalette::Base, window);
    return p;
}

QPalette lightPalette()
{
    if (QStyle *fusion = QStyleFactory::create(QStringLiteral("Fusion"))) {
        const QPalette p = fusion->standardPalette();
        delete fusion;
        return p;
    }
    return QPalette();
}

bool isDark(const QPalette &palette)
{
    const QColor window = palette.color(QPalette::Active, QPalette::Window);
    const QColor text = palette.color(QPalette::Active, QPalette::WindowText);
    // Comparing with the text colour copes with mid-grey windows that a fixed threshold misjudges.
    return window.lightnessF() < text.lightnessF();
}

void applyTheme(Theme theme)
{
    std::optional<QPalette> &original = platformPalette();
    if (!original) {
        original = QGuiApplication::palette();
    }
    QApplication::setStyle(QStringLiteral("Fusion"));
    bool dark = theme == Theme::Dark;
    if (theme == Theme::System) {
        dark = isDark(*original);
    }
    QApplication::setPalette(dark ? darkPalette() : lightPalette());
}

} // namespace failurespot
