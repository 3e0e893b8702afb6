#include "hdf5access.h"

#include <QStringList>

#include <cmath>
#include <cstring>

namespace failurespot::hdf5 {

std::recursive_mutex &libraryMutex()
{
    static std::recursive_mutex mutex;
    return mutex;
}

void silenceLibraryErrors()
{
    static std::once_flag once;
    std::call_once(once, [] { H5::Exception::dontPrint(); });
}

QString describe(const H5::Exception &e)
{
    QString detail = QString::fromStdString(e.getDetailMsg());
    return detail.isEmpty() ? QStringLiteral("HDF5 error") : detail;
}

bool hasAttribute(const H5::H5Object &object, const QString &name)
{
    return object.attrExists(name.toStdString());
}

std::optional<QString> stringAttribute(const H5::H5Object &object, const QString &name)
{
    if (!hasAttribute(object, name))
        return std::nullopt;
    H5::Attribute attribute = object.openAttribute(name.toStdString());
    H5::DataType type = attribute.getDataType();
    if (type.getClass() != H5T_STRING)
        throw FieldError{QStringLiteral("expected a string attribute, found %1")
                             .arg(typeClassName(type.getClass()))};
    // HDF5 reads every element of an array attribute; into one std::string, an array of
    // variable-length strings would write its further pointers past it.
    if (const hssize_t count = attribute.getSpace().getSimpleExtentNpoints(); count != 1)
        throw FieldError{QStringLiteral("expected a single string, found %1").arg(count)};
    H5::StrType stringType = attribute.getStrType();
    std::string value;
    attribute.read(stringType, value);
    // Fixed-length strings written by numpy are padded with NULs.
    if (auto nul = value.find('\0'); nul != std::string::npos)
        value.resize(nul);
    return QString::fromStdString(value);
}

std::optional<long long> integerAttribute(const H5::H5Object &object, const QString &name)
{
    if (!hasAttribute(object, name))
        return std::nullopt;
    H5::Attribute attribute = object.openAttribute(name.toStdString());
    if (attribute.getSpace().getSimpleExtentNpoints() != 1)
        throw FieldError{QStringLiteral("expected a single value")};
    H5::DataType type = attribute.getDataType();
    switch (type.getClass()) {
    case H5T_INTEGER: {
        long long value = 0;
        attribute.read(H5::PredType::NATIVE_LLONG, &value);
        return value;
    }
    case H5T_FLOAT: {
        double value = 0;
        attribute.read(H5::PredType::NATIVE_DOUBLE, &value);
        // Checked before the cast: of NaN, or beyond long long's range, the cast is undefined.
        if (!(std::abs(value) < 9.0e18) || value != std::trunc(value))
            throw FieldError{QStringLiteral("expected an integer, found %1").arg(value)};
        return (long long)value;
    }
    case H5T_ENUM: {
        // h5py stores numpy booleans as an enum over int8; read the raw base integer.
        const size_t size = type.getSize();
        unsigned char raw[16] = {};
        if (size > sizeof(raw))
            throw FieldError{QStringLiteral("enum value too wide")};
        attribute.read(type, raw);
        long long value = 0;
        if (size == 1)
            value = static_cast<signed char>(raw[0]);
        else if (size == 2)
            value = *reinterpret_cast<const short *>(raw);
        else if (size == 4)
            value = *reinterpret_cast<const int *>(raw);
        else
            std::memcpy(&value, raw, std::min(size, sizeof(value)));
        return value;
    }
    default:
        throw FieldError{QStringLiteral("expected an integer attribute, found %1")
                             .arg(typeClassName(type.getClass()))};
    }
}

bool linkExists(const H5::Group &group, const QString &path)
{
    // H5Lexists fails on "a/b" when "a" is missing, so walk the components.
    const QStringList parts = path.split(u'/', Qt::SkipEmptyParts);
    std::optional<H5::Group> current; // empty means `group` itself
    for (qsizetype i = 0; i < parts.size(); ++i) {
        const H5::Group &here = current ? *current : group;
        const std::string part = parts[i].toStdString();
        if (!here.nameExists(part))
            return false;
        if (i + 1 < parts.size()) {
            if (here.childObjType(part) != H5O_TYPE_GROUP)
                return false;
            H5::Group next = here.openGroup(part);
            current.emplace(next);
        }
    }
    return true;
}

std::vector<hsize_t> shapeOf(const H5::DataSet &dataset)
{
    H5::DataSpace space = dataset.getSpace();
    const int rank = space.getSimpleExtentNdims();
    std::vector<hsize_t> dims(size_t(std::max(rank, 0)));
    if (rank > 0)
        space.getSimpleExtentDims(dims.data());
    return dims;
}

QString shapeText(const std::vector<hsize_t> &shape)
{
    QStringList parts;
    for (hsize_t d : shape)
        parts << QString::number(d);
    return QStringLiteral("(") + parts.join(QStringLiteral(", ")) +
           (shape.size() == 1 ? QStringLiteral(",)") : QStringLiteral(")"));
}

H5T_class_t typeClassOf(const H5::DataSet &dataset)
{
    return dataset.getTypeClass();
}

QString typeClassName(H5T_class_t typeClass)
{
    switch (typeClass) {
    case H5T_INTEGER: return QStringLiteral("integer");
    case H5T_FLOAT: return QStringLiteral("float");
    case H5T_STRING: return QStringLiteral("string");
    case H5T_ENUM: return QStringLiteral("enum");
    case H5T_COMPOUND: return QStringLiteral("compound");
    case H5T_OPAQUE: return QStringLiteral("opaque");
    case H5T_ARRAY: return QStringLiteral("array");
    case H5T_VLEN: return QStringLiteral("variable-length");
    case H5T_REFERENCE: return QStringLiteral("reference");
    case H5T_BITFIELD: return QStringLiteral("bitfield");
    case H5T_TIME: return QStringLiteral("time");
    default: return QStringLiteral("unknown");
    }
}

namespace {

// The most values one dataset may hold to be read at once: 2^28 (1 GiB of float), hundreds of
// times a real trajectory's largest array. An HDF5 dataset's extent is only a declaration (a
// chunked dataset may store nothing and read as fill values), so a file of a few bytes can
// declare 2^60 values; this is checked before allocating, never after.
constexpr hsize_t maxValuesRead = hsize_t(1) << 28;

hsize_t checkedValueCount(const std::vector<hsize_t> &shape)
{
    hsize_t count = 1;
    for (hsize_t d : shape) {
        if (d != 0 && count > maxValuesRead / d)
            throw FieldError{QStringLiteral("implausibly large: shape %1 holds more than 2^28 values").arg(shapeText(shape))};
        count *= d;
    }
    return count;
}

} // namespace

RowMatrixXf readFloatRows(const H5::DataSet &dataset)
{
    const H5T_class_t typeClass = typeClassOf(dataset);
    if (typeClass != H5T_FLOAT)
        throw FieldError{QStringLiteral("wrong dtype: expected float32 or float64, found %1")
                             .arg(typeClassName(typeClass))};
    const std::vector<hsize_t> shape = shapeOf(dataset);
    if (shape.empty())
        throw FieldError{QStringLiteral("expected an array, found a scalar")};
    checkedValueCount(shape);
    const hsize_t cols = checkedValueCount(std::vector<hsize_t>(shape.begin() + 1, shape.end()));
    RowMatrixXf values(static_cast<Eigen::Index>(shape[0]), static_cast<Eigen::Index>(cols));
    if (values.size() > 0)
        dataset.read(values.data(), H5::PredType::NATIVE_FLOAT);
    return values;
}

std::vector<int> readIntegers(const H5::DataSet &dataset)
{
    const H5T_class_t typeClass = typeClassOf(dataset);
    if (typeClass != H5T_INTEGER)
        throw FieldError{QStringLiteral("wrong dtype: expected integers, found %1")
                             .arg(typeClassName(typeClass))};
    const hsize_t count = checkedValueCount(shapeOf(dataset));
    std::vector<int> values(count);
    if (count > 0)
        dataset.read(values.data(), H5::PredType::NATIVE_INT);
    return values;
}

namespace {

QStringList childrenOfType(const H5::Group &group, H5G_obj_t type)
{
    QStringList names;
    const hsize_t count = group.getNumObjs();
    for (hsize_t i = 0; i < count; ++i) {
        if (group.getObjTypeByIdx(i) == type)
            names << QString::fromStdString(group.getObjnameByIdx(i));
    }
    return names;
}

} // namespace

QStringList childGroups(const H5::Group &group)
{
    return childrenOfType(group, H5G_GROUP);
}

QStringList childDatasets(const H5::Group &group)
{
    return childrenOfType(group, H5G_DATASET);
}

QStringList attributeNames(const H5::H5Object &object)
{
    QStringList names;
    const int count = object.getNumAttrs();
    for (int i = 0; i < count; ++i)
        names << QString::fromStdString(object.openAttribute(unsigned(i)).getName());
    return names;
}

} // namespace failurespot::hdf5
