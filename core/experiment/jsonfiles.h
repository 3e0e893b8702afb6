#pragma once

#include "data/notanumber.h" // jsonNumber, for the experiment's JSON files

#include <QJsonObject>
#include <QString>

namespace failurespot {

// Writes `o` indented through a temporary file renamed into place, so a reader (or a shard
// running beside) never sees half a file. Throws DataError naming the path.
void writeJsonFile(const QString &path, const QJsonObject &o);

} // namespace failurespot
