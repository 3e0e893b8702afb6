#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <list>
#include <mutex>
#include <optional>
#include <unordered_map>

namespace failurespot {

// A small thread-safe LRU cache of decoded frames keyed by (trajectory, frame index), so that
// stepping back and forth around the playhead does not decode the same frame twice.
class FrameCache
{
public:
    explicit FrameCache(int capacity = 64);

    std::optional<cv::Mat> find(int trajectory, int frame);
    void insert(int trajectory, int frame, const cv::Mat &image);
    void clear();
    void setCapacity(int capacity);
    int capacity() const;
    int size() const;

private:
    using Key = std::uint64_t;
    static Key makeKey(int trajectory, int frame);
    void evictLocked();

    struct Entry
    {
        Key key;
        cv::Mat image;
    };
    mutable std::mutex m_mutex;
    int m_capacity;
    std::list<Entry> m_entries; // most recently used first
    std::unordered_map<Key, std::list<Entry>::iterator> m_index;
};

} // namespace failurespot
