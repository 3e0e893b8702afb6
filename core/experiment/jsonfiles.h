#pragma once

#include <QJsonObject>
#include <QJsonValue>
#include <QString>

namespace failurespot {

// A number for the experiment's JSON files: null when NaN or infinite (JSON has neither).
QJsonValue jsonNumber(double v);

// Writes `o` indented through a temporary file renamed into place, so a reader (or a shard
// running beside) never sees half a file. Throws DataError naming the path.
void writeJsonFile(const QString &path, const QJsonObject &o);

} // namespace failurespot
