#include "modelsummary.h"

#include "workbenchsession.h"

#include "actionregistry.h"

#include "store/annotation.h"
#include "store/failuretaxonomy.h"

#include <QAction>
#include <QCoreApplication>

#include <algorithm>

namespace failurespot {

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("ModelSummary", text);
}

} // namespace

QString heldOutDescription(const WorkbenchSession &session)
{
    const WorkbenchSplit &split = session.split();
    QString text = tr("Queue: %1 trajectories. Held out (never trained on): %2 for validation, %3 for evaluation.")
                       .arg(split.pool.size())
                       .arg(split.validation.size())
                       .arg(split.evaluation.size());
    if (const auto model = session.model())
        text += QLatin1Char(' ') + tr("Band %1. AUROC on %2 evaluation trajectories from %3.")
                                       .arg(model->bandNote)
                                       .arg(model->evaluated)
                                       .arg(model->evaluationSource);
    return text;
}

QString modeDiscoverySummary(const WorkbenchModel &model, const FailureTaxonomy &taxonomy)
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
