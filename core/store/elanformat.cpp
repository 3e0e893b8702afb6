#include "elanformat.h"

#include <QDateTime>
#include <QXmlStreamWriter>

#include <algorithm>
#include <map>

namespace failurespot {

namespace {

struct Span
{
    qint64 begin = 0, end = 0;
    QString value;
    int beginSlot = 0, endSlot = 0;
};

// "failure", or with a mode "failure: object slip [object-slip]": ELAN shows one text per
// annotation, and both the name people read and the id the store keeps must survive.
QString segmentValue(const Annotation &a, const FailureTaxonomy &taxonomy)
{
    const QString outcome = outcomeName(*a.outcome);
    if (a.failureMode.isEmpty())
        return outcome;
    return QStringLiteral("%1: %2 [%3]").arg(outcome, taxonomy.displayName(a.failureMode), a.failureMode);
}

} // namespace

QByteArray elanDocument(const LabelSet &labels, int msPerTimestamp)
{
    // Keys repeat across datasets, so with several datasets each span names its dataset too.
    const bool qualify = labels.datasets.size() > 1;
    std::vector<Span> trajectorySpans;
    std::map<QString, std::vector<Span>> tiers; // annotator -> segments, sorted by name
    std::map<std::pair<QString, QString>, qint64> offsets;
    qint64 offset = 0;
    for (const QString &dataset : labels.datasets) {
        for (const TrajectoryRecord &t : labels.trajectoriesOf(dataset)) {
            offsets[{dataset, t.key}] = offset;
            const qint64 end = offset + qint64(t.length) * msPerTimestamp;
            trajectorySpans.push_back({offset, end, qualify ? dataset.left(12) + QLatin1Char('/') + t.key : t.key});
            offset = end;
        }
    }
    for (const Annotation &a : labels.annotations) {
        const TrajectoryRecord *t = labels.trajectory(a.dataset, a.trajectory);
        if (!t)
            continue;
        auto &tier = tiers[a.annotator];
        const auto segment = failureSegment(a, t->length);
        if (!segment)
            continue;
        const qint64 base = offsets[{a.dataset, a.trajectory}];
        tier.push_back({base + qint64(segment->first) * msPerTimestamp, base + qint64(segment->second + 1) * msPerTimestamp,
                        segmentValue(a, labels.taxonomy)});
    }

    // Time slots in time order, as ELAN writes them; each span gets its own pair.
    std::vector<std::pair<qint64, Span *>> slots;
    auto addSlots = [&](std::vector<Span> &spans) {
        for (Span &s : spans) {
            slots.emplace_back(s.begin, &s);
            slots.emplace_back(s.end, &s);
        }
    };
    addSlots(trajectorySpans);
    for (auto &[name, spans] : tiers)
        addSlots(spans);
    std::stable_sort(slots.begin(), slots.end(), [](const auto &x, const auto &y) { return x.first < y.first; });
    std::vector<std::pair<qint64, int>> slotTable;
    for (size_t k = 0; k < slots.size(); ++k) {
        const int id = int(k) + 1;
        Span *s = slots[k].second;
        // A zero-length span cannot happen (segments cover at least one timestamp), so the
        // first slot met is always the begin.
        if (s->beginSlot == 0 && slots[k].first == s->begin)
            s->beginSlot = id;
        else
            s->endSlot = id;
        slotTable.emplace_back(slots[k].first, id);
    }

    QByteArray bytes;
    QXmlStreamWriter xml(&bytes);
    xml.setAutoFormatting(true);
    xml.writeStartDocument();
    xml.writeStartElement(QStringLiteral("ANNOTATION_DOCUMENT"));
    xml.writeAttribute(QStringLiteral("AUTHOR"), QStringLiteral("FailureSpot Workbench"));
    xml.writeAttribute(QStringLiteral("DATE"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
    xml.writeAttribute(QStringLiteral("FORMAT"), QStringLiteral("3.0"));
    xml.writeAttribute(QStringLiteral("VERSION"), QStringLiteral("3.0"));
    xml.writeNamespace(QStringLiteral("http://www.w3.org/2001/XMLSchema-instance"), QStringLiteral("xsi"));
    xml.writeAttribute(QStringLiteral("http://www.w3.org/2001/XMLSchema-instance"), QStringLiteral("noNamespaceSchemaLocation"),
                       QStringLiteral("http://www.mpi.nl/tools/elan/EAFv3.0.xsd"));

    xml.writeStartElement(QStringLiteral("HEADER"));
    xml.writeAttribute(QStringLiteral("MEDIA_FILE"), QString());
    xml.writeAttribute(QStringLiteral("TIME_UNITS"), QStringLiteral("milliseconds"));
    auto property = [&](const QString &name, const QString &value) {
        xml.writeStartElement(QStringLiteral("PROPERTY"));
        xml.writeAttribute(QStringLiteral("NAME"), name);
        xml.writeCharacters(value);
        xml.writeEndElement();
    };
    property(QStringLiteral("failurespot:ms_per_timestamp"), QString::number(msPerTimestamp));
    for (const QString &dataset : labels.datasets)
        property(QStringLiteral("failurespot:dataset"), dataset);
    xml.writeEndElement();

    xml.writeStartElement(QStringLiteral("TIME_ORDER"));
    for (const auto &[time, id] : slotTable) {
        xml.writeEmptyElement(QStringLiteral("TIME_SLOT"));
        xml.writeAttribute(QStringLiteral("TIME_SLOT_ID"), QStringLiteral("ts%1").arg(id));
        xml.writeAttribute(QStringLiteral("TIME_VALUE"), QString::number(time));
    }
    xml.writeEndElement();

    int annotationId = 0;
    auto tier = [&](const QString &id, const QString &type, const std::vector<Span> &spans, const QString &participant) {
        xml.writeStartElement(QStringLiteral("TIER"));
        xml.writeAttribute(QStringLiteral("LINGUISTIC_TYPE_REF"), type);
        if (!participant.isEmpty()) {
            xml.writeAttribute(QStringLiteral("ANNOTATOR"), participant);
            xml.writeAttribute(QStringLiteral("PARTICIPANT"), participant);
        }
        xml.writeAttribute(QStringLiteral("TIER_ID"), id);
        for (const Span &s : spans) {
            xml.writeStartElement(QStringLiteral("ANNOTATION"));
            xml.writeStartElement(QStringLiteral("ALIGNABLE_ANNOTATION"));
            xml.writeAttribute(QStringLiteral("ANNOTATION_ID"), QStringLiteral("a%1").arg(++annotationId));
            xml.writeAttribute(QStringLiteral("TIME_SLOT_REF1"), QStringLiteral("ts%1").arg(s.beginSlot));
            xml.writeAttribute(QStringLiteral("TIME_SLOT_REF2"), QStringLiteral("ts%1").arg(s.endSlot));
            xml.writeTextElement(QStringLiteral("ANNOTATION_VALUE"), s.value);
            xml.writeEndElement();
            xml.writeEndElement();
        }
        xml.writeEndElement();
    };
    tier(QStringLiteral("trajectory"), QStringLiteral("trajectory"), trajectorySpans, QString());
    for (const auto &[name, spans] : tiers)
        tier(name, QStringLiteral("failure-segment"), spans, name);

    for (const QString &type : {QStringLiteral("trajectory"), QStringLiteral("failure-segment")}) {
        xml.writeEmptyElement(QStringLiteral("LINGUISTIC_TYPE"));
        xml.writeAttribute(QStringLiteral("GRAPHIC_REFERENCES"), QStringLiteral("false"));
        xml.writeAttribute(QStringLiteral("LINGUISTIC_TYPE_ID"), type);
        xml.writeAttribute(QStringLiteral("TIME_ALIGNABLE"), QStringLiteral("true"));
    }
    xml.writeEndElement();
    xml.writeEndDocument();
    return bytes;
}

} // namespace failurespot
