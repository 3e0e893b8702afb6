#pragma once

#include "data/trajectory.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

namespace failurespot::python {

namespace py = pybind11;

// The checks every array argument gets: float32 only (a float64 array is a ValueError, never a
// silent cast), the expected number of dimensions and, where given (>= 0), the expected sizes.
// The message names the argument and the expected shape: "features: expected a float32 array
// of shape (T, 2048), got float64 of shape (12, 2048)".
py::array_t<float, py::array::c_style> floatArray(const py::handle &value, const char *name, int rows, int cols,
                                                  const char *rowsName = "T", const char *colsName = "F");
// A one-dimensional float32 vector of `size` (>= 0) elements.
py::array_t<float, py::array::c_style> floatVector(const py::handle &value, const char *name, int size, const char *sizeName = "F");

// A numpy array over a matrix's memory, which the array then owns (no copy).
py::array_t<float> ownedArray(RowMatrixXf &&matrix);
py::array_t<float> ownedArray(Eigen::VectorXf &&vector);

// "(T, 2048)"-style shape text.
std::string shapeText(const py::array &array);

} // namespace failurespot::python
