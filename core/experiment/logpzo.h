#pragma once

#include "data/trajectory.h"
#include "model/detector.h"

#include <Eigen/Core>

#include <atomic>
#include <random>
#include <vector>

namespace failurespot {

// The LogpZO baseline of FAIL-Detect (Xu et al., "Can we detect failures without failure
// data?"): a flow-matching velocity field v(x, tau) learnt on per-timestep representations,
// with the path x_tau = (1 - tau) x + tau z, z ~ N(0, I), tau ~ U(0, 1), target z - x. A
// timestep's score is logpZO(x) = ||x + v(x, 0)||^2, the squared norm of the one-step estimate
// of the noise endpoint; in-distribution points land near the origin.

struct LogpZoOptions
{
    int hidden = 256;
    int epochs = 30;
    int batchRows = 512;
    float learningRate = 1e-3f; // Adam
    unsigned seed = 0;
    // Checked between batches (set from any thread): fitting stops within one batch.
    const std::atomic<bool> *cancel = nullptr;
};

// v(x, tau) as an MLP on [x, sin(pi 2^k tau), cos(pi 2^k tau), k < kFrequencies] with two SiLU
// hidden layers and a linear output of size F. The reference uses a 1-D conv UNet over the
// embedding; the representations here are unstructured vectors, so a plain MLP is the
// smaller, equivalent-in-spirit choice. SiLU rather than ReLU keeps the field smooth in x,
// which matters because the score evaluates it off the training data, and makes the gradient
// check exact (no kinks). All weights live in one flat vector, as the detectors' networks.
class LogpZoNetwork
{
public:
    static constexpr int kFrequencies = 4;

    LogpZoNetwork() = default;
    LogpZoNetwork(int features, int hidden);

    int features() const { return m_features; }
    int hidden() const { return m_hidden; }
    Eigen::VectorXf &parameters() { return m_parameters; }
    const Eigen::VectorXf &parameters() const { return m_parameters; }

    // Uniform(-1/sqrt(fan_in), 1/sqrt(fan_in)), PyTorch's Linear default.
    void initialise(std::mt19937 &rng);

    // v for every row of x (n x F) at the per-row times tau (n); keeps what backward() needs.
    RowMatrixXf forward(const RowMatrixXf &x, const Eigen::VectorXf &tau);
    // Gradient w.r.t. the parameters given d loss / d v (n x F) of the last forward call.
    // Overwrites `gradient`.
    void backward(const RowMatrixXf &dVelocity, Eigen::VectorXf &gradient);
    // forward() without keeping anything: const, safe from several threads at once.
    RowMatrixXf velocity(const RowMatrixXf &x, const Eigen::VectorXf &tau) const;

private:
    struct Cache
    {
        RowMatrixXf input, z1, a1, z2, a2; // pre- and post-SiLU activations
    };
    RowMatrixXf run(const RowMatrixXf &x, const Eigen::VectorXf &tau, Cache &cache) const;

    int m_features = 0, m_hidden = 0;
    Eigen::Index m_w1 = 0, m_b1 = 0, m_w2 = 0, m_b2 = 0, m_w3 = 0, m_b3 = 0; // offsets
    Eigen::VectorXf m_parameters;
    Cache m_cache;
};

// The flow-matching loss mean_r ||velocity_r - target_r||^2 and its derivative w.r.t. velocity.
double flowMatchingLoss(const RowMatrixXf &velocity, const RowMatrixXf &target, RowMatrixXf &dVelocity);

// One flow fitted on a set of rows, z-scored with those rows' own statistics.
class LogpZoModel
{
public:
    // Throws std::invalid_argument for no rows. Returns false when cancelled; the model is
    // then left unfitted. Deterministic for a seed (on one machine and thread count).
    bool fit(const RowMatrixXf &rows, const LogpZoOptions &options);
    // logpZO of every row (raw features, n x F): unbounded, larger = less like the training rows.
    Eigen::VectorXf score(const Eigen::Ref<const RowMatrixXf> &rows) const;
    bool isFitted() const { return m_fitted; }

    const LogpZoNetwork &network() const { return m_network; }
    const std::vector<double> &lossHistory() const { return m_lossHistory; } // per epoch

private:
    FeatureScaler m_scaler;
    LogpZoNetwork m_network;
    std::vector<double> m_lossHistory;
    bool m_fitted = false;
};

// The two LogpZO rows of the paper's table. Without failure rows, FAIL-Detect's detector:
// score = logpZO_success(x). With them, SAFE's variant: a second flow on the failed rollouts'
// rows and score = logpZO_success(x) - logpZO_failure(x). Either way larger = more likely a
// failure; the scores are unbounded reals (the metrics rank them, the conformal band takes any
// real curve).
class LogpZoDetector
{
public:
    // Returns false when cancelled (the detector is then unfitted).
    bool fit(const RowMatrixXf &successRows, const RowMatrixXf &failureRows, const LogpZoOptions &options);
    Eigen::VectorXf score(const Eigen::Ref<const RowMatrixXf> &rows) const;
    bool isFitted() const { return m_success.isFitted(); }
    bool usesFailures() const { return m_failure.isFitted(); }

private:
    LogpZoModel m_success, m_failure;
};

} // namespace failurespot
