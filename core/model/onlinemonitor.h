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
class OnlineMonitor
{
public:
    explicit OnlineMonitor(const Detector &detector);
    ~OnlineMonitor();

    // The detector's score at this step (Detector::score: p_t, or the running s_t of a
    // cumulative detector), what the band and alarms compare.
    float step(const Eigen::Ref<const Eigen::RowVectorXf> &features);
    float lastProbability() const { return m_lastProbability; } // p_t of the last step
    void reset();
    int stepsSinceReset() const { return m_steps; }

private:
    Detector m_detector;
    std::unique_ptr<Network> m_network;
    const LstmNetwork *m_lstm = nullptr;
    Eigen::RowVectorXf m_input, m_hidden, m_cell, m_gates;
    struct Scratch;
    std::unique_ptr<Scratch> m_scratch;
    int m_steps = 0;
    float m_lastProbability = 0.0f;
    double m_cumulative = 0.0; // s_t, summed in double so long episodes match score()
};

} // namespace failurespot
