#include "labelcsv.h"

#include "annotationcodec.h"
#include "labelexport.h"
#include "storeerror.h"

#include <QJsonValue>
#include <QLocale>

namespace failurespot {

const QStringList &labelCsvColumns()
{
    static const QStringList columns = {
        QStringLiteral("trajectory"), QStringLiteral("dataset"),   QStringLiteral("outcome"),      QStringLiteral("status"),
        QStringLiteral("t_dev"),      QStringLiteral("t_rec"),     QStringLiteral("annotator"),    QStringLiteral("note"),
        QStringLiteral("failure_mode"), QStringLiteral("failure_mode_name"), QStringLiteral("seconds_spent"),
        QStringLiteral("timesteps_watched"), QStringLiteral("source"), QStringLiteral("created"), QStringLiteral("updated")};
    return columns;
}

namespace {

QString quoted(const QString &field)
{
    if (!field.contains(QLatin1Char(',')) && !field.contains(QLatin1Char('"')) && !field.contains(QLatin1Char('\n'))
        && !field.contains(QLatin1Char('\r')))
        return field;
    QString text = field;
    text.replace(QStringLiteral("\""), QStringLiteral("\"\""));
    return QLatin1Char('"') + text + QLatin1Char('"');
}

QString jsonField(const QJsonValue &v)
{
    if (v.isNull() || v.isUndefined())
        return {};
    if (v.isDouble()) {
        // Shortest text that reads back to the same double, so a round trip is byte-identical.
        return QString::number(v.toDouble(), 'g', QLocale::FloatingPointShortest);
    }
    return v.toString();
}

} // namespace

QByteArray annotationsToCsv(const std::vector<Annotation> &annotations, const FailureTaxonomy &taxonomy)
{
    QString text = labelCsvColumns().join(QLatin1Char(',')) + QLatin1Char('\n');
    for (const Annotation &a : annotations) {
        // The JSON codec is the single definition of each field's text; CSV only flattens it.
        const QJsonObject o = annotationToExportJson(a, taxonomy);
        QStringList fields;
        for (const QString &column : labelCsvColumns())
            fields << quoted(jsonField(o.value(column)));
        text += fields.join(QLatin1Char(',')) + QLatin1Char('\n');
    }
    return text.toUtf8();
}

std::vector<QStringList> parseCsv(const QByteArray &bytes, const QString &origin)
{
    const QString text = QString::fromUtf8(bytes);
    std::vector<QStringList> records;
    QStringList record;
    QString field;
    bool inQuotes = false, fieldStarted = false;
    auto endRecord = [&] {
        record << field;
        // A blank line is not a record (a trailing newline, or spacing someone added).
        if (!(record.size() == 1 && record.first().isEmpty() && !fieldStarted))
            records.push_back(record);
        record.clear();
        field.clear();
        fieldStarted = false;
    };
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar c = text.at(i);
        if (inQuotes) {
            if (c == QLatin1Char('"')) {
                if (i + 1 < text.size() && text.at(i + 1) == QLatin1Char('"')) {
                    field += c;
                    ++i;
                } else {
                    inQuotes = false;
                }
            } else {
                field += c;
            }
        } else if (c == QLatin1Char('"')) {
            inQuotes = true;
            fieldStarted = true;
        } else if (c == QLatin1Char(',')) {
            record << field;
            field.clear();
            fieldStarted = true;
        } else if (c == QLatin1Char('\r')) {
            continue;
        } else if (c == QLatin1Char('\n')) {
            endRecord();
        } else {
            field += c;
            fieldStarted = true;
        }
    }
    if (inQuotes)
        throw StoreError(StoreError::Validation, origin, QString(), QString(),
                         QStringLiteral("row %1: a quoted field is not closed").arg(records.size()));
    if (!field.isEmpty() || !record.isEmpty() || fieldStarted)
        endRecord();
    return records;
}

QJsonObject csvRecordToJson(const QStringList &header, const QStringList &record, QString *badField)
{
    QJsonObject o;
    for (qsizetype c = 0; c < header.size(); ++c) {
        const QString &column = header.at(c);
        const QString value = c < record.size() ? record.at(c) : QString();
        const bool measured = column == QLatin1String("seconds_spent") || column == QLatin1String("timesteps_watched");
        if (column == QLatin1String("t_dev") || column == QLatin1String("t_rec") || measured) {
            if (value.trimmed().isEmpty()) {
                if (!measured) // an empty time is "not measured": the codec's 0
                    o.insert(column, QJsonValue());
                continue;
            }
            bool ok = false;
            const double number = value.trimmed().toDouble(&ok);
            if (!ok) {
                if (badField)
                    *badField = column;
                return {};
            }
            o.insert(column, number);
        } else if (value.isEmpty() && column != QLatin1String("note") && column != QLatin1String("annotator")
                   && column != QLatin1String("trajectory") && column != QLatin1String("dataset")) {
            // Left out, so the codec's default applies (status "labeled", source "imported").
            if (column != QLatin1String("status") && column != QLatin1String("source"))
                o.insert(column, QJsonValue());
        } else {
            o.insert(column, value);
        }
    }
    return o;
}

} // namespace failurespot
