#include "lowdimfeatures.h"

#include "dataerror.h"
#include "hdf5access.h"
#include "rolloutformat.h"

#include <algorithm>

namespace failurespot {

using namespace hdf5;

namespace {

struct Field
{
    QString path;
    int width = 0;
};

// 2-D float datasets with `rows` rows directly in `group` (under `prefix` for the caller's paths).
void collect(const H5::Group &group, const QString &prefix, int rows, std::vector<Field> &out)
{
    for (const QString &name : childDatasets(group)) {
        const H5::DataSet dataset = group.openDataSet(name.toStdString());
        const std::vector<hsize_t> shape = shapeOf(dataset);
        if (shape.size() != 2 || typeClassOf(dataset) != H5T_FLOAT || shape[1] == 0)
            continue;
        if (rows > 0 && int(shape[0]) != rows)
            continue; // not per env step (a per-demo constant, say)
        out.push_back({prefix + name, int(shape[1])});
    }
}

std::vector<Field> perStepFields(const H5::Group &group, int rows)
{
    std::vector<Field> fields;
    collect(group, QString(), rows, fields);
    if (linkExists(group, QStringLiteral("obs")) && group.childObjType("obs") == H5O_TYPE_GROUP)
        collect(group.openGroup("obs"), QStringLiteral("obs/"), rows, fields);
    std::sort(fields.begin(), fields.end(), [](const Field &a, const Field &b) { return a.path < b.path; });
    return fields;
}

} // namespace

void scanLowDimFeatures(const H5::Group &group, TrajectoryInfo &t, DatasetInfo &dataset)
{
    const std::vector<Field> fields = perStepFields(group, t.numSamples);
    if (dataset.featureFields.isEmpty() && dataset.featureDim == 0) {
        if (fields.empty())
            return;
        for (const Field &f : fields) {
            dataset.featureFields << f.path;
            dataset.featureWidths.push_back(f.width);
            dataset.featureDim += f.width;
        }
        if (t.numSamples == 0) // states-only files without actions still fix N from the data
            t.numSamples = int(shapeOf(group.openDataSet(fields.front().path.toStdString()))[0]);
        t.numTimestamps = t.numSamples;
        t.hasFeatures = true;
        return;
    }
    if (dataset.featureFields.isEmpty())
        return;
    for (qsizetype k = 0; k < dataset.featureFields.size(); ++k) {
        const QString &path = dataset.featureFields[k];
        const auto it = std::find_if(fields.begin(), fields.end(), [&](const Field &f) { return f.path == path; });
        const QString message =
            it == fields.end()
                ? QStringLiteral("missing or not (N = %1, d) float: the first trajectory's low-dimensional features include it")
                      .arg(t.numSamples)
                : QStringLiteral("width %1 differs from the first trajectory's %2").arg(it->width).arg(dataset.featureWidths[size_t(k)]);
        if (it == fields.end() || it->width != dataset.featureWidths[size_t(k)]) {
            t.problems << DataError::format(dataset.path, t.key, path, message);
            return;
        }
    }
    t.hasFeatures = true;
}

RowMatrixXf readLowDimFeatures(const H5::Group &group, const QStringList &fields)
{
    std::vector<RowMatrixXf> parts;
    Eigen::Index rows = -1, width = 0;
    for (const QString &path : fields) {
        parts.push_back(readFloatRows(group.openDataSet(path.toStdString())));
        if (rows >= 0 && parts.back().rows() != rows)
            throw FieldError{QStringLiteral("%1 has %2 rows, the other fields %3").arg(path).arg(parts.back().rows()).arg(rows)};
        rows = parts.back().rows();
        width += parts.back().cols();
    }
    RowMatrixXf out(std::max<Eigen::Index>(rows, 0), width);
    Eigen::Index column = 0;
    for (const RowMatrixXf &p : parts) {
        out.middleCols(column, p.cols()) = p;
        column += p.cols();
    }
    return out;
}

QString describeLowDimFeatures(const DatasetInfo &dataset)
{
    QStringList parts;
    for (qsizetype k = 0; k < dataset.featureFields.size(); ++k)
        parts << QStringLiteral("%1 %2").arg(dataset.featureFields[k]).arg(dataset.featureWidths[size_t(k)]);
    return QStringLiteral("low-dimensional observations and actions, F = %1 (%2)")
        .arg(dataset.featureDim)
        .arg(parts.join(QStringLiteral(", ")));
}

} // namespace failurespot
