#pragma once

#include "componentplotview.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace failurespot {

struct FeatureOverview;
struct FeatureTrack;

// The features view's words: what it draws (a header line and the sentences behind it) and
// the values at the cursor. `fields` is DatasetInfo::featureFields (empty: vla/features).
namespace featuretext {

// "PC1–8 of vla/features (1024-d): 80 % of the variance · fitted on 982 steps of 50 trajectories"
QString description(const FeatureOverview &overview, const QStringList &fields);
QString explanation(const FeatureOverview &overview, const QStringList &fields);
// Rich text: "t 12   ━ PC1 <b>+1.20</b>   ━ PC2 ...   ╍ chunk_mse <b>0.031</b>", each line
// with its colour; a named signal in its own units, components in standard deviations.
QString readout(const FeatureOverview &overview, const FeatureTrack &track, const std::vector<ComponentPlotView::Line> &lines, int t);

} // namespace featuretext
} // namespace failurespot
