#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <vector>

namespace failurespot {

// The metrics the summaries are computed for, as "<group>.<metric>" keys of a curve point; the
// first decides the winner (docs/method.md, "Learning curves").
const QStringList &learningCurveSummaryMetrics();

// Trapezoid area under (labels, values) divided by the labels' range: the mean level of the
// curve, in the metric's unit. NaN when a value is NaN or there are fewer than two points.
double normalisedArea(const std::vector<double> &labels, const std::vector<double> &values);

// The first labels at which the curve reaches `target`, -1 when it never does.
double labelsToReach(const std::vector<double> &labels, const std::vector<double> &values, double target);

// Two-sided exact sign test over the non-tied pairs: P(|wins - n/2| >= observed) under p = 1/2.
double signTestPValue(int wins, int losses);

// a - b paired by index (seeds); NaN pairs are left out. The interval is a percentile
// bootstrap of the mean difference (10 000 resamples, seeded, so reproducible).
struct PairedDifference
{
    int pairs = 0, wins = 0, losses = 0, ties = 0;
    double mean = 0.0, low = 0.0, high = 0.0, pValue = 1.0;
};
PairedDifference pairedDifference(const std::vector<double> &a, const std::vector<double> &b, unsigned seed = 0);

// Half-width of the 95 % t-interval of the mean of `values` (NaN left out; NaN below two).
double confidenceHalfWidth(const std::vector<double> &values);

// Adds to every dataset/start of runLearningCurves' results: "mean" and "ci95" per strategy
// and metric (per round), and "summary" per strategy (area per seed, labels to 95 % of
// random's full-budget value per seed and their ratio to random's, the paired difference to
// random); and at the top "winner" per start (docs/method.md states the rule).
void summariseLearningCurves(QJsonObject &results);

} // namespace failurespot
