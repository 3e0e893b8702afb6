#include "dataerror.h"

namespace failurespot {

DataError::DataError(const QString &file, const QString &trajectory, const QString &field,
                     const QString &message)
    : std::runtime_error(format(file, trajectory, field, message).toStdString())
    , m_file(file)
    , m_trajectory(trajectory)
    , m_field(field)
    , m_message(message)
{
}

DataError::DataError(Preformatted, const QString &file, const QString &trajectory,
                     const QString &text)
    : std::runtime_error(text.toStdString())
    , m_file(file)
    , m_trajectory(trajectory)
    , m_message(text)
{
}

DataError DataError::fromProblem(const QString &file, const QString &trajectory,
                                 const QString &problemText)
{
    return DataError(Preformatted{}, file, trajectory, problemText);
}

QString DataError::format(const QString &file, const QString &trajectory, const QString &field,
                          const QString &message)
{
    QString text = file.isEmpty() ? QStringLiteral("<no file>") : file;
    if (!trajectory.isEmpty())
        text += QStringLiteral(": trajectory '%1'").arg(trajectory);
    if (!field.isEmpty())
        text += QStringLiteral(": field '%1'").arg(field);
    return text + QStringLiteral(": ") + message;
}

} // namespace failurespot
