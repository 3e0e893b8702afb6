#pragma once

#include "detector.h"

#include <Eigen/Core>

#include <memory>

namespace failurespot {

class Network;
class LstmNetwork;

// The deployed form of a detector: feed h_t as the policy produces it, get p_t before the
// action runs. Constant work per step (the LSTM keeps its state between steps); reset() at
// the start of every episode. Gives the same numbers as Detector::score on the whole
// trajectory (up to float summation order, < 1e-6).
//
// A task-normalised detector maps h_t by the statistics of the episode's task (reset(task));
// observeUnlabeled() adds a finished rollout of a task to them, so a new task's own statistics
// replace the pooled fallback once it has rollouts, with no label. A projected detector
// (TaskProject-MLP) maps every step by its one projection, whatever the task. The monitor keeps
// its own copy of the detector: updates change this monitor only (detector() is what to save).
class OnlineMonitor
{
public:
    explicit OnlineMonitor(const Detector &detector, const QString &task = {});
    ~OnlineMonitor();

    // The detector's score at this step (Detector::score: p_t, or the running s_t of a
    // cumulative detector), what the band and alarms compare.
    float step(const Eigen::Ref<const Eigen::RowVectorXf> &features);
    float lastProbability() const { return m_lastProbability; } // p_t of the last step
    void reset();
    // A new episode of `task` (a task key, taskKey(); "" uses the pooled statistics).
    void reset(const QString &task);
    const QString &task() const { return m_task; }
    int stepsSinceReset() const { return m_steps; }

    // Adds the unlabeled rows (T x F) of one rollout of `task` to the detector's statistics
    // and recomputes them, effective from the next step. Throws std::invalid_argument for a
    // detector without task statistics (Detector::requireTaskStatistics), a wrong width or a
    // non-finite value. Not during step()
    // from another thread (one monitor is one stream).
    void observeUnlabeled(const QString &task, const Eigen::Ref<const RowMatrixXf> &rows);
    const Detector &detector() const { return m_detector; }

private:
    Detector m_detector;
    std::unique_ptr<Network> m_network;
    const LstmNetwork *m_lstm = nullptr;
    Eigen::RowVectorXf m_input, m_hidden, m_cell, m_gates;
    struct Scratch;
    std::unique_ptr<Scratch> m_scratch;
    QString m_task;
    int m_steps = 0;
    float m_lastProbability = 0.0f;
    double m_cumulative = 0.0; // s_t, summed in double so long episodes match score()
};

} // namespace failurespot
