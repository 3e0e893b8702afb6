#pragma once

#include <cstddef>
#include <cstdint>

namespace failurespot::parquet {

// Parquet's RLE/bit-packed hybrid encoding (definition and repetition levels, dictionary
// indices), read one value at a time: runs of `header >> 1` repeated values when the header's
// low bit is 0, else groups of eight bit-packed values. Nothing is held but the position, so a
// page's levels and indices are walked side by side without decoding any of them into memory.
class RleHybridReader
{
public:
    enum class Status {
        Ok,
        Truncated, // the bytes end before the value asked for
        Corrupt,   // a bit width outside [0, 32], a run value wider than it, a header overflowing 64 bits
    };

    RleHybridReader() = default;
    RleHybridReader(const uint8_t *data, size_t size, int bitWidth);

    // The next value; false (and status() says why) when there is none.
    bool next(uint32_t &value)
    {
        if (m_left == 0 && !startRun())
            return false;
        --m_left;
        if (!m_packed) {
            value = m_value;
            return true;
        }
        while (m_bits < m_width) {
            m_buffer |= uint64_t(m_data[m_byte++]) << m_bits;
            m_bits += 8;
        }
        value = uint32_t(m_buffer & m_mask);
        m_buffer >>= m_width;
        m_bits -= m_width;
        return true;
    }

    Status status() const { return m_status; }

private:
    bool startRun();
    bool stop(Status why)
    {
        m_status = why;
        return false;
    }

    const uint8_t *m_data = nullptr;
    size_t m_size = 0;
    size_t m_pos = 0;    // the next run's header
    int m_width = 0;
    uint64_t m_mask = 0;
    Status m_status = Status::Ok;
    uint64_t m_left = 0; // values left in the current run or bit-packed groups
    bool m_packed = false;
    uint32_t m_value = 0; // an RLE run's value
    size_t m_byte = 0;    // bit-packed: the next byte to load
    uint64_t m_buffer = 0;
    int m_bits = 0;
};

// The bit width that holds values 0..maxValue.
int bitWidthFor(int maxValue);

} // namespace failurespot::parquet
