#pragma once

// The model's enums as Qt Test data columns, declared once for the suites of this folder: a
// suite bundle (tests/bundle/suitebundle.h) compiles them together, where a second declaration
// would be a redefinition.

#include "model/detectorconfig.h"
#include "model/loss.h"

#include <QMetaType>

Q_DECLARE_METATYPE(failurespot::DetectorKind)
Q_DECLARE_METATYPE(failurespot::LabelSource)
