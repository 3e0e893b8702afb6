// failurespot._labels(db, dataset): the finished annotations of a label database, read-only.

#include "bindings.h"

#include "data/datasetfingerprint.h"
#include "data/rolloutdataset.h"
#include "store/countinglabel.h"
#include "store/labelexport.h"
#include "store/labelstore.h"

#include <pybind11/stl.h>

#include <QJsonArray>
#include <QJsonObject>

namespace failurespot::python {

namespace {

py::object toPython(const QJsonValue &v)
{
    switch (v.type()) {
    case QJsonValue::Bool:
        return py::bool_(v.toBool());
    case QJsonValue::Double: {
        const double d = v.toDouble();
        if (d == double(qint64(d)) && std::abs(d) < 9e15)
            return py::int_(qint64(d));
        return py::float_(d);
    }
    case QJsonValue::String:
        return py::str(v.toString().toStdString());
    default:
        return py::none();
    }
}

py::list finishedLabels(const std::string &database, const std::optional<std::string> &datasetPath)
{
    std::vector<QJsonObject> rows;
    {
        py::gil_scoped_release release;
        QString fingerprint;
        if (datasetPath)
            fingerprint = datasetFingerprint(*openRolloutDataset(QString::fromStdString(*datasetPath)));
        LabelStore store(QString::fromStdString(database));
        const LabelSet set = collectLabels(store, fingerprint);
        for (const Annotation &a : set.annotations)
            if (labelCounts(a)) // the project's one rule: labeled or needs review, with an outcome
                rows.push_back(annotationToExportJson(a, set.taxonomy));
    }
    py::list out;
    for (const QJsonObject &row : rows) {
        py::dict d;
        for (auto it = row.begin(); it != row.end(); ++it)
            d[py::str(it.key().toStdString())] = toPython(it.value());
        out.append(d);
    }
    return out;
}

} // namespace

void bindLabels(py::module_ &m)
{
    m.def("_labels", &finishedLabels, py::arg("db"), py::arg("dataset") = py::none(),
          "The counting annotations of a label database (status 'labeled' or 'needs review', with an outcome) as a list of dicts; see failurespot.labels.");
}

} // namespace failurespot::python
