#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <list>
#include <mutex>
#include <optional>
#include <unordered_map>

namespace failurespot {

// A small thread-safe LRU cache of decoded frames keyed by (trajectory, camera, frame index), so
// that stepping back and forth around the playhead does not decode the same frame twice. The
// two-index calls address camera 0, the default camera.
class FrameCache
{
public:
    explicit FrameCache(int capacity = 64);

    std::optional<cv::Mat> find(int trajectory, int frame) { return find(trajectory, 0, frame); }
    void insert(int trajectory, int frame, const cv::Mat &image) { insert(trajectory, 0, frame, image); }
    std::optional<cv::Mat> find(int trajectory, int camera, int frame);
    void insert(int trajectory, int camera, int frame, const cv::Mat &image);
    void clear();
    void setCapacity(int capacity);
    int capacity() const;
    int size() const;

private:
    using Key = std::uint64_t;
    // Trajectory in the top 24 bits, camera in the next 8, frame in the low 32.
    static Key makeKey(int trajectory, int camera, int frame);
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
