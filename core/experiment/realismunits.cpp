#include "realismunits.h"
#include "data/notanumber.h"

#include "experiment/realismstatistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>

namespace failurespot {

namespace {


// Rows go into the scatter matrices a block at a time, as in realismstatistics.cpp.
constexpr Eigen::Index kRowsPerBlock = 2048;

// Trajectory lists of the units before any pooling: one per task (ascending task id), or one per
// trajectory when the file has a single task.
std::vector<std::vector<int>> baseUnits(const DatasetArrays &data, bool &byTask)
{
    std::map<int, std::vector<int>> byTaskId;
    for (size_t i = 0; i < data.task.size(); ++i)
        byTaskId[data.task[i]].push_back(int(i));
    std::vector<std::vector<int>> units;
    byTask = byTaskId.size() >= 2;
    if (byTask) {
        for (auto &[task, members] : byTaskId)
            units.push_back(std::move(members));
    } else {
        for (size_t i = 0; i < data.task.size(); ++i)
            units.push_back({int(i)});
    }
    return units;
}

// Units in a seeded random order dealt round-robin into `groups` groups.
std::vector<std::vector<int>> pooledUnits(const std::vector<std::vector<int>> &units, int groups, unsigned seed)
{
    std::vector<int> order(units.size());
    for (size_t i = 0; i < order.size(); ++i)
        order[i] = int(i);
    std::mt19937 rng(seed * 7919u + 101u);
    for (size_t i = order.size(); i > 1; --i) // as experimentsplit's shuffle: the same on every platform
        std::swap(order[i - 1], order[size_t(rng() % unsigned(i))]);
    std::vector<std::vector<int>> pooled(static_cast<size_t>(groups));
    for (size_t k = 0; k < order.size(); ++k) {
        const std::vector<int> &members = units[size_t(order[k])];
        std::vector<int> &group = pooled[k % size_t(groups)];
        group.insert(group.end(), members.begin(), members.end());
    }
    for (std::vector<int> &group : pooled)
        std::sort(group.begin(), group.end());
    return pooled;
}

Eigen::MatrixXd centredRows(const DatasetArrays &data, int trajectory, const Eigen::RowVectorXd &mean)
{
    return data.features.trajectory(trajectory).cast<double>().rowwise() - mean;
}

} // namespace

RealismUnits::RealismUnits(const DatasetArrays &data, unsigned seed, long long maxScatterDoubles)
{
    const RowMatrixXf &x = data.features.rows;
    const Eigen::Index F = x.cols();
    std::vector<std::vector<int>> units = baseUnits(data, m_byTask);
    const long long perUnit = std::max<long long>(1, (long long)F * (long long)F);
    if ((long long)units.size() * perUnit > maxScatterDoubles) {
        units = pooledUnits(units, int(std::max<long long>(2, maxScatterDoubles / perUnit)), seed);
        m_grouped = true;
    }

    Eigen::RowVectorXd mean = Eigen::RowVectorXd::Zero(F);
    for (Eigen::Index r = 0; r < x.rows(); r += kRowsPerBlock)
        mean += x.middleRows(r, std::min(kRowsPerBlock, x.rows() - r)).cast<double>().colwise().sum();
    if (x.rows() > 0)
        mean /= double(x.rows());

    for (std::vector<int> &members : units) {
        Unit u;
        u.trajectories = std::move(members);
        u.sum = Eigen::RowVectorXd::Zero(F);
        // Two passes over the unit's rows, sums first, then squares about the means: a one-pass
        // sum x^2 - n mean^2 cancels where a task sits far from the others.
        std::map<int, TaskPart> parts;
        for (int i : u.trajectories) {
            auto it = parts.try_emplace(data.task[size_t(i)], TaskPart{data.task[size_t(i)], 0.0, Eigen::RowVectorXd::Zero(F), 0.0}).first;
            const Eigen::MatrixXd c = centredRows(data, i, mean);
            it->second.rows += double(c.rows());
            it->second.sum += c.colwise().sum();
        }
        for (const auto &[task, part] : parts) {
            u.rows += part.rows;
            u.sum += part.sum;
        }
        const Eigen::RowVectorXd unitMean = u.rows > 0.0 ? Eigen::RowVectorXd(u.sum / u.rows) : u.sum;
        u.scatter = Eigen::MatrixXd::Zero(F, F);
        Eigen::MatrixXd block(kRowsPerBlock, F);
        Eigen::Index filled = 0;
        auto flush = [&] {
            if (filled > 0)
                u.scatter.selfadjointView<Eigen::Lower>().rankUpdate(block.topRows(filled).transpose());
            filled = 0;
        };
        for (int i : u.trajectories) {
            TaskPart &part = parts.at(data.task[size_t(i)]);
            const Eigen::MatrixXd c = centredRows(data, i, mean);
            part.withinSquares += (c.rowwise() - part.sum / part.rows).squaredNorm();
            for (Eigen::Index r = 0; r < c.rows(); ++r) {
                block.row(filled++) = c.row(r) - unitMean;
                if (filled == kRowsPerBlock)
                    flush();
            }
        }
        flush();
        for (auto &[task, part] : parts)
            u.parts.push_back(std::move(part));
        m_units.push_back(std::move(u));
    }

    for (size_t k = 0; k + 1 < data.features.offsets.size(); ++k)
        m_lag1.push_back(lag1Autocorrelation(data.features.trajectory(int(k))));
    if (actionSideNotApplicable(data).isEmpty())
        m_action = trajectoryActionSides(data);
}

double RealismUnits::taskShare(const std::vector<int> &weights) const
{
    // With every row assigned its task: the between-task sum of squares over the total, both
    // about the resample's pooled mean, from the parts (ANOVA: total = sum over parts of their
    // within squares + rows * |part mean - pooled mean|^2).
    double rows = 0.0;
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(m_units.empty() ? 0 : m_units.front().sum.size());
    std::map<int, std::pair<double, Eigen::RowVectorXd>> byTask;
    for (size_t u = 0; u < m_units.size(); ++u) {
        if (weights[u] == 0)
            continue;
        for (const TaskPart &p : m_units[u].parts) {
            rows += weights[u] * p.rows;
            sum += weights[u] * p.sum;
            auto it = byTask.try_emplace(p.task, 0.0, Eigen::RowVectorXd::Zero(p.sum.size())).first;
            it->second.first += weights[u] * p.rows;
            it->second.second += weights[u] * p.sum;
        }
    }
    if (!(rows > 0.0))
        return kNaN;
    const Eigen::RowVectorXd mean = sum / rows;
    double total = 0.0;
    for (size_t u = 0; u < m_units.size(); ++u)
        for (const TaskPart &p : m_units[u].parts)
            if (weights[u] > 0 && p.rows > 0.0)
                total += weights[u] * (p.withinSquares + p.rows * (p.sum / p.rows - mean).squaredNorm());
    double between = 0.0;
    for (const auto &[task, t] : byTask)
        if (t.first > 0.0)
            between += t.first * (t.second / t.first - mean).squaredNorm();
    return total > 0.0 ? between / total : kNaN;
}

double RealismUnits::effectiveDimension(const std::vector<int> &weights) const
{
    // The resample's scatter about its pooled mean: the units' own scatters plus, per unit,
    // rows * (unit mean - pooled mean)(unit mean - pooled mean)^T.
    const Eigen::Index F = m_units.empty() ? 0 : m_units.front().sum.size();
    double rows = 0.0;
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(F);
    for (size_t u = 0; u < m_units.size(); ++u) {
        rows += weights[u] * m_units[u].rows;
        sum += weights[u] * m_units[u].sum;
    }
    if (rows < 2.0 || F == 0)
        return 0.0;
    const Eigen::RowVectorXd mean = sum / rows;
    Eigen::MatrixXd scatter = Eigen::MatrixXd::Zero(F, F);
    Eigen::MatrixXd offsets = Eigen::MatrixXd::Zero(Eigen::Index(m_units.size()), F);
    for (size_t u = 0; u < m_units.size(); ++u) {
        const Unit &unit = m_units[u];
        if (weights[u] == 0 || !(unit.rows > 0.0))
            continue;
        scatter += double(weights[u]) * unit.scatter;
        offsets.row(Eigen::Index(u)) = std::sqrt(weights[u] * unit.rows) * (unit.sum / unit.rows - mean);
    }
    scatter.selfadjointView<Eigen::Lower>().rankUpdate(offsets.transpose());
    return double(effectiveDimensionOfScatter(scatter));
}

RealismResample RealismUnits::statistics(const std::vector<int> &weights) const
{
    RealismResample r{taskShare(weights), effectiveDimension(weights), kNaN, kNaN, kNaN};
    std::vector<int> trajectories;
    for (size_t u = 0; u < m_units.size(); ++u)
        for (int k = 0; k < weights[u]; ++k)
            trajectories.insert(trajectories.end(), m_units[u].trajectories.begin(), m_units[u].trajectories.end());
    std::vector<double> lag1;
    for (int i : trajectories)
        if (!std::isnan(m_lag1[size_t(i)]))
            lag1.push_back(m_lag1[size_t(i)]);
    r.smoothness = medianOf(std::move(lag1));
    if (!m_action.empty()) {
        const ActionSide a = summariseActionSide(m_action, trajectories);
        r.stacAuroc = a.stacAuroc;
        r.meanRatio = a.meanRatio;
    }
    return r;
}

} // namespace failurespot
