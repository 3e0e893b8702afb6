#pragma once

#include "trajectory.h"

#include <H5Cpp.h>
#include <QString>

#include <mutex>
#include <optional>
#include <vector>

namespace failurespot::hdf5 {

// Debian's HDF5 is not built thread-safe, so every call into the library goes through this
// one process-wide lock.
std::recursive_mutex &libraryMutex();

// Switches off HDF5's automatic error printing once; errors become exceptions we translate.
void silenceLibraryErrors();

// Thrown by the helpers below with a message but no location; callers add file, trajectory
// and field when they turn it into a DataError.
struct FieldError
{
    QString message;
};

QString describe(const H5::Exception &e);

bool hasAttribute(const H5::H5Object &object, const QString &name);
// Fixed- or variable-length strings; numbers are rejected (wrong dtype).
std::optional<QString> stringAttribute(const H5::H5Object &object, const QString &name);
// Integers of any width, booleans stored as enums (h5py), and floats with an integral value.
std::optional<long long> integerAttribute(const H5::H5Object &object, const QString &name);

bool linkExists(const H5::Group &group, const QString &path);
std::vector<hsize_t> shapeOf(const H5::DataSet &dataset);
QString shapeText(const std::vector<hsize_t> &shape);
H5T_class_t typeClassOf(const H5::DataSet &dataset);
QString typeClassName(H5T_class_t typeClass);

// Reads a floating-point dataset of any rank as a (rows x rest) row-major float matrix;
// integer or string data is a wrong dtype.
RowMatrixXf readFloatRows(const H5::DataSet &dataset);
std::vector<int> readIntegers(const H5::DataSet &dataset);

// Names of the child groups of `group` (datasets and other links are skipped).
QStringList childGroups(const H5::Group &group);
QStringList childDatasets(const H5::Group &group);
QStringList attributeNames(const H5::H5Object &object);

} // namespace failurespot::hdf5
