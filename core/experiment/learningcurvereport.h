#pragma once

#include <QJsonObject>
#include <QStringList>

#include <map>
#include <vector>

namespace failurespot {

// Per start: the strategy with the highest mean area (the first summary metric) on the most
// datasets among those never worse than random beyond the interval (the paired bootstrap's
// upper end below 0), ties to the higher mean area over the datasets; the oracle never counts.
// `summaries` holds one "summary" object per dataset, `datasets` their names in that order.
QJsonObject learningCurveWinners(const std::map<QString, std::vector<QJsonObject>> &summaries,
                                 const std::map<QString, QStringList> &datasets);

// The summary tables and the winners as markdown (AUROCs in percent).
QString learningCurveMarkdown(const QJsonObject &results);

} // namespace failurespot
