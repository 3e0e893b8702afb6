#include "tasknormalizer.h"

#include <Eigen/Eigenvalues>
#include <QJsonArray>

#include <cmath>
#include <stdexcept>

namespace failurespot {

namespace {

void mergeInto(TaskStatistics &into, const TaskStatistics &batch, bool withComoment)
{
    if (batch.count == 0)
        return;
    if (into.count == 0) {
        into = batch;
        return;
    }
    // Chan et al.'s pairwise update: exact for any split of the rows into batches.
    const double n = double(into.count + batch.count);
    const Eigen::VectorXd delta = batch.mean - into.mean;
    const double w = double(into.count) * double(batch.count) / n;
    into.m2 += batch.m2 + w * delta.cwiseProduct(delta);
    if (withComoment)
        into.comoment += batch.comoment + w * delta * delta.transpose();
    into.mean += delta * (double(batch.count) / n);
    into.count += batch.count;
}

QJsonArray normalizerArray(const double *values, Eigen::Index n)
{
    QJsonArray a;
    for (Eigen::Index i = 0; i < n; ++i)
        a.append(values[i]);
    return a;
}

Eigen::VectorXd normalizerVector(const QJsonObject &json, const QString &field, Eigen::Index n)
{
    const QJsonArray a = json.value(field).toArray();
    if (a.size() != n)
        throw std::invalid_argument(QStringLiteral("task normaliser: '%1' has %2 values, expected %3").arg(field).arg(a.size()).arg(n).toStdString());
    Eigen::VectorXd v(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        if (!a[int(i)].isDouble())
            throw std::invalid_argument(QStringLiteral("task normaliser: '%1'[%2] is not a number").arg(field).arg(i).toStdString());
        v[i] = a[int(i)].toDouble();
    }
    return v;
}

QJsonObject statisticsJson(const TaskStatistics &s)
{
    QJsonObject o{{QStringLiteral("count"), double(s.count)}};
    if (s.count == 0)
        return o;
    o.insert(QStringLiteral("mean"), normalizerArray(s.mean.data(), s.mean.size()));
    o.insert(QStringLiteral("m2"), normalizerArray(s.m2.data(), s.m2.size()));
    if (s.comoment.size() > 0)
        o.insert(QStringLiteral("comoment"), normalizerArray(s.comoment.data(), s.comoment.size()));
    return o;
}

TaskStatistics statisticsFromJson(const QJsonObject &o, int width, bool withComoment)
{
    TaskStatistics s;
    s.count = (long long)(o.value(QStringLiteral("count")).toDouble(-1));
    if (s.count < 0)
        throw std::invalid_argument("task normaliser: a task has no 'count'");
    if (s.count == 0)
        return s;
    s.mean = normalizerVector(o, QStringLiteral("mean"), width);
    s.m2 = normalizerVector(o, QStringLiteral("m2"), width);
    if (withComoment)
        s.comoment = normalizerVector(o, QStringLiteral("comoment"), Eigen::Index(width) * width).reshaped(width, width);
    return s;
}

} // namespace

QString taskNormalizationName(TaskNormalization mode)
{
    switch (mode) {
    case TaskNormalization::Centre: return QStringLiteral("centre");
    case TaskNormalization::Standardise: return QStringLiteral("standardise");
    case TaskNormalization::Whiten: return QStringLiteral("whiten");
    }
    return {};
}

TaskNormalization taskNormalizationFromName(const QString &name)
{
    for (TaskNormalization m : {TaskNormalization::Centre, TaskNormalization::Standardise, TaskNormalization::Whiten})
        if (name == taskNormalizationName(m))
            return m;
    throw std::invalid_argument(QStringLiteral("task normaliser: unknown mode '%1' (centre, standardise, whiten)").arg(name).toStdString());
}

TaskNormalizer::TaskNormalizer(int width, const Options &options) : m_width(width), m_options(options)
{
    if (width <= 0)
        throw std::invalid_argument("task normaliser: the width must be positive");
}

void TaskNormalizer::observe(const QString &task, const Eigen::Ref<const RowMatrixXf> &rows)
{
    if (rows.cols() != m_width)
        throw std::invalid_argument(QStringLiteral("task normaliser: task '%1' rows have %2 columns, expected %3")
                                        .arg(task).arg(rows.cols()).arg(m_width).toStdString());
    if (rows.rows() == 0)
        return;
    if (!rows.allFinite())
        throw std::invalid_argument(QStringLiteral("task normaliser: task '%1' rows hold a non-finite value").arg(task).toStdString());
    const bool whiten = m_options.mode == TaskNormalization::Whiten;
    const Eigen::MatrixXd x = rows.cast<double>();
    TaskStatistics batch;
    batch.count = x.rows();
    batch.mean = x.colwise().mean().transpose();
    const Eigen::MatrixXd centred = x.rowwise() - batch.mean.transpose();
    batch.m2 = centred.cwiseProduct(centred).colwise().sum().transpose();
    if (whiten)
        batch.comoment = centred.transpose() * centred;
    mergeInto(m_tasks[task], batch, whiten);
    mergeInto(m_pooled, batch, whiten);
    m_finalized = false;
}

TaskNormalizer::Transform TaskNormalizer::makeTransform(const TaskStatistics &s) const
{
    Transform t;
    t.mean = s.mean.transpose().cast<float>();
    const double n = double(std::max<long long>(s.count - 1, 1));
    const Eigen::VectorXd variance = (s.m2 / n).cwiseMax(m_options.varianceFloor);
    switch (m_options.mode) {
    case TaskNormalization::Centre:
        t.scale = Eigen::RowVectorXf::Ones(m_width);
        break;
    case TaskNormalization::Standardise:
        t.scale = variance.cwiseSqrt().cwiseInverse().transpose().cast<float>();
        break;
    case TaskNormalization::Whiten: {
        // A task's few hundred rows leave a 1024-d covariance singular: shrink toward its
        // diagonal, then ZCA (C^-1/2), which keeps the axes and so stays comparable across tasks.
        Eigen::MatrixXd c = s.comoment / n;
        c = (1.0 - m_options.shrinkage) * c;
        c.diagonal() += m_options.shrinkage * variance;
        c.diagonal() = c.diagonal().cwiseMax(m_options.varianceFloor);
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(c);
        const Eigen::VectorXd inverseRoot = eig.eigenvalues().cwiseMax(m_options.varianceFloor).cwiseSqrt().cwiseInverse();
        t.whitening = (eig.eigenvectors() * inverseRoot.asDiagonal() * eig.eigenvectors().transpose()).cast<float>();
        break;
    }
    }
    return t;
}

void TaskNormalizer::finalize()
{
    if (m_pooled.count == 0)
        throw std::logic_error("task normaliser: finalize() before any row was observed");
    m_transforms.clear();
    for (const auto &[task, s] : m_tasks)
        if (s.count >= m_options.minRows)
            m_transforms.emplace(task, makeTransform(s));
    m_pooledTransform = makeTransform(m_pooled);
    m_finalized = true;
}

bool TaskNormalizer::hasTask(const QString &task) const
{
    return rowCount(task) >= m_options.minRows && rowCount(task) > 0;
}

long long TaskNormalizer::rowCount(const QString &task) const
{
    const auto it = m_tasks.find(task);
    return it == m_tasks.end() ? 0 : it->second.count;
}

const TaskNormalizer::Transform &TaskNormalizer::transformFor(const QString &task) const
{
    if (!m_finalized)
        throw std::logic_error("task normaliser: apply() before finalize()");
    const auto it = m_transforms.find(task);
    return it == m_transforms.end() ? m_pooledTransform : it->second;
}

Eigen::RowVectorXf TaskNormalizer::apply(const QString &task, const Eigen::Ref<const Eigen::RowVectorXf> &row) const
{
    RowMatrixXf one = row;
    applyTo(task, one);
    return one.row(0);
}

void TaskNormalizer::applyTo(const QString &task, Eigen::Ref<RowMatrixXf> rows) const
{
    if (rows.cols() != m_width)
        throw std::invalid_argument(QStringLiteral("task normaliser: rows have %1 columns, expected %2").arg(rows.cols()).arg(m_width).toStdString());
    const Transform &t = transformFor(task);
    rows.rowwise() -= t.mean;
    if (t.whitening.size() > 0)
        rows = rows * t.whitening; // symmetric, so rows W = (W rows^T)^T
    else
        rows.array().rowwise() *= t.scale.array();
}

QJsonObject TaskNormalizer::toJson() const
{
    QJsonObject tasks;
    for (const auto &[task, s] : m_tasks)
        tasks.insert(task, statisticsJson(s));
    QJsonObject o{{QStringLiteral("width"), m_width},
                  {QStringLiteral("mode"), taskNormalizationName(m_options.mode)},
                  {QStringLiteral("min_rows"), double(m_options.minRows)},
                  {QStringLiteral("shrinkage"), m_options.shrinkage},
                  {QStringLiteral("variance_floor"), m_options.varianceFloor},
                  {QStringLiteral("tasks"), tasks},
                  {QStringLiteral("pooled"), statisticsJson(m_pooled)}};
    return o;
}

TaskNormalizer TaskNormalizer::fromJson(const QJsonObject &json)
{
    const int width = json.value(QStringLiteral("width")).toInt(0);
    if (width <= 0)
        throw std::invalid_argument("task normaliser: 'width' is missing or not positive");
    Options options;
    options.mode = taskNormalizationFromName(json.value(QStringLiteral("mode")).toString());
    options.minRows = (long long)(json.value(QStringLiteral("min_rows")).toDouble(double(options.minRows)));
    options.shrinkage = json.value(QStringLiteral("shrinkage")).toDouble(options.shrinkage);
    options.varianceFloor = json.value(QStringLiteral("variance_floor")).toDouble(options.varianceFloor);
    TaskNormalizer n(width, options);
    const bool whiten = options.mode == TaskNormalization::Whiten;
    const QJsonObject tasks = json.value(QStringLiteral("tasks")).toObject();
    for (auto it = tasks.begin(); it != tasks.end(); ++it)
        n.m_tasks[it.key()] = statisticsFromJson(it.value().toObject(), width, whiten);
    n.m_pooled = statisticsFromJson(json.value(QStringLiteral("pooled")).toObject(), width, whiten);
    if (n.m_pooled.count > 0)
        n.finalize();
    return n;
}

} // namespace failurespot
