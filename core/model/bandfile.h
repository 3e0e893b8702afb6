#pragma once

#include "conformal/functionalband.h"

#include <QString>

namespace failurespot {

// Reads a calibrated band written by `failurespot-cli band --explain FILE.json` (its "band"
// array b(t) and "alpha"; "h" may be "inf", then no step alarms). Only what alarms need is
// filled: alpha, h, band. Throws DataError naming the file and the field for a missing file,
// malformed JSON, or a band that is empty or not all numbers.
ConformalBand readBandFile(const QString &path);

} // namespace failurespot
