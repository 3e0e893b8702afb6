#pragma once

#include <QString>
#include <QStringList>

namespace failurespot {

// "demo_2" before "demo_10": runs of digits compare by value, everything else by character.
// Real robomimic files mix "demo1" and "demo_1", so the order must not depend on separators
// being present. Ties on value ("demo_01" vs "demo_1") fall back to plain comparison so the
// order is total.
bool naturalLess(const QString &a, const QString &b);
void sortNaturally(QStringList &names);

} // namespace failurespot
