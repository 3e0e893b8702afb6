#include "pairedstatistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace failurespot {

namespace {

// Continued fraction of the regularised incomplete beta (modified Lentz), for x < (a+1)/(a+b+2).
double betaContinuedFraction(double a, double b, double x)
{
    constexpr double tiny = 1e-300, eps = 1e-15;
    double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
    d = 1.0 / (std::abs(d) < tiny ? tiny : d);
    double h = d;
    for (int m = 1; m <= 300; ++m) {
        const double m2 = 2.0 * m;
        double aa = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
        d = 1.0 + aa * d;
        d = 1.0 / (std::abs(d) < tiny ? tiny : d);
        c = 1.0 + aa / c;
        c = std::abs(c) < tiny ? tiny : c;
        h *= d * c;
        aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
        d = 1.0 + aa * d;
        d = 1.0 / (std::abs(d) < tiny ? tiny : d);
        c = 1.0 + aa / c;
        c = std::abs(c) < tiny ? tiny : c;
        const double step = d * c;
        h *= step;
        if (std::abs(step - 1.0) < eps)
            break;
    }
    return h;
}

double regularisedBeta(double a, double b, double x)
{
    if (x <= 0.0)
        return 0.0;
    if (x >= 1.0)
        return 1.0;
    const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log(1.0 - x));
    if (x < (a + 1.0) / (a + b + 2.0))
        return front * betaContinuedFraction(a, b, x) / a;
    return 1.0 - front * betaContinuedFraction(b, a, 1.0 - x) / b;
}

} // namespace

double studentTwoSidedP(double t, double df)
{
    if (!std::isfinite(t))
        return std::isnan(t) ? std::nan("") : 0.0;
    return std::clamp(regularisedBeta(df / 2.0, 0.5, df / (df + t * t)), 0.0, 1.0);
}

std::vector<double> finiteValues(const std::vector<double> &values)
{
    std::vector<double> finite;
    for (double x : values)
        if (std::isfinite(x))
            finite.push_back(x);
    return finite;
}

double pairedTTestPValue(const std::vector<double> &differences)
{
    const std::vector<double> d = finiteValues(differences);
    if (d.size() < 2)
        return 1.0;
    const double n = double(d.size());
    const double mean = std::accumulate(d.begin(), d.end(), 0.0) / n;
    double ss = 0.0;
    for (double x : d)
        ss += (x - mean) * (x - mean);
    const double sd = std::sqrt(ss / (n - 1.0));
    if (!(sd > 0.0))
        return mean == 0.0 ? 1.0 : 0.0;
    return studentTwoSidedP(mean / (sd / std::sqrt(n)), n - 1.0);
}

std::vector<double> holmAdjust(const std::vector<double> &p)
{
    std::vector<size_t> order;
    for (size_t k = 0; k < p.size(); ++k)
        if (std::isfinite(p[k]))
            order.push_back(k);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return p[a] < p[b]; });
    std::vector<double> adjusted(p.size(), std::nan(""));
    const double m = double(order.size());
    double running = 0.0;
    for (size_t j = 0; j < order.size(); ++j) {
        running = std::max(running, std::min(1.0, (m - double(j)) * p[order[j]]));
        adjusted[order[j]] = running;
    }
    return adjusted;
}

} // namespace failurespot
