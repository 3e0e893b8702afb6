#pragma once

#include "trajectory.h"

#include <H5Cpp.h>
#include <QString>

#include <optional>
#include <vector>

namespace failurespot {

// What every scan of one trajectory group shares: the group, the trajectory's info it fills in
// and the dataset it belongs to, attribute reads that record a bad value as a problem instead
// of throwing, and problems and notes named by file, trajectory and field. Call under
// hdf5::libraryMutex().
class Hdf5GroupScan
{
public:
    Hdf5GroupScan(const H5::Group &group, TrajectoryInfo &info, DatasetInfo &dataset);

    void problem(const QString &field, const QString &message);
    void note(const QString &field, const QString &message);

    // The attribute, or nullopt when it is absent or unreadable (then a problem on "@name").
    std::optional<long long> integer(const char *name);
    std::optional<QString> string(const QString &name);
    std::optional<QString> string(const char *name) { return string(QLatin1String(name)); }

    // Shape of a dataset, or nullopt when it is absent or is not a dataset.
    std::optional<std::vector<hsize_t>> shape(const char *path, H5T_class_t *typeClass = nullptr,
                                              size_t *typeSize = nullptr);

protected:
    const H5::Group &m_group;
    TrajectoryInfo &m_info;
    DatasetInfo &m_dataset;
};

} // namespace failurespot
