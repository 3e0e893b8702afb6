#include "modelsummary.h"

#include "workbenchsession.h"

#include "actionregistry.h"

#include "data/rolloutdataset.h"
#include "store/annotation.h"
#include "store/failuretaxonomy.h"

#include <QAction>
#include <QCoreApplication>

#include <QStringList>

#include <algorithm>
#include <cmath>

namespace failurespot {

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("ModelSummary", text);
}

} // namespace

namespace {

QString interval(const Estimate &e)
{
    return tr("%1 [%2, %3]")
        .arg(e.value, 0, 'f', 2)
        .arg(std::isfinite(e.low) ? QString::number(e.low, 'f', 2) : QStringLiteral("?"),
             std::isfinite(e.high) ? QString::number(e.high, 'f', 2) : QStringLiteral("?"));
}

QString share(const Estimate &e, const QString &of)
{
    return e.defined() ? tr("%1, n = %2 %3").arg(interval(e)).arg(e.n).arg(of) : tr("— (n = 0 %1)").arg(of);
}

} // namespace

QString estimatesDescription(const WorkbenchSession &session)
{
    const AuditSet &audit = session.audit();
    QStringList lines;
    lines << tr("Audit: %1 of the %2 trajectories (share %3 %), drawn at random, never trained on.")
                 .arg(audit.members.size())
                 .arg(session.dataset()->size())
                 .arg(qRound(100 * audit.share));
    const auto model = session.model();
    if (!model)
        return lines.join(QStringLiteral("<br>"));
    const AuditEstimates &e = model->estimates;
    QString auroc;
    if (e.timestampAuroc.defined())
        auroc = tr("%1, n = %2 trajectories").arg(interval(e.timestampAuroc)).arg(e.timestampAuroc.n);
    else if (e.members < kMinimumAuditLabels)
        auroc = tr("needs %1 audit trajectories and the audit set has %2: raise the audit share (Preferences > Labeling)")
                    .arg(kMinimumAuditLabels)
                    .arg(e.members);
    else if (e.neededForAuroc > 0 && e.labeled < kMinimumAuditLabels)
        auroc = tr("needs %1 more audit label(s)").arg(e.neededForAuroc);
    else
        auroc = tr("not yet");
    lines << tr("<b>Audit estimates</b> (%1 of %2 labeled; 95 % intervals): timestamp AUROC %3.")
                 .arg(e.labeled)
                 .arg(e.members)
                 .arg(auroc);
    if (model->band)
        lines << tr("Alarms (alpha %1): precision %2; recall %3.")
                     .arg(model->band->alpha)
                     .arg(share(e.alarms.precision, tr("alarms")), share(e.alarms.recall, tr("failures")));
    else
        lines << tr("No alarm estimates, %1.").arg(model->bandNote.toHtmlEscaped());
    if (!e.note.isEmpty())
        lines << tr("Not yet: %1.").arg(e.note.toHtmlEscaped());
    lines << model->stopping.sentence.toHtmlEscaped();
    if (!model->banditShares.isEmpty())
        lines << tr("Order auto%1; shares: %2.") // the arm ranks a loaded version's round too
                     .arg(tr(", this round %1").arg(strategyName(model->ranking.arm)),
                          model->banditShares.toHtmlEscaped());
    if (model->truth.trajectories > 0)
        lines << tr("The file's own ground truth (not used by the estimates): timestamp AUROC %1 over the %2 trajectories "
                    "not trained on.")
                     .arg(model->truth.timestampAuroc, 0, 'f', 2)
                     .arg(model->truth.trajectories);
    return lines.join(QStringLiteral("<br>"));
}

QString modeDiscoverySummary(const RoundModel &model, const FailureTaxonomy &taxonomy)
{
    const ModeDiscovery &d = model.modes;
    QStringList clusters;
    for (int k = 0; k < d.clustering.k; ++k)
        clusters << tr("%1 (%2)")
                        .arg(taxonomy.displayName(d.clustering.names[size_t(k)]))
                        .arg(std::count(d.clustering.assignment.begin(), d.clustering.assignment.end(), k));
    QString summary = tr("%1 failures in %2 clusters: %3.").arg(d.trajectories.size()).arg(d.clustering.k).arg(clusters.join(QStringLiteral(", ")));
    if (d.tagged > 0)
        summary += QLatin1Char(' ') + tr("Against %1 tags: purity %2, ARI %3.").arg(d.tagged).arg(d.purity, 0, 'f', 2).arg(d.adjustedRand, 0, 'f', 2);
    summary += QLatin1Char(' ') + (model.perModeNote.isEmpty() ? tr("Per mode, on trajectories the model was not tuned on:") : model.perModeNote);
    return summary;
}

QString shortcutsHtml(const ActionRegistry &registry)
{
    QString html = QStringLiteral("<table cellspacing='0' cellpadding='3'>");
    QString category;
    for (const QString &id : registry.ids()) {
        if (registry.category(id) != category) {
            category = registry.category(id);
            html += QStringLiteral("<tr><td colspan='2'><b>%1</b></td></tr>").arg(category.toHtmlEscaped());
        }
        QStringList keys;
        for (const QKeySequence &k : registry.action(id)->shortcuts())
            keys << k.toString(QKeySequence::NativeText);
        html += QStringLiteral("<tr><td>%1</td><td><tt>%2</tt></td></tr>")
                    .arg(registry.action(id)->text().remove(QLatin1Char('&')).toHtmlEscaped(), keys.join(QStringLiteral(", ")).toHtmlEscaped());
    }
    return html + QStringLiteral("</table><p>Change them in Edit > Preferences.</p>");
}

} // namespace failurespot
