#pragma once

#include <Eigen/Core>
#include <QString>

namespace failurespot {

// What the score panel draws for one trajectory; x is the timestamp index t = 0 .. T-1.
// Empty vectors mean "not available" (no model yet, no signals): that curve is hidden.
struct TrajectoryCurves
{
    QString key;
    int length = 0;              // T
    Eigen::VectorXf scores;      // the detector's score: p_t, or s_t = sum p for SAFE-MLP
    QString scoreName = QStringLiteral("p(t)"); // the legend says which score is drawn
    Eigen::VectorXf band;        // b_alpha(t)
    Eigen::VectorXf pseudoLabel; // weak pseudo-label in [0, 1]
    int detectedOnset = -1;      // tau_alpha, first t with score >= b_alpha(t); -1 = none
    double alpha = 0.1;
};

} // namespace failurespot
