#pragma once

#include <vector>

namespace failurespot {

// Area under the ROC curve of `scores` for binary `labels` (1 = positive), ties counted half,
// as scikit-learn's roc_auc_score. Returns NaN when only one class is present; callers that
// need an error check for that first.
double auroc(const std::vector<double> &scores, const std::vector<int> &labels);

} // namespace failurespot
