#pragma once

#include <QJsonObject>
#include <QString>

namespace failurespot {

// cells: dataset -> method -> seed -> cell (as the runner stores them). Returns
// {"datasets": {dataset: {method: {"applicable", "note", "metrics": {key: {mean, std, values}},
// "unseen_alphas": [...], "seen_alphas": [...]}}}, "seeds": n}.
QJsonObject aggregateResults(const QJsonObject &cells, int seeds);

// Markdown in the layout of the paper's Table 1 (overall), Table 2 (ablation) and the
// data-scaling grid; the best value of each column bold, the second underlined.
QString renderTables(const QJsonObject &results, const QString &table);

} // namespace failurespot
