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
// Rich text: "t 12   ━ PC1 <b>+1.20</b>   ━ PC2 ...", each component with its colour, in
// standard deviations (named signals among `lines` are left to signalValue).
QString readout(const FeatureOverview &overview, const FeatureTrack &track, const std::vector<ComponentPlotView::Line> &lines, int t);
// Named signal `signal` of the track at t in its own units (a count, a norm), "" for none.
QString signalValue(const FeatureTrack &track, int signal, int t);
// A short stroke in the pen's colour and dash, for a legend in rich text.
QString swatch(const QPen &pen);

} // namespace featuretext
} // namespace failurespot
