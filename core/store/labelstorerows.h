#pragma once

#include "annotation.h"

#include <QJsonObject>
#include <QSqlQuery>
#include <QString>

namespace failurespot {

struct TrajectoryRecord;

// Row helpers shared by the files that implement LabelStore (labelstore.cpp,
// labelstoreevents.cpp, labelstorerecords.cpp); not part of the store's interface.
namespace storerows {

// The annotation columns annotationFromRow reads, for "SELECT %1 FROM annotations a JOIN
// trajectories t ... JOIN datasets d".
const QString &annotationColumns();
Annotation annotationFromRow(const QSqlQuery &q);
// A trajectories row read as (key, task_id, task, length, success) from column `first` on.
TrajectoryRecord recordFromRow(const QSqlQuery &q, int first);
QString jsonText(const QJsonObject &o);   // compact JSON; empty object -> empty string
QJsonObject parseJson(const QVariant &v);
// QSQLITE binds a null QString as SQL NULL, which the NOT NULL text columns (path, policy,
// task) reject; callers such as saveUnsavedTo pass QString() for "no value".
QString nonNull(const QString &s);

} // namespace storerows
} // namespace failurespot
