#include "featuretext.h"

#include "data/featureoverview.h"

#include <QCoreApplication>

#include <cmath>

namespace failurespot::featuretext {

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("FeaturesPanel", text);
}

QString swatch(const QPen &pen)
{
    const QString glyph = pen.style() == Qt::SolidLine ? QStringLiteral("\u2501\u2501") : QStringLiteral("\u254d\u254d");
    return QStringLiteral("<span style=\"color:%1\">%2</span>").arg(pen.color().name(), glyph);
}

QString signedValue(double v)
{
    return std::isfinite(v) ? QString::asprintf("%+.2f", v).replace(u'-', QChar(0x2212)) : QStringLiteral("\u2013");
}

} // namespace

QString description(const FeatureOverview &overview, const QStringList &fields)
{
    const PrincipalComponents &pc = overview.components;
    const QString source = fields.isEmpty() ? tr("vla/features") : fields.join(QStringLiteral(" + "));
    return tr("PC1\u2013%1 of %2 (%3-d): %4 % of the variance \u00b7 fitted on %5 steps of %6 trajectories")
        .arg(pc.count())
        .arg(source)
        .arg(pc.dimension())
        .arg(100.0 * pc.explainedByFirst(pc.count()), 0, 'f', 0)
        .arg(pc.sampleCount)
        .arg(overview.sampledTrajectories);
}

QString explanation(const FeatureOverview &overview, const QStringList &fields)
{
    const QString source = fields.isEmpty() ? tr("the policy's hidden states (vla/features)")
                                            : tr("the file's per-step fields (%1), as the detector reads them").arg(fields.join(QStringLiteral(", ")));
    return tr("Principal components of %1, fitted once for this dataset on %2 steps sampled from %3 trajectories, so every "
              "trajectory is drawn on the same axes. Heatmap and lines: standard deviations from the dataset's mean.")
        .arg(source)
        .arg(overview.components.sampleCount)
        .arg(overview.sampledTrajectories);
}

QString readout(const FeatureOverview &overview, const FeatureTrack &track, const std::vector<ComponentPlotView::Line> &lines, int t)
{
    QStringList parts{tr("t %1").arg(t)};
    for (const ComponentPlotView::Line &line : lines) {
        if (t >= line.values.size())
            continue;
        const int s = int(overview.signalNames.indexOf(line.name));
        // A signal in its own units (a count, a norm): its height on the plot already shows the
        // standardized value, and the line is short of room.
        const QString value = s >= 0 ? QString::number(double(track.signals[size_t(s)][t]), 'g', 3) : signedValue(line.values[t]);
        parts << QStringLiteral("%1 %2 <b>%3</b>").arg(swatch(line.pen), line.name.toHtmlEscaped(), value);
    }
    return parts.join(QStringLiteral("&nbsp;&nbsp; "));
}

} // namespace failurespot::featuretext
