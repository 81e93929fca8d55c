// SPDX-License-Identifier: MIT
#pragma once
// A seeded random source that gives the same numbers on every platform: std::mt19937's output
// sequence is fixed by the C++ standard, but std::uniform_real_distribution and friends are
// not, so the distributions are written here.

#include <cstdint>
#include <random>

namespace shadelab::geometry {

class Random {
public:
    explicit Random(std::uint32_t seed) : engine_(seed) {}

    // Uniform in [0, 1): one 32-bit draw scaled by 2^-32, exact in double.
    double unit() { return static_cast<double>(engine_()) / 4294967296.0; }
    // Uniform in [low, high).
    float between(double low, double high) {
        return static_cast<float>(low + (high - low) * unit());
    }
    // Uniform over low..high, both included.
    int integer(int low, int high) {
        return low + static_cast<int>(unit() * static_cast<double>(high - low + 1));
    }

private:
    std::mt19937 engine_;
};

} // namespace shadelab::geometry
