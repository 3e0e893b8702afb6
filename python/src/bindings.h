#pragma once

#include <pybind11/pybind11.h>

namespace failurespot::python {

namespace py = pybind11;

// Each part of the module, defined in its own file.
void bindDataset(py::module_ &m);  // open, Dataset, Trajectory
void bindWriter(py::module_ &m);   // RolloutWriter
void bindDetector(py::module_ &m); // Detector, Monitor
void bindLabels(py::module_ &m);   // _labels (failurespot.labels wraps it)

} // namespace failurespot::python
