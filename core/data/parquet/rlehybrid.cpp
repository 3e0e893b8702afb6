#include "rlehybrid.h"

namespace failurespot::parquet {

RleHybridReader::RleHybridReader(const uint8_t *data, size_t size, int bitWidth)
    : m_data(data), m_size(size), m_width(bitWidth)
{
    if (bitWidth < 0 || bitWidth > 32)
        m_status = Status::Corrupt;
    else
        m_mask = bitWidth == 32 ? 0xffffffffULL : ((1ULL << bitWidth) - 1);
}

bool RleHybridReader::startRun()
{
    if (m_status != Status::Ok)
        return false;
    if (m_width == 0) { // every value is 0 and takes no bits
        m_packed = false;
        m_value = 0;
        m_left = UINT64_MAX;
        return true;
    }
    // A loop, not a recursion, over runs of no values: a corrupt page can hold millions.
    while (m_left == 0) {
        uint64_t header = 0;
        for (int shift = 0;; shift += 7) {
            if (m_pos >= m_size)
                return stop(Status::Truncated);
            if (shift > 63)
                return stop(Status::Corrupt);
            const uint8_t b = m_data[m_pos++];
            header |= uint64_t(b & 0x7f) << shift;
            if (!(b & 0x80))
                break;
        }
        const size_t left = m_size - m_pos;
        if (header & 1) { // bit-packed: (header >> 1) groups of 8 values, LSB first
            // Each group takes bitWidth >= 1 bytes, so more groups than bytes left is cut short;
            // checked first, or groups * bitWidth could wrap around 64 bits and pass the second check.
            const uint64_t groups = header >> 1;
            if (groups > left || groups * uint64_t(m_width) > left)
                return stop(Status::Truncated);
            m_packed = true;
            m_left = groups * 8;
            m_byte = m_pos;
            m_buffer = 0;
            m_bits = 0;
            m_pos += size_t(groups * uint64_t(m_width));
            continue;
        }
        // A run: one value, little-endian in ceil(bitWidth / 8) bytes.
        const size_t valueBytes = size_t(m_width + 7) / 8;
        if (valueBytes > left)
            return stop(Status::Truncated);
        uint32_t value = 0;
        for (size_t i = 0; i < valueBytes; ++i)
            value |= uint32_t(m_data[m_pos + i]) << (8 * i);
        m_pos += valueBytes;
        if (m_width < 32 && value >> m_width)
            return stop(Status::Corrupt);
        m_packed = false;
        m_value = value;
        m_left = header >> 1;
    }
    return true;
}

int bitWidthFor(int maxValue)
{
    int width = 0;
    while ((1 << width) <= maxValue && width < 32)
        ++width;
    return width;
}

} // namespace failurespot::parquet
