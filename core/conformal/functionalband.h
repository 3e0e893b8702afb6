#pragma once

#include <Eigen/Core>
#include <QString>

#include <vector>

namespace failurespot {

enum class BandQuantile {
    Linear, // the (1 - alpha) quantile of R with linear interpolation: SAFE's choice, used by the experiments
    Rank,   // the ceil((n2 + 1)(1 - alpha))-th smallest R: the finite-sample conformal guarantee
};

QString bandQuantileName(BandQuantile q);
bool parseBandQuantile(const QString &name, BandQuantile &q);

// The method's 15 significance levels.
const std::vector<double> &standardAlphas();

// A one-sided functional conformal band b(t) = mu(t) + h sigma(t), calibrated on score curves
// of successful held-out trajectories (docs/method.md, "Conformal band").
struct ConformalBand
{
    double alpha = 0.1;
    BandQuantile quantile = BandQuantile::Rank;
    unsigned seed = 0;
    std::vector<int> y1, y2;  // calibration indices in each half (after the seeded shuffle)
    Eigen::VectorXd mu, sigma, scores; // scores: R_i of Y2, in y2 order
    double h = 0.0;           // +inf when the rank exceeds n2 (no alarm can be raised)
    Eigen::VectorXd band;     // length L (the longest curve)

    // b(t); beyond the calibrated length the last value holds (as curves are padded).
    double at(int t) const;
    // First t with p_t >= b(t), or -1.
    int firstAlarm(const Eigen::Ref<const Eigen::VectorXf> &p) const;
};

// curves: calibration success curves; `longest` the length L to pad to (at least the longest
// calibration curve; pass the longest test curve too, as SAFE pads both). Throws
// std::invalid_argument with a clear message for fewer than 4 curves, an alpha outside (0, 1),
// or an empty curve.
ConformalBand calibrateBand(const std::vector<Eigen::VectorXf> &curves, double alpha, BandQuantile quantile,
                            unsigned seed, int longest = 0);

// Numpy's default percentile: linear interpolation between order statistics, q in [0, 1].
double linearQuantile(std::vector<double> values, double q);

} // namespace failurespot
