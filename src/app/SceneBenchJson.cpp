// SPDX-License-Identifier: MIT
// The bench's JSON document (see SceneBenchJson.h).

#include "app/SceneBenchJson.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/JsonText.h"

namespace shadelab::app {
namespace {

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", value);
    return text;
}

std::string loadAverage() {
    std::ifstream file("/proc/loadavg");
    double one = 0, five = 0, fifteen = 0;
    if (!(file >> one >> five >> fifteen)) {
        return "null";
    }
    return "[" + number(one) + ", " + number(five) + ", " + number(fifteen) + "]";
}

std::string statsJson(const render::FrameStats& s) {
    std::ostringstream out;
    out << "{\"objects\": " << s.objects << ", \"culled\": " << s.culled
        << ", \"drawCalls\": " << s.drawCalls << ", \"instanced\": " << s.instanced
        << ", \"triangles\": " << s.triangles << ", \"programSwitches\": " << s.programSwitches
        << ", \"uniformUploads\": " << s.uniformUploads
        << ", \"bufferUploads\": " << s.bufferUploads << ", \"shadowLayers\": " << s.shadowLayers
        << ", \"stateChanges\": " << s.stateChanges << "}";
    return out.str();
}

} // namespace

std::string benchJson(const BenchRun& run) {
    std::ostringstream out;
    out << "{\n  \"scene\": " << jsonQuoted(run.scene) << ",\n  \"size\": [" << run.size.width
        << ", " << run.size.height << "],\n  \"renderer\": " << jsonQuoted(run.renderer)
        << ",\n  \"repetitions\": " << run.repetitions << ",\n  \"loadAverage\": " << loadAverage()
        << ",\n  \"paths\": [";
    for (std::size_t i = 0; i < run.paths.size(); ++i) {
        const BenchPathResult& p = run.paths[i];
        out << (i ? ",\n" : "\n") << "    {\"name\": " << jsonQuoted(p.name)
            << ", \"medianMs\": " << number(p.medianMs) << ", \"p10Ms\": " << number(p.p10Ms)
            << ", \"p90Ms\": " << number(p.p90Ms) << ", \"cv\": " << number(p.variation)
            << ", \"cpuMedianMs\": " << number(p.cpuMedianMs)
            << ", \"fragments\": " << (p.fragments ? std::to_string(*p.fragments) : "null")
            << ", \"perFrame\": " << statsJson(p.stats) << "}";
    }
    out << "\n  ]\n}\n";
    return out.str();
}

} // namespace shadelab::app
