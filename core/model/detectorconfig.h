#pragma once

#include <QString>

#include <vector>

namespace failurespot {

enum class DetectorKind { Mlp, Lstm };

// Architecture of a failure detector p_t = f(h_1..h_t). Defaults follow the method: MLP
// Linear(F,256)-ReLU-Linear(256,1)-sigmoid; LSTM one layer of 256, Linear and sigmoid per step.
struct DetectorConfig
{
    DetectorKind kind = DetectorKind::Mlp;
    int inputDim = 0;                  // F
    std::vector<int> hiddenLayers{256}; // MLP widths
    int lstmHidden = 256;
    float dropout = 0.0f;              // MLP, between hidden layers, training only

    QString describe() const;
};

QString detectorKindName(DetectorKind kind);
bool parseDetectorKind(const QString &name, DetectorKind &kind);

} // namespace failurespot
