#include "framecache.h"

#include <algorithm>

namespace failurespot {

FrameCache::FrameCache(int capacity)
    : m_capacity(std::max(1, capacity))
{
}

FrameCache::Key FrameCache::makeKey(int trajectory, int camera, int frame)
{
    return (Key(std::uint32_t(trajectory) & 0xffffffu) << 40) | (Key(std::uint32_t(camera) & 0xffu) << 32)
           | Key(std::uint32_t(frame));
}

std::optional<cv::Mat> FrameCache::find(int trajectory, int camera, int frame)
{
    std::lock_guard lock(m_mutex);
    auto it = m_index.find(makeKey(trajectory, camera, frame));
    if (it == m_index.end())
        return std::nullopt;
    m_entries.splice(m_entries.begin(), m_entries, it->second);
    return it->second->image;
}

void FrameCache::insert(int trajectory, int camera, int frame, const cv::Mat &image)
{
    std::lock_guard lock(m_mutex);
    const Key key = makeKey(trajectory, camera, frame);
    if (auto it = m_index.find(key); it != m_index.end()) {
        it->second->image = image;
        m_entries.splice(m_entries.begin(), m_entries, it->second);
        return;
    }
    m_entries.push_front(Entry{key, image});
    m_index.emplace(key, m_entries.begin());
    evictLocked();
}

void FrameCache::clear()
{
    std::lock_guard lock(m_mutex);
    m_entries.clear();
    m_index.clear();
}

void FrameCache::setCapacity(int capacity)
{
    std::lock_guard lock(m_mutex);
    m_capacity = std::max(1, capacity);
    evictLocked();
}

int FrameCache::capacity() const
{
    std::lock_guard lock(m_mutex);
    return m_capacity;
}

int FrameCache::size() const
{
    std::lock_guard lock(m_mutex);
    return int(m_entries.size());
}

void FrameCache::evictLocked()
{
    while (int(m_entries.size()) > m_capacity) {
        m_index.erase(m_entries.back().key);
        m_entries.pop_back();
    }
}

} // namespace failurespot
