// SPDX-License-Identifier: MIT
#pragma once
// What every `shadelab bench` mode shares: the Google Benchmark run with interleaved
// repetitions, and a reporter that keeps each benchmark's median, p10, p90 and CV.

#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

namespace shadelab::app {

// Keeps the aggregates of every benchmark while the console reporter prints as usual.
class MedianCollector : public benchmark::ConsoleReporter {
public:
    // Plain text: the table is meant to be pasted into docs and notes.
    MedianCollector() : ConsoleReporter(OO_None) {}
    void ReportRuns(const std::vector<Run>& runs) override;

    std::map<std::string, double> medians;   // milliseconds
    std::map<std::string, double> p10, p90;  // milliseconds, over the repetitions
    std::map<std::string, double> variation; // coefficient of variation, 0.05 = 5%
};

// Draws a few frames before timing starts, so that compiling the program and llvmpipe's
// first-use work (JIT of shader variants, thread start-up) fall outside every measurement.
template <typename DrawFrame> void warmUp(DrawFrame&& draw) {
    for (int i = 0; i < 5; ++i) {
        draw();
    }
}

// Milliseconds, real time, and the p10 / p90 statistics besides Google Benchmark's own.
void configure(benchmark::internal::Benchmark* b);

// Runs every registered benchmark, repetitions randomly interleaved, then unregisters them.
void runBenchmarks(int repetitions, double minTime, MedianCollector& collector);

} // namespace shadelab::app
