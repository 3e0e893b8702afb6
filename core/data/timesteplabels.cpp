#include "timesteplabels.h"

#include <algorithm>

namespace failurespot {

Eigen::VectorXf timestepLabels(int T, bool failed, int tDev, int tRec)
{
    Eigen::VectorXf y = Eigen::VectorXf::Zero(T);
    if (tDev < 0)
        return y;
    const int end = failed ? T : std::min(tRec < 0 ? T : tRec, T);
    for (int t = std::max(tDev, 0); t < end; ++t)
        y[t] = 1.0f;
    return y;
}

} // namespace failurespot
