#include "storeerror.h"

#include "data/dataerror.h"

namespace failurespot {

StoreError::StoreError(Kind kind, const QString &database, const QString &trajectory, const QString &field,
                       const QString &message)
    : std::runtime_error(DataError::format(database, trajectory, field, message).toStdString())
    , m_kind(kind)
    , m_trajectory(trajectory)
    , m_field(field)
{
}

} // namespace failurespot
