#include "functionalband.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

namespace failurespot {

QString bandQuantileName(BandQuantile q)
{
    return q == BandQuantile::Linear ? QStringLiteral("linear") : QStringLiteral("rank");
}

bool parseBandQuantile(const QString &name, BandQuantile &q)
{
    if (name == QLatin1String("linear"))
        q = BandQuantile::Linear;
    else if (name == QLatin1String("rank"))
        q = BandQuantile::Rank;
    else
        return false;
    return true;
}

const std::vector<double> &standardAlphas()
{
    static const std::vector<double> alphas = {0.02, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.6, 0.7, 0.8, 0.9};
    return alphas;
}

double linearQuantile(std::vector<double> values, double q)
{
    std::sort(values.begin(), values.end());
    const double position = q * double(values.size() - 1);
    const size_t lower = size_t(std::floor(position));
    const size_t upper = std::min(lower + 1, values.size() - 1);
    return values[lower] + (position - double(lower)) * (values[upper] - values[lower]);
}

double ConformalBand::at(int t) const
{
    if (band.size() == 0)
        return std::numeric_limits<double>::infinity();
    return band[std::clamp<Eigen::Index>(t, 0, band.size() - 1)];
}

int ConformalBand::firstAlarm(const Eigen::Ref<const Eigen::VectorXf> &p) const
{
    for (Eigen::Index t = 0; t < p.size(); ++t)
        if (double(p[t]) >= at(int(t)))
            return int(t);
    return -1;
}

namespace {

Eigen::VectorXd padded(const Eigen::VectorXf &curve, int length)
{
    Eigen::VectorXd out(length);
    for (int t = 0; t < length; ++t)
        out[t] = curve[std::min<Eigen::Index>(t, curve.size() - 1)];
    return out;
}

} // namespace

ConformalBand calibrateBand(const std::vector<Eigen::VectorXf> &curves, double alpha, BandQuantile quantile,
                            unsigned seed, int longest)
{
    if (curves.size() < 4)
        throw std::invalid_argument("the conformal band needs at least 4 successful calibration trajectories, got " +
                                    std::to_string(curves.size()));
    if (!(alpha > 0.0 && alpha < 1.0))
        throw std::invalid_argument("alpha must lie in (0, 1)");
    int length = longest;
    for (const Eigen::VectorXf &c : curves) {
        if (c.size() == 0)
            throw std::invalid_argument("a calibration score curve is empty");
        length = std::max(length, int(c.size()));
    }
    ConformalBand b;
    b.alpha = alpha;
    b.quantile = quantile;
    b.seed = seed;

    // 2. Seeded shuffle (Fisher-Yates on mt19937, so the split is the same on every platform),
    //    the first int(0.3 n) are Y1.
    const int n = int(curves.size());
    std::vector<int> order(static_cast<size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    std::mt19937 rng(seed);
    for (int i = n - 1; i > 0; --i)
        std::swap(order[size_t(i)], order[size_t(rng() % unsigned(i + 1))]);
    const int n1 = int(0.3 * n);
    b.y1.assign(order.begin(), order.begin() + n1);
    b.y2.assign(order.begin() + n1, order.end());

    std::vector<Eigen::VectorXd> y1, y2;
    for (int i : b.y1)
        y1.push_back(padded(curves[size_t(i)], length));
    for (int i : b.y2)
        y2.push_back(padded(curves[size_t(i)], length));

    // 3. mu and the alpha-max modulation sigma.
    b.mu = Eigen::VectorXd::Zero(length);
    for (const auto &y : y1)
        b.mu += y;
    b.mu /= double(y1.size());
    const int m = int(y1.size());
    std::vector<Eigen::VectorXd> r;
    std::vector<double> sup;
    for (const auto &y : y1) {
        r.push_back((y - b.mu).cwiseAbs());
        sup.push_back(r.back().maxCoeff());
    }
    const int k = int(std::ceil((m + 1) * (1.0 - alpha)));
    b.sigma = Eigen::VectorXd::Zero(length);
    if (k > m) {
        for (const auto &rj : r)
            b.sigma = b.sigma.cwiseMax(rj);
    } else {
        std::vector<double> sorted = sup;
        std::sort(sorted.begin(), sorted.end());
        const double gamma = sorted[size_t(k - 1)];
        for (size_t j = 0; j < r.size(); ++j)
            if (sup[j] <= gamma) // ties included
                b.sigma = b.sigma.cwiseMax(r[j]);
    }
    b.sigma.array() += 1e-8;

    // 4. Signed one-sided scores over Y2.
    std::vector<double> scores;
    for (const auto &y : y2)
        scores.push_back(((y - b.mu).array() / b.sigma.array()).maxCoeff());
    b.scores = Eigen::Map<const Eigen::VectorXd>(scores.data(), Eigen::Index(scores.size()));

    // 5. Width.
    if (quantile == BandQuantile::Linear) {
        b.h = linearQuantile(scores, 1.0 - alpha);
    } else {
        const int n2 = int(scores.size());
        const int rank = int(std::ceil((n2 + 1) * (1.0 - alpha)));
        std::vector<double> sorted = scores;
        std::sort(sorted.begin(), sorted.end());
        b.h = rank > n2 ? std::numeric_limits<double>::infinity() : sorted[size_t(rank - 1)];
    }
    // 6. The band.
    b.band = b.mu + b.h * b.sigma;
    if (std::isinf(b.h))
        b.band.setConstant(std::numeric_limits<double>::infinity());
    return b;
}

} // namespace failurespot
