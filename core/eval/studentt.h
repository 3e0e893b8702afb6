#pragma once

namespace failurespot {

// Student's t quantile at 0.975 (two-sided 95 %) for `degreesOfFreedom` >= 1: the table for
// 1..30, the normal's 1.96 above. One table for the t-intervals of the learning curves and
// realism and for the audit estimate's expanded bootstrap.
double studentT975(int degreesOfFreedom);

} // namespace failurespot
