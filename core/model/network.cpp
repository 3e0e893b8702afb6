#include "network.h"

#include "lstmnetwork.h"
#include "mlpnetwork.h"

namespace failurespot {

std::unique_ptr<Network> Network::create(const DetectorConfig &config)
{
    if (config.kind == DetectorKind::Lstm)
        return std::make_unique<LstmNetwork>(config);
    return std::make_unique<MlpNetwork>(config);
}

} // namespace failurespot
