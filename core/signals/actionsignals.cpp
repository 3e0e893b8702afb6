#include "actionsignals.h"

#include <algorithm>

namespace failurespot {

ActionSignals computeActionSignals(const Eigen::Ref<const RowMatrixXf> &chunks, int chunkSize,
                                   int execSteps, int actionDim)
{
    const Eigen::Index T = chunks.rows();
    const int H = chunkSize, K = execSteps, D = actionDim;
    ActionSignals out;
    out.consistency = Eigen::VectorXf::Zero(T);
    out.magnitude.resize(T);
    out.execMagnitude.resize(T);
    const int M = std::min(K, H - K);
    auto action = [&](Eigen::Index t, int h) { return chunks.row(t).segment(h * D, D); };
    for (Eigen::Index t = 0; t < T; ++t) {
        float full = 0.0f, executed = 0.0f;
        for (int h = 0; h < H; ++h) {
            const float norm = action(t, h).norm();
            full += norm;
            if (h < K)
                executed += norm;
        }
        out.magnitude[t] = full / float(H);
        out.execMagnitude[t] = executed / float(K);
        if (t == 0)
            continue;
        if (M > 0) {
            float sum = 0.0f;
            // 1-based a_{t-1}^{K+j} is 0-based index K + j - 1; a_t^j is j - 1.
            for (int j = 1; j <= M; ++j)
                sum += (action(t - 1, K + j - 1) - action(t, j - 1)).norm();
            out.consistency[t] = sum / float(M);
        } else {
            out.consistency[t] = (action(t - 1, H - 1) - action(t, 0)).norm();
        }
    }
    return out;
}

Eigen::VectorXf exponentialMovingAverage(const Eigen::Ref<const Eigen::VectorXf> &u, float beta)
{
    Eigen::VectorXf e(u.size());
    for (Eigen::Index t = 0; t < u.size(); ++t)
        e[t] = t == 0 ? u[0] : beta * e[t - 1] + (1.0f - beta) * u[t];
    return e;
}

Eigen::VectorXf combineSignals(const ActionSignals &s, const SignalWeights &w)
{
    const Eigen::VectorXf c = s.consistency + exponentialMovingAverage(s.consistency, w.beta);
    const Eigen::VectorXf r = s.magnitude + exponentialMovingAverage(s.magnitude, w.beta);
    const Eigen::VectorXf re = s.execMagnitude + exponentialMovingAverage(s.execMagnitude, w.beta);
    return c + w.eta1 * r + w.eta2 * re;
}

} // namespace failurespot
