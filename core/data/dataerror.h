#pragma once

#include <QString>

#include <stdexcept>

namespace failurespot {

// The one error type of the data layer. It always says which file, and where it applies which
// trajectory and which field, so a user can find the broken part of a large rollout file.
class DataError : public std::runtime_error
{
public:
    DataError(const QString &file, const QString &trajectory, const QString &field,
              const QString &message);

    const QString &file() const { return m_file; }
    const QString &trajectory() const { return m_trajectory; }
    const QString &field() const { return m_field; }
    const QString &message() const { return m_message; }
    QString text() const { return QString::fromUtf8(what()); }

    // For a problem recorded earlier as full text (TrajectoryInfo::problems): rethrown as is.
    static DataError fromProblem(const QString &file, const QString &trajectory,
                                 const QString &problemText);

    static QString format(const QString &file, const QString &trajectory, const QString &field,
                          const QString &message);

private:
    struct Preformatted {};
    DataError(Preformatted, const QString &file, const QString &trajectory, const QString &text);

    QString m_file;
    QString m_trajectory;
    QString m_field;
    QString m_message;
};

} // namespace failurespot
