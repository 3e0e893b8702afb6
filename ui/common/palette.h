#pragma once

#include <QPalette>
#include <QString>

namespace failurespot {

enum class Theme { System, Light, Dark };

// Stable lowercase names ("system", "light", "dark") for settings files and command lines.
QString themeName(Theme theme);
// Unknown names give Theme::System.
Theme parseTheme(const QString &name);

// Switches the application to the Fusion style with the theme's palette. System follows the
// platform's original palette, remembered on the first call, because Qt 6.4 has no
// colour-scheme API and the palette we set would otherwise hide the platform's choice.
void applyTheme(Theme theme);

QPalette darkPalette();
QPalette lightPalette();
bool isDark(const QPalette &palette);

} // namespace failurespot
