#include "hdf5groupscan.h"

#include "dataerror.h"
#include "hdf5access.h"

namespace failurespot {

using namespace hdf5;

Hdf5GroupScan::Hdf5GroupScan(const H5::Group &group, TrajectoryInfo &info, DatasetInfo &dataset)
    : m_group(group), m_info(info), m_dataset(dataset)
{
}

void Hdf5GroupScan::problem(const QString &field, const QString &message)
{
    m_info.problems << DataError::format(m_dataset.path, m_info.key, field, message);
}

void Hdf5GroupScan::note(const QString &field, const QString &message)
{
    m_info.notes << DataError::format(m_dataset.path, m_info.key, field, message);
}

std::optional<long long> Hdf5GroupScan::integer(const char *name)
{
    try {
        return integerAttribute(m_group, QLatin1String(name));
    } catch (const FieldError &e) {
        problem(QLatin1String("@") + QLatin1String(name), e.message);
        return std::nullopt;
    }
}

std::optional<QString> Hdf5GroupScan::string(const QString &name)
{
    try {
        return stringAttribute(m_group, name);
    } catch (const FieldError &e) {
        problem(u'@' + name, e.message);
        return std::nullopt;
    }
}

std::optional<std::vector<hsize_t>> Hdf5GroupScan::shape(const char *path, H5T_class_t *typeClass, size_t *typeSize)
{
    const QString name = QLatin1String(path);
    if (!linkExists(m_group, name))
        return std::nullopt;
    if (m_group.childObjType(path) != H5O_TYPE_DATASET) {
        problem(name, QStringLiteral("expected a dataset, found a group"));
        return std::nullopt;
    }
    H5::DataSet dataset = m_group.openDataSet(path);
    if (typeClass)
        *typeClass = dataset.getTypeClass();
    if (typeSize)
        *typeSize = dataset.getDataType().getSize();
    return shapeOf(dataset);
}

} // namespace failurespot
