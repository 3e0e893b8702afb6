#pragma once

#include "annotation.h"

#include <QJsonObject>

namespace failurespot {

// Annotation <-> JSON, used by the event log (before/after values) and by JSON export/import.
// "No value" is null, never -1.
QJsonObject annotationToJson(const Annotation &a);
// Throws StoreError(Validation) naming `origin` and the bad field.
Annotation annotationFromJson(const QJsonObject &o, const QString &origin);

} // namespace failurespot
