// failurespot.RolloutWriter: records rollouts step by step from a policy's evaluation loop,
// through the same RolloutWriter the simulator and the converters use.

#include "bindings.h"
#include "numpyarrays.h"

#include "data/dataerror.h"
#include "data/rolloutwriter.h"

#include <pybind11/stl.h>

#include <cstring>
#include <memory>
#include <optional>

namespace failurespot::python {

namespace {

class PyRolloutWriter
{
public:
    PyRolloutWriter(const std::string &path, const std::string &policy, int chunkSize, int execSteps, int compression)
        : m_path(QString::fromStdString(path))
    {
        DatasetInfo info;
        info.policy = QString::fromStdString(policy);
        info.chunkSize = chunkSize;
        info.execSteps = execSteps;
        m_info = info;
        m_writer = std::make_unique<RolloutWriter>(m_path, info);
        m_writer->setCompressionLevel(compression);
    }

    void begin(int taskId, const std::string &task)
    {
        requireOpen("begin");
        if (m_inTrajectory)
            throw py::value_error(where() + ": begin() while trajectory " + key() + " is open; call end(success) first");
        m_inTrajectory = true;
        m_taskId = taskId;
        m_task = QString::fromStdString(task);
        m_features.clear();
        m_chunks.clear();
        m_executed.clear();
        m_envStep.clear();
        m_frames.clear();
        m_frameHeight = m_frameWidth = 0;
    }

    void addStep(const py::handle &features, const py::handle &chunk, int envStep, const py::object &executed)
    {
        requireTrajectory("add_step");
        const auto f = floatVector(features, "features", m_featureDim);
        const auto c = floatArray(chunk, "chunk", m_info.chunkSize, m_actionDim, "H", "D");
        if (m_featureDim < 0)
            m_featureDim = int(f.shape(0));
        if (m_actionDim < 0)
            m_actionDim = int(c.shape(1));
        if (!m_envStep.empty() && envStep <= m_envStep.back())
            throw py::value_error(where() + ": env_step " + std::to_string(envStep) + " after " + std::to_string(m_envStep.back()) +
                                  ": env steps must increase");
        if (envStep < 0)
            throw py::value_error(where() + ": env_step must be >= 0, got " + std::to_string(envStep));
        std::vector<float> run;
        if (executed.is_none()) {
            run.assign(c.data(), c.data() + size_t(m_info.execSteps) * size_t(m_actionDim));
        } else {
            const auto e = floatArray(executed, "executed", -1, m_actionDim, "k", "D");
            if (e.shape(0) < 1 || e.shape(0) > m_info.execSteps)
                throw py::value_error(where() + ": executed: expected 1 to K = " + std::to_string(m_info.execSteps) + " rows, got " +
                                      std::to_string(e.shape(0)));
            run.assign(e.data(), e.data() + e.size());
        }
        m_features.insert(m_features.end(), f.data(), f.data() + f.size());
        m_chunks.insert(m_chunks.end(), c.data(), c.data() + c.size());
        m_executed.push_back(std::move(run));
        m_envStep.push_back(envStep);
    }

    void addFrame(const py::handle &value)
    {
        requireTrajectory("add_frame");
        if (!py::isinstance<py::array>(value))
            throw py::value_error("rgb: expected a uint8 array of shape (H, W, 3)");
        const py::array a = py::reinterpret_borrow<py::array>(value);
        if (!a.dtype().is(py::dtype::of<std::uint8_t>()) || a.ndim() != 3 || a.shape(2) != 3)
            throw py::value_error("rgb: expected a uint8 array of shape (H, W, 3), got " + std::string(py::str(a.dtype())) + " of shape " +
                                  shapeText(a));
        if (!m_frames.empty() && (a.shape(0) != m_frameHeight || a.shape(1) != m_frameWidth))
            throw py::value_error("rgb: expected shape (" + std::to_string(m_frameHeight) + ", " + std::to_string(m_frameWidth) +
                                  ", 3) like the trajectory's first frame, got " + shapeText(a));
        m_frameHeight = int(a.shape(0));
        m_frameWidth = int(a.shape(1));
        const auto c = py::array_t<std::uint8_t, py::array::c_style>::ensure(a);
        m_frames.insert(m_frames.end(), c.data(), c.data() + c.size());
    }

    std::string end(bool success)
    {
        requireTrajectory("end");
        if (m_envStep.empty())
            throw py::value_error(where() + ": trajectory " + key() + " has no steps; call add_step() before end()");
        const int T = int(m_envStep.size()), D = m_actionDim;
        TrajectoryData data;
        data.chunkSize = m_info.chunkSize;
        data.actionDim = D;
        data.envStep = m_envStep;
        data.features = Eigen::Map<const RowMatrixXf>(m_features.data(), T, m_featureDim);
        data.chunks = Eigen::Map<const RowMatrixXf>(m_chunks.data(), T, m_info.chunkSize * D);
        // The executed actions: each query's run from its env step, up to the next query's.
        const int frames = int(m_frames.size() / (size_t(std::max(1, m_frameHeight * m_frameWidth)) * 3));
        int n = 0;
        for (int i = 0; i < T; ++i) {
            const int rows = int(m_executed[size_t(i)].size()) / D;
            const int until = i + 1 < T ? m_envStep[size_t(i) + 1] : m_envStep[size_t(i)] + rows;
            if (m_envStep[size_t(i)] + rows < until)
                throw py::value_error(where() + ": step " + std::to_string(i) + " at env_step " + std::to_string(m_envStep[size_t(i)]) +
                                      " executes " + std::to_string(rows) + " actions but the next query is at env_step " +
                                      std::to_string(until) + "; pass executed= with the actions actually run");
            n = std::max(n, until);
        }
        if (!m_frames.empty()) {
            if (frames < m_envStep.back() + 1)
                throw py::value_error(where() + ": " + std::to_string(frames) + " frames, but the last query is at env step " +
                                      std::to_string(m_envStep.back()) + " (one frame per env step)");
            n = std::min(n, frames);
            if (frames > n)
                throw py::value_error(where() + ": " + std::to_string(frames) + " frames for " + std::to_string(n) +
                                      " executed actions (one frame per env step)");
        }
        data.actions.resize(n, D);
        for (int i = 0; i < T; ++i) {
            const int rows = int(m_executed[size_t(i)].size()) / D;
            for (int h = 0; h < rows && m_envStep[size_t(i)] + h < n; ++h)
                data.actions.row(m_envStep[size_t(i)] + h) = Eigen::Map<const Eigen::RowVectorXf>(m_executed[size_t(i)].data() + h * D, D);
        }
        TrajectoryInfo info;
        info.key = QString::fromStdString(key());
        info.taskId = m_taskId;
        info.task = m_task;
        info.numSamples = n;
        info.numTimestamps = T;
        info.success = success;
        info.hasSuccess = true;
        info.hasFeatures = info.hasChunks = info.hasActions = true;
        FrameBlock block;
        if (!m_frames.empty())
            block = FrameBlock{m_frames.data(), frames, m_frameHeight, m_frameWidth};
        {
            py::gil_scoped_release release;
            m_writer->writeTrajectory(info, data, block);
        }
        const std::string written = key();
        ++m_count;
        m_inTrajectory = false;
        return written;
    }

    void close()
    {
        if (!m_writer)
            return;
        if (m_inTrajectory)
            throw py::value_error(where() + ": close() while trajectory " + key() + " is open; call end(success) first");
        if (m_count == 0)
            throw py::value_error(where() + ": no trajectory was recorded; the file is not written");
        py::gil_scoped_release release;
        m_writer->finish();
        m_writer.reset();
    }

    // Drops everything: the temporary file is removed and nothing appears at the path.
    void abort() { m_writer.reset(); }

    bool closed() const { return !m_writer; }
    int count() const { return m_count; }
    std::string path() const { return m_path.toStdString(); }

private:
    std::string key() const { return "demo_" + std::to_string(m_count); }
    std::string where() const { return m_path.toStdString(); }
    void requireOpen(const char *call) const
    {
        if (!m_writer)
            throw py::value_error(where() + ": " + call + "() on a closed writer");
    }
    void requireTrajectory(const char *call) const
    {
        requireOpen(call);
        if (!m_inTrajectory)
            throw py::value_error(where() + ": " + call + "() outside a trajectory; call begin(task_id, task) first");
    }

    QString m_path;
    DatasetInfo m_info;
    std::unique_ptr<RolloutWriter> m_writer;
    int m_featureDim = -1, m_actionDim = -1;
    int m_count = 0;
    bool m_inTrajectory = false;
    int m_taskId = -1;
    QString m_task;
    std::vector<float> m_features, m_chunks;
    std::vector<std::vector<float>> m_executed;
    std::vector<int> m_envStep;
    std::vector<std::uint8_t> m_frames;
    int m_frameHeight = 0, m_frameWidth = 0;
};

} // namespace

void bindWriter(py::module_ &m)
{
    py::class_<PyRolloutWriter>(m, "RolloutWriter",
                                "Records rollouts into a FailureSpot rollout file, one trajectory at a time. The file is written under "
                                "PATH.partial and renamed to PATH only by close() (or leaving a `with` block without an exception); a "
                                "writer that is not closed leaves nothing at PATH.")
        .def(py::init<const std::string &, const std::string &, int, int, int>(), py::arg("path"), py::kw_only(), py::arg("policy"),
             py::arg("chunk_size"), py::arg("exec_steps"), py::arg("compression") = 4,
             "path: the .h5 file to write; policy: its name (pi0, openvla, ...); chunk_size: H, actions per predicted chunk; "
             "exec_steps: K <= H, actions executed per query; compression: gzip level 0-9.")
        .def("begin", &PyRolloutWriter::begin, py::arg("task_id"), py::arg("task") = std::string(),
             "Starts a trajectory (named demo_0, demo_1, ...) of a task id and its language instruction.")
        .def("add_step", &PyRolloutWriter::addStep, py::arg("features"), py::arg("chunk"), py::arg("env_step"),
             py::arg("executed") = py::none(),
             "Records one policy query: features float32 (F,), the predicted chunk float32 (H, D), the env step it was made at; "
             "executed: the actions actually run, float32 (k, D) with k <= K (default: the chunk's first K).")
        .def("add_frame", &PyRolloutWriter::addFrame, py::arg("rgb"), "Appends the camera frame of the next env step, uint8 (H, W, 3).")
        .def("end", &PyRolloutWriter::end, py::arg("success"), "Ends the trajectory with its outcome and writes it; returns its key.")
        .def("close", &PyRolloutWriter::close, "Finishes the file and renames it into place.")
        .def("abort", &PyRolloutWriter::abort, "Drops the file: nothing is left at the path.")
        .def_property_readonly("closed", &PyRolloutWriter::closed, "True after close() or abort().")
        .def_property_readonly("count", &PyRolloutWriter::count, "Trajectories written so far.")
        .def_property_readonly("path", &PyRolloutWriter::path, "The final path of the file.")
        .def("__enter__", [](PyRolloutWriter &w) -> PyRolloutWriter & { return w; }, py::return_value_policy::reference)
        .def("__exit__", [](PyRolloutWriter &w, const py::object &type, const py::object &, const py::object &) {
            if (type.is_none())
                w.close();
            else
                w.abort();
            return false;
        });
}

} // namespace failurespot::python
