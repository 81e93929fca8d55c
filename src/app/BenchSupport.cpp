// SPDX-License-Identifier: MIT
#include "app/BenchSupport.h"

#include <algorithm>
#include <cmath>

namespace shadelab::app {
namespace {

// The q-quantile of the repetitions, by linear interpolation between the closest two.
double quantile(std::vector<double> values, double q) {
    if (values.empty()) {
        return 0.0;
    }
    std::sort(values.begin(), values.end());
    const double at = q * static_cast<double>(values.size() - 1);
    const std::size_t low = static_cast<std::size_t>(std::floor(at));
    const std::size_t high = std::min(low + 1, values.size() - 1);
    return values[low] + (at - static_cast<double>(low)) * (values[high] - values[low]);
}

double p10(const std::vector<double>& v) {
    return quantile(v, 0.1);
}
double p90(const std::vector<double>& v) {
    return quantile(v, 0.9);
}

} // namespace

void MedianCollector::ReportRuns(const std::vector<Run>& runs) {
    for (const Run& run : runs) {
        if (run.run_type != Run::RT_Aggregate) {
            continue;
        }
        const std::string& name = run.run_name.function_name;
        if (run.aggregate_name == "median") {
            medians[name] = run.GetAdjustedRealTime();
        } else if (run.aggregate_name == "p10") {
            p10[name] = run.GetAdjustedRealTime();
        } else if (run.aggregate_name == "p90") {
            p90[name] = run.GetAdjustedRealTime();
        } else if (run.aggregate_name == "cv") {
            // Google Benchmark reports the coefficient of variation as a fraction.
            variation[name] = run.real_accumulated_time;
        }
    }
    ConsoleReporter::ReportRuns(runs);
}

void configure(benchmark::internal::Benchmark* b) {
    b->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->ComputeStatistics("p10", p10)
        ->ComputeStatistics("p90", p90);
}

void runBenchmarks(int repetitions, double minTime, MedianCollector& collector) {
    std::vector<std::string> flags{
        "shadelab-bench", "--benchmark_repetitions=" + std::to_string(repetitions),
        "--benchmark_min_time=" + std::to_string(minTime),
        "--benchmark_enable_random_interleaving=true", "--benchmark_report_aggregates_only=true"};
    std::vector<char*> argv;
    for (std::string& f : flags) {
        argv.push_back(f.data());
    }
    int argc = static_cast<int>(argv.size());
    benchmark::Initialize(&argc, argv.data());
    benchmark::RunSpecifiedBenchmarks(&collector);
    benchmark::ClearRegisteredBenchmarks();
}

} // namespace shadelab::app
