// failurespot.open(path): a dataset's info and its trajectories, arrays loaded on first use.

#include "bindings.h"
#include "numpyarrays.h"

#include "data/rolloutdataset.h"

#include <opencv2/core.hpp>
#include <pybind11/stl.h>

#include <cstring>

#include <memory>
#include <optional>

namespace failurespot::python {

namespace {

std::string text(const QString &s)
{
    return s.toStdString();
}

// One trajectory of an open dataset. Its arrays load together on the first access and are
// kept; the numpy arrays handed out share that memory (no copy).
class Trajectory
{
public:
    Trajectory(std::shared_ptr<const RolloutDataset> dataset, int index) : m_dataset(std::move(dataset)), m_index(index) {}

    const TrajectoryInfo &info() const { return m_dataset->trajectory(m_index); }

    py::array_t<float> features()
    {
        const auto d = data();
        return rowsView(d, d->features);
    }
    py::array_t<float> actionChunks()
    {
        const auto d = data();
        const py::ssize_t H = d->chunkSize, D = d->actionDim, f = sizeof(float);
        return view(d, d->chunks.data(), {d->chunks.rows(), H, D}, {H * D * f, D * f, f});
    }
    py::array_t<float> actions()
    {
        const auto d = data();
        return rowsView(d, d->actions);
    }
    py::array_t<int> envStep()
    {
        const auto d = data();
        return py::array_t<int>(py::ssize_t(d->envStep.size()), d->envStep.data());
    }
    py::dict signals()
    {
        const auto d = data();
        py::dict out;
        for (const auto &[name, values] : d->signals)
            out[py::str(text(name))] = view(d, values.data(), {values.size()}, {py::ssize_t(sizeof(float))});
        return out;
    }
    int frameCount(int camera) const { return m_dataset->frameCount(m_index, camera); }
    py::array_t<std::uint8_t> frame(int index, int camera) const
    {
        const int count = frameCount(camera);
        if (index < 0 || index >= count)
            throw py::index_error(QStringLiteral("%1: %2: frame %3 out of range (the trajectory has %4 frames of camera %5)")
                                      .arg(m_dataset->info().path, info().key)
                                      .arg(index)
                                      .arg(count)
                                      .arg(camera)
                                      .toStdString());
        cv::Mat rgb;
        {
            py::gil_scoped_release release;
            rgb = m_dataset->frame(m_index, camera, index);
        }
        if (!rgb.isContinuous())
            rgb = rgb.clone();
        py::array_t<std::uint8_t> out({rgb.rows, rgb.cols, 3});
        std::memcpy(out.mutable_data(), rgb.data, size_t(rgb.total()) * 3);
        return out;
    }
    py::object groundTruth() const
    {
        const TrajectoryInfo &t = info();
        if (!t.hasGroundTruth)
            return py::none();
        py::dict g;
        g["t_dev"] = t.gtTDev >= 0 ? py::object(py::int_(t.gtTDev)) : py::none();
        g["t_rec"] = t.gtTRec >= 0 ? py::object(py::int_(t.gtTRec)) : py::none();
        g["mode"] = text(t.gtMode);
        return g;
    }
    std::string repr() const
    {
        const TrajectoryInfo &t = info();
        return QStringLiteral("<failurespot.Trajectory %1: task %2, T=%3, N=%4, %5>")
            .arg(t.key)
            .arg(t.taskId)
            .arg(t.numTimestamps)
            .arg(t.numSamples)
            .arg(!t.hasSuccess ? QStringLiteral("outcome unknown") : t.success ? QStringLiteral("success") : QStringLiteral("failure"))
            .toStdString();
    }

private:
    std::shared_ptr<const TrajectoryData> data()
    {
        if (!m_data) {
            // Loaded without the GIL, kept with it: two Python threads reading the same
            // trajectory load it twice at worst, never write m_data at the same time.
            std::shared_ptr<const TrajectoryData> loaded;
            {
                py::gil_scoped_release release;
                loaded = std::make_shared<const TrajectoryData>(m_dataset->loadTrajectory(m_index));
            }
            if (!m_data)
                m_data = std::move(loaded);
        }
        return m_data;
    }
    // An array over `pointer` that keeps the loaded data alive as long as it lives.
    template<class T>
    static py::array_t<T> view(const std::shared_ptr<const TrajectoryData> &d, const T *pointer, std::vector<py::ssize_t> shape,
                               std::vector<py::ssize_t> strides)
    {
        auto *keep = new std::shared_ptr<const TrajectoryData>(d);
        py::capsule owner(keep, [](void *p) { delete static_cast<std::shared_ptr<const TrajectoryData> *>(p); });
        py::array_t<T> a(std::move(shape), std::move(strides), pointer, owner);
        py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
        return a;
    }
    // A (rows, columns) array over one of the loaded row-major matrices.
    static py::array_t<float> rowsView(const std::shared_ptr<const TrajectoryData> &d, const RowMatrixXf &m)
    {
        const py::ssize_t f = sizeof(float);
        return view(d, m.data(), {m.rows(), m.cols()}, {m.cols() * f, f});
    }

    std::shared_ptr<const RolloutDataset> m_dataset;
    int m_index;
    std::shared_ptr<const TrajectoryData> m_data;
};

class Dataset
{
public:
    explicit Dataset(const std::string &path, const std::string &features = {})
    {
        py::gil_scoped_release release;
        m_dataset = openRolloutDataset(QString::fromStdString(path), QString::fromStdString(features));
    }
    int size() const { return m_dataset->size(); }
    Trajectory at(int index) const
    {
        const int n = size();
        if (index < 0)
            index += n;
        if (index < 0 || index >= n)
            throw py::index_error(QStringLiteral("%1: trajectory index out of range (%2 trajectories)").arg(m_dataset->info().path).arg(n).toStdString());
        return Trajectory(m_dataset, index);
    }
    Trajectory byKey(const std::string &key) const
    {
        const int index = m_dataset->indexOf(QString::fromStdString(key));
        if (index < 0)
            throw py::key_error(QStringLiteral("%1: no trajectory '%2'").arg(m_dataset->info().path, QString::fromStdString(key)).toStdString());
        return Trajectory(m_dataset, index);
    }
    bool contains(const std::string &key) const { return m_dataset->indexOf(QString::fromStdString(key)) >= 0; }
    std::vector<std::string> keys() const
    {
        std::vector<std::string> out;
        for (const TrajectoryInfo &t : m_dataset->trajectories())
            out.push_back(text(t.key));
        return out;
    }
    py::dict info() const
    {
        const DatasetInfo &i = m_dataset->info();
        py::dict d;
        d["path"] = text(i.path);
        d["format"] = text(i.format);
        d["policy"] = text(i.policy);
        d["chunk_size"] = i.chunkSize;
        d["exec_steps"] = i.execSteps;
        d["action_dim"] = i.actionDim;
        d["feature_dim"] = i.featureDim;
        d["trajectories"] = size();
        std::vector<std::string> signals, cameras;
        for (const QString &s : i.signalNames)
            signals.push_back(text(s));
        for (const QString &c : i.cameraNames)
            cameras.push_back(text(c));
        d["signal_names"] = signals;
        d["cameras"] = cameras;
        return d;
    }
    std::string repr() const
    {
        return QStringLiteral("<failurespot.Dataset %1: %2 trajectories of %3>")
            .arg(m_dataset->info().path)
            .arg(size())
            .arg(m_dataset->info().policy)
            .toStdString();
    }

private:
    std::shared_ptr<const RolloutDataset> m_dataset;
};

} // namespace

void bindDataset(py::module_ &m)
{
    py::class_<Trajectory>(m, "Trajectory", "One rollout of an open dataset. Arrays load on first access and are read-only views.")
        .def_property_readonly("key", [](const Trajectory &t) { return text(t.info().key); }, "The trajectory's key (its group name, e.g. 'demo_3').")
        .def_property_readonly("index", [](const Trajectory &t) { return t.info().index; }, "Position in the dataset's order.")
        .def_property_readonly("task_id", [](const Trajectory &t) { return t.info().taskId; }, "Task id (-1 when unknown).")
        .def_property_readonly("task", [](const Trajectory &t) { return text(t.info().task); }, "The language instruction.")
        .def_property_readonly(
            "success", [](const Trajectory &t) { return t.info().hasSuccess ? py::object(py::bool_(t.info().success)) : py::none(); },
            "True or False, or None when the file carries no outcome.")
        .def_property_readonly("num_timestamps", [](const Trajectory &t) { return t.info().numTimestamps; }, "T: policy queries.")
        .def_property_readonly("num_samples", [](const Trajectory &t) { return t.info().numSamples; }, "N: environment steps.")
        .def_property_readonly("features", &Trajectory::features, "The policy's hidden states h_t, float32 (T, F).")
        .def_property_readonly("action_chunks", &Trajectory::actionChunks, "The predicted action chunks, float32 (T, H, D).")
        .def_property_readonly("env_step", &Trajectory::envStep, "The environment step of each query, int32 (T,).")
        .def_property_readonly("actions", &Trajectory::actions, "The executed actions, float32 (N, D).")
        .def_property_readonly("signals", &Trajectory::signals, "Named per-timestep signals: {name: float32 (T,)}.")
        .def_property_readonly("ground_truth", &Trajectory::groundTruth,
                               "Simulated ground truth {'t_dev', 't_rec', 'mode'} (timestamp indices, None when absent), or None.")
        .def("frame_count", &Trajectory::frameCount, py::arg("camera") = 0, "Frames of a camera (0: the default camera).")
        .def("frame", &Trajectory::frame, py::arg("index"), py::arg("camera") = 0, "Frame `index` (an env step) as RGB uint8 (H, W, 3).")
        .def("__repr__", &Trajectory::repr);

    py::class_<Dataset>(m, "Dataset", "A rollout dataset opened with failurespot.open(). Metadata only until arrays are read.")
        .def_property_readonly("info", &Dataset::info, "Dataset-wide metadata: path, format, policy, chunk_size (H), exec_steps (K), ...")
        .def("__len__", &Dataset::size)
        .def("__getitem__", &Dataset::at, py::arg("index"), "The trajectory at an index (negative counts from the end).")
        .def("__getitem__", &Dataset::byKey, py::arg("key"), "The trajectory with this key.")
        .def("__contains__", &Dataset::contains, py::arg("key"))
        .def("__iter__", [](const Dataset &d) {
            py::list all;
            for (int i = 0; i < d.size(); ++i)
                all.append(py::cast(d.at(i)));
            return py::iter(all);
        })
        .def("keys", &Dataset::keys, "The trajectories' keys, in order.")
        .def("__repr__", &Dataset::repr);

    m.def("open", [](const std::string &path, const std::string &features) { return Dataset(path, features); },
          py::arg("path"), py::arg("features") = std::string(),
          "Opens a rollout dataset: a FailureSpot rollout file, a robomimic/LIBERO HDF5 file, a LeRobot dataset folder (v2.1 "
          "or v3.0), a folder of them or the pi0 JSON-lines folder. `features` names a LeRobot per-frame column to use as "
          "the features (default: its numeric features). Raises failurespot.DataError naming the file for a malformed one.");
}

} // namespace failurespot::python
