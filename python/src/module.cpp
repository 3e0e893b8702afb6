// The compiled part of `import failurespot` (failurespot/_failurespot*.so): bindings over
// core/, never a second implementation. failurespot/__init__.py re-exports it.

#include "bindings.h"

#include "data/dataerror.h"
#include "store/storeerror.h"

PYBIND11_MODULE(_failurespot, m)
{
    namespace py = pybind11;
    using namespace failurespot;
    m.doc() = "FailureSpot: read and record rollouts, score them with a trained detector, and run the streaming monitor.";
    // The engine's errors keep its message, which names the file, the trajectory and the field.
    static py::exception<DataError> dataError(m, "DataError", PyExc_ValueError);
    static py::exception<StoreError> storeError(m, "StoreError", PyExc_RuntimeError);
    dataError.attr("__doc__") = "The engine's error for bad input (a malformed file, a missing field, NaN): the message names the file, "
                                "the trajectory and the field.";
    storeError.attr("__doc__") = "A label database could not be read: missing, locked, or of another schema.";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p)
                std::rethrow_exception(p);
        } catch (const DataError &e) {
            dataError(e.what());
        } catch (const StoreError &e) {
            storeError(e.what());
        }
    });
    python::bindDataset(m);
    python::bindWriter(m);
    python::bindDetector(m);
    python::bindLabels(m);
}
