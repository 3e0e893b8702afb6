#pragma once

#include <QSettings>
#include <QString>
#include <QVariant>

#include <type_traits>
#include <utility>

namespace failurespot {

// One typed setting with a namespaced key ("labeling/retrainEvery") and its default, so a key
// string and its type are written once. Reads go through QSettings each time: QSettings caches
// in memory and writes back on its own timer, and every reader sees changes made elsewhere.
template <typename T>
class SettingValue
{
public:
    SettingValue(QString key, T defaultValue)
        : m_key(std::move(key))
        , m_default(std::move(defaultValue))
    {
    }

    T get() const
    {
        const QVariant stored = QSettings().value(m_key);
        if (!stored.isValid()) {
            return m_default;
        }
        // INI files hand everything back as strings; a value that no longer parses (edited by
        // hand, or an older type) falls back to the default rather than to zero.
        if constexpr (std::is_enum_v<T>) {
            bool ok = false;
            const int raw = stored.toInt(&ok);
            return ok ? static_cast<T>(raw) : m_default;
        } else if constexpr (std::is_same_v<T, bool>) {
            return stored.toBool();
        } else if constexpr (std::is_integral_v<T>) {
            bool ok = false;
            const qlonglong raw = stored.toLongLong(&ok);
            return ok ? static_cast<T>(raw) : m_default;
        } else if constexpr (std::is_floating_point_v<T>) {
            bool ok = false;
            const double raw = stored.toDouble(&ok);
            return ok ? static_cast<T>(raw) : m_default;
        } else {
            return stored.canConvert<T>() ? stored.value<T>() : m_default;
        }
    }

    void set(const T &value) const
    {
        if constexpr (std::is_enum_v<T>) {
            QSettings().setValue(m_key, static_cast<int>(value));
        } else {
            QSettings().setValue(m_key, QVariant::fromValue(value));
        }
    }

    // Forgets the stored value, so get() follows the default again.
    void reset() const { QSettings().remove(m_key); }

    QString key() const { return m_key; }
    T defaultValue() const { return m_default; }

private:
    QString m_key;
    T m_default;
};

} // namespace failurespot
