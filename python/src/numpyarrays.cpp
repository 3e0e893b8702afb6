#include "numpyarrays.h"

#include <sstream>

namespace failurespot::python {

namespace {

std::string expectedShape(int rows, int cols, const char *rowsName, const char *colsName, bool matrix)
{
    auto size = [](int n, const char *name) { return n >= 0 ? std::to_string(n) : std::string(name); };
    return matrix ? "(" + size(rows, rowsName) + ", " + size(cols, colsName) + ")" : "(" + size(rows, rowsName) + ",)";
}

[[noreturn]] void wrongArray(const char *name, const std::string &expected, const py::handle &value)
{
    std::ostringstream s;
    s << name << ": expected a float32 array of shape " << expected << ", got ";
    if (py::isinstance<py::array>(value)) {
        const py::array a = py::reinterpret_borrow<py::array>(value);
        s << std::string(py::str(a.dtype())) << " of shape " << shapeText(a);
    } else {
        s << std::string(py::str(py::type::of(value).attr("__name__")));
    }
    throw py::value_error(s.str());
}

py::array_t<float, py::array::c_style> checked(const py::handle &value, const char *name, const std::string &expected,
                                               const std::vector<int> &sizes)
{
    if (!py::isinstance<py::array>(value))
        wrongArray(name, expected, value);
    const py::array a = py::reinterpret_borrow<py::array>(value);
    if (!a.dtype().is(py::dtype::of<float>()) || a.ndim() != py::ssize_t(sizes.size()))
        wrongArray(name, expected, value);
    for (size_t k = 0; k < sizes.size(); ++k)
        if (sizes[k] >= 0 && a.shape(py::ssize_t(k)) != sizes[k])
            wrongArray(name, expected, value);
    // Contiguous float32 passes through without a copy; a strided view is copied once.
    return py::array_t<float, py::array::c_style>::ensure(a);
}

} // namespace

std::string shapeText(const py::array &array)
{
    std::ostringstream s;
    s << '(';
    for (py::ssize_t k = 0; k < array.ndim(); ++k)
        s << (k ? ", " : "") << array.shape(k);
    s << (array.ndim() == 1 ? ",)" : ")");
    return s.str();
}

py::array_t<float, py::array::c_style> floatArray(const py::handle &value, const char *name, int rows, int cols, const char *rowsName,
                                                  const char *colsName)
{
    return checked(value, name, expectedShape(rows, cols, rowsName, colsName, true), {rows, cols});
}

py::array_t<float, py::array::c_style> floatVector(const py::handle &value, const char *name, int size, const char *sizeName)
{
    return checked(value, name, expectedShape(size, 0, sizeName, "", false), {size});
}

py::array_t<float> ownedArray(RowMatrixXf &&matrix)
{
    auto *owned = new RowMatrixXf(std::move(matrix));
    py::capsule free(owned, [](void *p) { delete static_cast<RowMatrixXf *>(p); });
    return py::array_t<float>({owned->rows(), owned->cols()}, {owned->cols() * py::ssize_t(sizeof(float)), py::ssize_t(sizeof(float))},
                              owned->data(), free);
}

py::array_t<float> ownedArray(Eigen::VectorXf &&vector)
{
    auto *owned = new Eigen::VectorXf(std::move(vector));
    py::capsule free(owned, [](void *p) { delete static_cast<Eigen::VectorXf *>(p); });
    return py::array_t<float>({owned->size()}, {py::ssize_t(sizeof(float))}, owned->data(), free);
}

} // namespace failurespot::python
