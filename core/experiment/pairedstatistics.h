#pragma once

#include <vector>

namespace failurespot {

// The finite entries of `values`, in order: what the statistics are computed on, NaN marking a
// value that is undefined (an AUROC without both classes, a seed that did not finish).
std::vector<double> finiteValues(const std::vector<double> &values);

// Two-sided p-value of the paired t-test on `differences` (NaN left out): t = mean / (sd / sqrt(n))
// with n - 1 degrees of freedom. 1 with fewer than two values; 0 when every difference is the
// same nonzero value (sd = 0).
double pairedTTestPValue(const std::vector<double> &differences);

// P(|T| >= |t|) for Student's t with `df` degrees of freedom (regularised incomplete beta).
double studentTwoSidedP(double t, double df);

// Holm's step-down adjustment of `p` (a family of comparisons): sorted ascending, the k-th
// smallest (1-based) becomes max over j <= k of min(1, (m - j + 1) p_(j)); returned in the
// input's order. NaN entries are left NaN and do not count in m.
std::vector<double> holmAdjust(const std::vector<double> &p);

} // namespace failurespot
