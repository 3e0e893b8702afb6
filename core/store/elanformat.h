#pragma once

#include "labelexport.h"

namespace failurespot {

// Milliseconds per timestamp on the ELAN timeline. The datasets carry no frame or policy rate
// today, so one timestamp is drawn as 100 ms (docs/labels.md); a known rate would replace it.
constexpr int kElanMsPerTimestamp = 100;

// An ELAN annotation document (EAF 3.0). The set's trajectories lie end to end on one timeline
// (tier "trajectory" names each span); every annotator has a tier with one annotation per
// failure segment, valued with the outcome ("failure" or "recovered").
QByteArray elanDocument(const LabelSet &labels, int msPerTimestamp = kElanMsPerTimestamp);

} // namespace failurespot
