#pragma once

#include "annotation.h"
#include "failuretaxonomy.h"

#include <QByteArray>
#include <QJsonObject>
#include <QStringList>

#include <vector>

namespace failurespot {

// The CSV label format (docs/labels.md): RFC 4180 quoting, UTF-8, one header row with these
// columns, "no value" as an empty field. failure_mode_name is written from `taxonomy` and
// ignored on reading unless the id is unknown to the importing database (labelimport.h).
const QStringList &labelCsvColumns();
QByteArray annotationsToCsv(const std::vector<Annotation> &annotations, const FailureTaxonomy &taxonomy = {});

// Splits CSV text into records (quoted fields may hold commas, quotes and line breaks).
// Throws StoreError(Validation) naming `origin` on an unterminated quote.
std::vector<QStringList> parseCsv(const QByteArray &text, const QString &origin);

// One CSV record as the JSON object annotationFromJson reads: empty fields become null (or
// are left out where the codec has a default), numbers become numbers. `field` receives the
// name of a column whose text is not a number where one is needed; the result is then empty.
QJsonObject csvRecordToJson(const QStringList &header, const QStringList &record, QString *badField);

} // namespace failurespot
