#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace failurespot {

// Values (a dataset's loaded data) built on first use by whichever worker needs them first.
// A worker asking for a value another worker is building waits for it; values of different
// slots build at the same time. A build that throws leaves the slot empty, so the next
// asker retries (and gets the same error).
template<class T>
class LoadOnce
{
public:
    explicit LoadOnce(size_t slots)
    {
        for (size_t k = 0; k < slots; ++k)
            m_slots.push_back(std::make_unique<Slot>());
    }

    const T &get(size_t slot, const std::function<T()> &build)
    {
        Slot &s = *m_slots.at(slot);
        std::lock_guard lock(s.mutex);
        if (!s.value)
            s.value = std::make_unique<T>(build());
        return *s.value;
    }

private:
    struct Slot
    {
        std::mutex mutex;
        std::unique_ptr<T> value;
    };
    std::vector<std::unique_ptr<Slot>> m_slots;
};

} // namespace failurespot
