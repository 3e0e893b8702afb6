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

QString trajectories(int n)
{
    return n == 1 ? tr("1 trajectory") : tr("%1 trajectories").arg(n);
}

QString signedValue(double v)
{
    return std::isfinite(v) ? QString::asprintf("%+.2f", v).replace(u'-', QChar(0x2212)) : QStringLiteral("\u2013");
}

} // namespace

QString description(const FeatureOverview &overview, const QStringList &fields)
{
    const PrincipalComponents &pc = overview.components;
    const QString source = fields.isEmpty() ? tr("the policy's features") : fields.join(QStringLiteral(" + "));
    const QString dimension = overview.standardizedColumns ? tr("%1-d, each standardized").arg(pc.dimension()) : tr("%1-d").arg(pc.dimension());
    return tr("PC1\u2013%1 of %2 (%3): %4 % of the variance \u00b7 fitted on %5 steps of %6")
        .arg(pc.count())
        .arg(source, dimension)
        .arg(100.0 * pc.explainedByFirst(pc.count()), 0, 'f', 0)
        .arg(pc.sampleCount)
        .arg(trajectories(overview.sampledTrajectories));
}

QString explanation(const FeatureOverview &overview, const QStringList &fields)
{
    const QString source = fields.isEmpty() ? tr("the policy's hidden states (vla/features)")
                                            : tr("the file's per-step fields (%1), as the detector reads them").arg(fields.join(QStringLiteral(", ")));
    return tr("Principal components of %1, fitted once for this dataset on %2 steps sampled from %3, so every trajectory "
              "is drawn on the same axes. Heatmap and lines: standard deviations from the dataset's mean.")
        .arg(source)
        .arg(overview.components.sampleCount)
        .arg(trajectories(overview.sampledTrajectories));
}

QString swatch(const QPen &pen)
{
    const QString glyph = pen.style() == Qt::SolidLine ? QStringLiteral("\u2501\u2501") : QStringLiteral("\u254d\u254d");
    return QStringLiteral("<span style=\"color:%1\">%2</span>").arg(pen.color().name(), glyph);
}

QString readout(const FeatureOverview &overview, const FeatureTrack &, const std::vector<ComponentPlotView::Line> &lines, int t)
{
    QStringList parts{tr("t %1").arg(t)};
    for (const ComponentPlotView::Line &line : lines)
        if (t < line.values.size() && !overview.signalNames.contains(line.name))
            parts << QStringLiteral("%1 %2 <b>%3</b>").arg(swatch(line.pen), line.name.toHtmlEscaped(), signedValue(line.values[t]));
    return parts.join(QStringLiteral("&nbsp;&nbsp; "));
}

QString signalValue(const FeatureTrack &track, int signal, int t)
{
    if (signal < 0 || signal >= int(track.signals.size()) || t < 0 || t >= track.signals[size_t(signal)].size())
        return {};
    const float v = track.signals[size_t(signal)][t];
    return std::isfinite(v) ? QString::number(double(v), 'g', 3) : QStringLiteral("\u2013");
}

} // namespace failurespot::featuretext
