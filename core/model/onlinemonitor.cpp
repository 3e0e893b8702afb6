#include "onlinemonitor.h"

#include "lstmnetwork.h"
#include "network.h"

#include <cmath>
#include <stdexcept>

namespace failurespot {

struct OnlineMonitor::Scratch
{
    Batch batch; // one row, reused so the MLP path does not allocate per step
};

OnlineMonitor::OnlineMonitor(const Detector &detector, const QString &task)
    : m_detector(detector)
    , m_network(Network::create(detector.config))
    , m_scratch(std::make_unique<Scratch>())
{
    m_network->parameters() = detector.parameters;
    m_lstm = dynamic_cast<const LstmNetwork *>(m_network.get());
    m_scratch->batch.inputs.resize(1, detector.config.inputDim);
    m_scratch->batch.offsets = {0, 1};
    reset(task);
}

OnlineMonitor::~OnlineMonitor() = default;

void OnlineMonitor::reset(const QString &task)
{
    m_task = task;
    reset();
}

void OnlineMonitor::observeUnlabeled(const QString &task, const Eigen::Ref<const RowMatrixXf> &rows)
{
    m_detector.requireTaskStatistics();
    m_detector.taskNormalizer->observe(task, rows);
    m_detector.taskNormalizer->finalize();
}

void OnlineMonitor::reset()
{
    const int H = m_detector.config.lstmHidden;
    m_hidden = Eigen::RowVectorXf::Zero(H);
    m_cell = Eigen::RowVectorXf::Zero(H);
    m_gates.resize(4 * H);
    m_steps = 0;
    m_lastProbability = 0.0f;
    m_cumulative = 0.0;
}

float OnlineMonitor::step(const Eigen::Ref<const Eigen::RowVectorXf> &features)
{
    RowMatrixXf &row = m_scratch->batch.inputs;
    row.row(0) = features;
    m_detector.normalise(row, m_task);
    float logit = 0.0f;
    if (m_lstm) {
        logit = m_lstm->step(row.row(0), m_hidden, m_cell, m_gates);
    } else {
        logit = m_network->forward(m_scratch->batch, false, nullptr)[0];
    }
    ++m_steps;
    m_lastProbability = 1.0f / (1.0f + std::exp(-logit));
    if (!m_detector.scoresCumulatively())
        return m_lastProbability;
    m_cumulative += m_lastProbability;
    return float(m_cumulative);
}

} // namespace failurespot
