#pragma once

#include <cmath>
#include <cstdint>

namespace failurespot {

// A small, fully specified random source (splitmix64): the standard library's distributions
// differ between implementations, and simulated files must be identical on every platform.
class SimRandom
{
public:
    explicit SimRandom(std::uint64_t seed) : m_state(seed) {}

    std::uint64_t next()
    {
        std::uint64_t z = (m_state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    int integer(int lo, int hi) { return lo + int(next() % std::uint64_t(hi - lo + 1)); } // [lo, hi]
    double normal()
    {
        const double u = 1.0 - uniform();
        return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * uniform());
    }

    static std::uint64_t mix(std::uint64_t a, std::uint64_t b)
    {
        SimRandom r(a ^ (b * 0xd1b54a32d192ed03ull));
        return r.next();
    }

private:
    std::uint64_t m_state;
};

} // namespace failurespot
