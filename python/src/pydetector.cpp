// failurespot.Detector and failurespot.Monitor: a trained detector's scores, and the streaming
// monitor that deployments run (the same OnlineMonitor as the CLI and the workbench).

#include "bindings.h"
#include "numpyarrays.h"

#include "model/bandfile.h"
#include "model/detector.h"
#include "model/onlinemonitor.h"
#include "model/trajectorymethod.h"

#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <tuple>

namespace failurespot::python {

namespace {

// A task as Python names it: its task_id (int), a key (str) or None for the pooled statistics.
QString taskArgument(const py::handle &task)
{
    if (task.is_none())
        return {};
    if (py::isinstance<py::bool_>(task) || !(py::isinstance<py::int_>(task) || py::isinstance<py::str>(task)))
        throw py::type_error("task: expected a task_id (int), a task key (str) or None");
    if (py::isinstance<py::int_>(task))
        return taskKey(task.cast<int>());
    return QString::fromStdString(task.cast<std::string>());
}

struct PyDetector
{
public:
    // Shared and never changed in place: observe_unlabeled() swaps in an updated copy, so a
    // Monitor made earlier (which copies the detector) and other threads scoring are unaffected.
    std::shared_ptr<const Detector> detector;

    int featureDim() const { return detector->config.inputDim; }

    py::array_t<float> score(const py::handle &features, const py::handle &task) const
    {
        const QString key = taskArgument(task);
        return perRow(features, [&](const Eigen::Ref<const RowMatrixXf> &f) { return detector->score(f, key); });
    }
    py::array_t<float> probabilities(const py::handle &features, const py::handle &task) const
    {
        const QString key = taskArgument(task);
        return perRow(features, [&](const Eigen::Ref<const RowMatrixXf> &f) { return detector->probabilities(f, key); });
    }
    void observeUnlabeled(const py::handle &task, const py::handle &features)
    {
        detector->requireTaskStatistics(); // std::invalid_argument: ValueError
        const QString key = taskArgument(task);
        const auto f = floatArray(features, "features", -1, featureDim());
        auto updated = std::make_shared<Detector>(*detector);
        {
            py::gil_scoped_release release;
            updated->taskNormalizer->observe(key, Eigen::Map<const RowMatrixXf>(f.data(), f.shape(0), f.shape(1)));
            updated->taskNormalizer->finalize();
        }
        detector = std::move(updated);
    }
    std::vector<std::string> tasks() const
    {
        std::vector<std::string> keys;
        if (detector->taskNormalizer)
            for (const auto &[key, statistics] : detector->taskNormalizer->tasks())
                keys.push_back(key.toStdString());
        return keys;
    }
    void save(const std::string &path) const
    {
        py::gil_scoped_release release;
        detector->save(QString::fromStdString(path));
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
    PyMonitor(const PyDetector &detector, const std::optional<std::string> &bandFile, const py::handle &task)
        : m_detector(detector.detector), m_monitor(*detector.detector, taskArgument(task))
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
    void reset(const py::handle &task)
    {
        if (task.is_none())
            m_monitor.reset();
        else
            m_monitor.reset(taskArgument(task));
        m_firstAlarm = -1;
    }
    void observeUnlabeled(const py::handle &task, const py::handle &features)
    {
        const QString key = taskArgument(task);
        const auto f = floatArray(features, "features", -1, m_detector->config.inputDim);
        py::gil_scoped_release release;
        m_monitor.observeUnlabeled(key, Eigen::Map<const RowMatrixXf>(f.data(), f.shape(0), f.shape(1)));
    }
    py::object task() const
    {
        return m_monitor.task().isEmpty() ? py::none() : py::object(py::str(m_monitor.task().toStdString()));
    }
    PyDetector detector() const { return PyDetector{std::make_shared<const Detector>(m_monitor.detector())}; }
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
    // What `failurespot-cli train --labels trajectory` and the workbench train by default.
    m.attr("recommended_method") = recommendedTrajectoryMethod().toStdString();
    py::class_<PyDetector>(m, "Detector", "A trained failure detector (a .fsdet file from the CLI's train or the workbench).")
        .def_static(
            "load",
            [](const std::string &path) {
                py::gil_scoped_release release;
                return PyDetector{std::make_shared<const Detector>(Detector::load(QString::fromStdString(path)))};
            },
            py::arg("path"), "Loads a detector file; raises failurespot.DataError for a missing or corrupt one.")
        .def("score", &PyDetector::score, py::arg("features"), py::arg("task") = py::none(),
             "The failure score of every timestep of one trajectory, float32 (T,), from its features float32 (T, F): p_t, or "
             "s_t = sum of p for a detector trained with the cumulative loss. What the band and alarms compare. task: the "
             "trajectory's task_id (or key), whose statistics a task-normalised detector maps h_t by; None or a task never "
             "observed uses the pooled statistics.")
        .def("probabilities", &PyDetector::probabilities, py::arg("features"), py::arg("task") = py::none(),
             "p_t for every timestep, float32 (T,); task as in score().")
        .def("observe_unlabeled", &PyDetector::observeUnlabeled, py::arg("task"), py::arg("features"),
             "Adds one unlabeled rollout's features float32 (T, F) of a task to a task-normalised detector's statistics "
             "(no label is needed): later score() calls of that task use them. Monitors made before keep their own copy. "
             "ValueError for a detector without task statistics or a non-finite value.")
        .def("save", &PyDetector::save, py::arg("path"),
             "Writes the detector, with its task statistics as updated, to a model file (atomically).")
        .def_property_readonly("method", [](const PyDetector &d) { return d.detector->method.toStdString(); },
                               "The trajectory method it was trained by (e.g. the recommended transfer method), or ''.")
        .def_property_readonly("task_normalised", [](const PyDetector &d) { return bool(d.detector->taskNormalizer); },
                               "True when it maps h_t by per-task statistics.")
        .def_property_readonly("task_projected", [](const PyDetector &d) { return bool(d.detector->taskProjection); },
                               "True when it projects the task-predictive directions out of h_t (TaskProject-MLP): the "
                               "same for every task, no task statistics.")
        .def_property_readonly("removed_directions",
                               [](const PyDetector &d) { return d.detector->taskProjection ? d.detector->taskProjection->removedDirections() : 0; },
                               "How many task-predictive directions its projection removes (0 without one).")
        .def_property_readonly("tasks", &PyDetector::tasks, "The task keys it holds statistics of (task ids as text).")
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
        .def(py::init<const PyDetector &, const std::optional<std::string> &, const py::handle &>(), py::arg("detector"),
             py::arg("band_file") = py::none(), py::arg("task") = py::none(),
             "band_file: a band calibrated with `failurespot-cli band --explain FILE.json`; without one there are no alarms. "
             "task: the episode's task_id (or key) for a task-normalised detector; None uses the pooled statistics.")
        .def("step", &PyMonitor::step, py::arg("features"),
             "Feeds one step's features float32 (F,); returns (score, threshold, alarm): the score as Detector.score gives it at "
             "this step, the band's b(t) (NaN without a band) and whether score >= b(t).")
        .def("reset", &PyMonitor::reset, py::arg("task") = py::none(),
             "Starts a new episode (clears the LSTM state, the running sum and the first alarm); task: the new episode's task "
             "(None keeps the current one).")
        .def("observe_unlabeled", &PyMonitor::observeUnlabeled, py::arg("task"), py::arg("features"),
             "Adds a finished unlabeled rollout's features float32 (T, F) of a task to this monitor's task statistics, "
             "effective from the next step: a new task's own statistics replace the pooled fallback. ValueError for a "
             "detector without task statistics.")
        .def_property_readonly("task", &PyMonitor::task, "The current episode's task key, or None (pooled statistics).")
        .def_property_readonly("detector", &PyMonitor::detector,
                               "A copy of the monitor's detector with its statistics as updated (save() it to keep them).")
        .def_property_readonly("probability", &PyMonitor::probability, "p_t of the last step.")
        .def_property_readonly("steps", &PyMonitor::steps, "Steps since the last reset().")
        .def_property_readonly("first_alarm", &PyMonitor::firstAlarm, "The step of the first alarm since reset(), or None.")
        .def_property_readonly("alpha", &PyMonitor::alpha, "The band's significance level, or None without a band.")
        .def_property_readonly("band", &PyMonitor::band, "The band b(t), float32, or None.");
}

} // namespace failurespot::python
