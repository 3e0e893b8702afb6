// failurespot.Detector and failurespot.Monitor: a trained detector's scores, and the streaming
// monitor that deployments run (the same OnlineMonitor as the CLI and the workbench).

#include "bindings.h"
#include "numpyarrays.h"

#include "model/bandfile.h"
#include "model/detector.h"
#include "model/onlinemonitor.h"

#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <tuple>

namespace failurespot::python {

namespace {

struct PyDetector
{
public:
    std::shared_ptr<const Detector> detector;

    int featureDim() const { return detector->config.inputDim; }

    py::array_t<float> score(const py::handle &features) const
    {
        return perRow(features, [this](const Eigen::Ref<const RowMatrixXf> &f) { return detector->score(f); });
    }
    py::array_t<float> probabilities(const py::handle &features) const
    {
        return perRow(features, [this](const Eigen::Ref<const RowMatrixXf> &f) { return detector->probabilities(f); });
    }

private:
    // One value per row of a trajectory's features (T, F), computed without the GIL.
    template<class Function>
    py::array_t<float> perRow(const py::handle &features, const Function &function) const
    {
        const auto f = floatArray(features, "features", -1, featureDim());
        Eigen::VectorXf out;
        {
            py::gil_scoped_release release;
            out = function(Eigen::Map<const RowMatrixXf>(f.data(), f.shape(0), f.shape(1)));
        }
        return ownedArray(std::move(out));
    }
};

class PyMonitor
{
public:
    PyMonitor(const PyDetector &detector, const std::optional<std::string> &bandFile)
        : m_detector(detector.detector), m_monitor(*detector.detector)
    {
        if (bandFile)
            m_band = readBandFile(QString::fromStdString(*bandFile));
    }

    // (score, threshold, alarm) at this step: the detector's score (p_t, or s_t for a
    // cumulative detector), the band's b(t) (NaN without a band) and score >= b(t).
    std::tuple<float, float, bool> step(const py::handle &features)
    {
        const auto f = floatVector(features, "features", m_detector->config.inputDim);
        const float score = m_monitor.step(Eigen::Map<const Eigen::RowVectorXf>(f.data(), f.shape(0)));
        const int t = m_monitor.stepsSinceReset() - 1;
        if (!m_band)
            return {score, std::nanf(""), false};
        const double threshold = m_band->at(t);
        const bool alarm = double(score) >= threshold;
        if (alarm && m_firstAlarm < 0)
            m_firstAlarm = t;
        return {score, float(threshold), alarm};
    }
    void reset()
    {
        m_monitor.reset();
        m_firstAlarm = -1;
    }
    float probability() const { return m_monitor.lastProbability(); }
    int steps() const { return m_monitor.stepsSinceReset(); }
    py::object firstAlarm() const { return m_firstAlarm < 0 ? py::none() : py::object(py::int_(m_firstAlarm)); }
    py::object alpha() const { return m_band ? py::object(py::float_(m_band->alpha)) : py::none(); }
    py::object band() const
    {
        if (!m_band)
            return py::none();
        Eigen::VectorXf b = m_band->band.cast<float>();
        return ownedArray(std::move(b));
    }

private:
    std::shared_ptr<const Detector> m_detector;
    OnlineMonitor m_monitor;
    std::optional<ConformalBand> m_band;
    int m_firstAlarm = -1;
};

} // namespace

void bindDetector(py::module_ &m)
{
    py::class_<PyDetector>(m, "Detector", "A trained failure detector (a .fsdet file from the CLI's train or the workbench).")
        .def_static(
            "load",
            [](const std::string &path) {
                py::gil_scoped_release release;
                return PyDetector{std::make_shared<const Detector>(Detector::load(QString::fromStdString(path)))};
            },
            py::arg("path"), "Loads a detector file; raises failurespot.DataError for a missing or corrupt one.")
        .def("score", &PyDetector::score, py::arg("features"),
             "The failure score of every timestep of one trajectory, float32 (T,), from its features float32 (T, F): p_t, or "
             "s_t = sum of p for a detector trained with the cumulative loss. What the band and alarms compare.")
        .def("probabilities", &PyDetector::probabilities, py::arg("features"), "p_t for every timestep, float32 (T,).")
        .def_property_readonly("feature_dim", &PyDetector::featureDim, "F, the width of h_t it reads.")
        .def_property_readonly("kind", [](const PyDetector &d) { return detectorKindName(d.detector->config.kind).toStdString(); },
                               "'mlp' or 'lstm'.")
        .def_property_readonly("cumulative", [](const PyDetector &d) { return d.detector->scoresCumulatively(); },
                               "True when score() is the running sum of p_t (SAFE-MLP).")
        .def("__repr__", [](const PyDetector &d) {
            return QStringLiteral("<failurespot.Detector %1, F=%2, score %3>")
                .arg(detectorKindName(d.detector->config.kind))
                .arg(d.detector->config.inputDim)
                .arg(d.detector->scoreName())
                .toStdString();
        });

    py::class_<PyMonitor>(m, "Monitor",
                          "The streaming detector: feed h_t as the policy produces it and get the score before the action runs. "
                          "Constant work per step; call reset() at the start of every episode.")
        .def(py::init<const PyDetector &, const std::optional<std::string> &>(), py::arg("detector"), py::arg("band_file") = py::none(),
             "band_file: a band calibrated with `failurespot-cli band --explain FILE.json`; without one there are no alarms.")
        .def("step", &PyMonitor::step, py::arg("features"),
             "Feeds one step's features float32 (F,); returns (score, threshold, alarm): the score as Detector.score gives it at "
             "this step, the band's b(t) (NaN without a band) and whether score >= b(t).")
        .def("reset", &PyMonitor::reset, "Starts a new episode (clears the LSTM state, the running sum and the first alarm).")
        .def_property_readonly("probability", &PyMonitor::probability, "p_t of the last step.")
        .def_property_readonly("steps", &PyMonitor::steps, "Steps since the last reset().")
        .def_property_readonly("first_alarm", &PyMonitor::firstAlarm, "The step of the first alarm since reset(), or None.")
        .def_property_readonly("alpha", &PyMonitor::alpha, "The band's significance level, or None without a band.")
        .def_property_readonly("band", &PyMonitor::band, "The band b(t), float32, or None.");
}

} // namespace failurespot::python
