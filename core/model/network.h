#pragma once

#include "detectorconfig.h"

#include "data/trajectory.h"

#include <Eigen/Core>

#include <memory>
#include <random>
#include <vector>

namespace failurespot {

// A batch of whole or partial trajectories: rows are timesteps, trajectory j occupies rows
// [offsets[j], offsets[j+1]) in time order. The MLP ignores the grouping; the LSTM runs its
// recurrence within each segment, so p_t depends on h_1..h_t of its own trajectory only.
struct Batch
{
    RowMatrixXf inputs;       // n x F (already normalised)
    std::vector<int> offsets; // segments + 1 entries, offsets.front() == 0, back() == n
};

// A detector network with all parameters in one flat vector, so the optimiser, the model file
// and the gradient check treat every architecture alike.
class Network
{
public:
    virtual ~Network() = default;

    static std::unique_ptr<Network> create(const DetectorConfig &config);

    const DetectorConfig &config() const { return m_config; }
    Eigen::VectorXf &parameters() { return m_parameters; }
    const Eigen::VectorXf &parameters() const { return m_parameters; }

    // Fresh weights: uniform(-1/sqrt(fan_in), 1/sqrt(fan_in)) as PyTorch's default for Linear
    // and LSTM layers.
    virtual void initialise(std::mt19937 &rng) = 0;

    // Logits for every row of the batch. `training` enables dropout (using rng). Keeps what
    // backward() needs.
    virtual Eigen::VectorXf forward(const Batch &batch, bool training, std::mt19937 *rng) = 0;

    // Gradient of the loss w.r.t. the parameters, given d loss / d logit per row of the last
    // forward batch. Overwrites `gradient` (same size as parameters()).
    virtual void backward(const Eigen::Ref<const Eigen::VectorXf> &dLogits, Eigen::VectorXf &gradient) = 0;

protected:
    explicit Network(const DetectorConfig &config) : m_config(config) {}
    DetectorConfig m_config;
    Eigen::VectorXf m_parameters;
};

} // namespace failurespot
