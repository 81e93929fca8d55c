// SPDX-License-Identifier: MIT
#include "ReferenceCheck.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "io/PngFile.h"

namespace shadelab::testing {
namespace {

void writeForInspection(const std::string& label, const io::Image& gpu, const io::Image& cpu) {
    const char* dir = std::getenv("SHADELAB_TEST_IMAGES");
    if (dir == nullptr || *dir == '\0') {
        return;
    }
    std::string name = label;
    std::replace_if(
        name.begin(), name.end(), [](char c) { return c == ' ' || c == '/'; }, '_');
    io::writePng(std::filesystem::path(dir) / (name + "-gpu.png"), gpu);
    io::writePng(std::filesystem::path(dir) / (name + "-reference.png"), cpu);
}

} // namespace

ReferenceCheck expectMatchesReference(scene::Scene& scene, scene::ImageSize size,
                                      const std::string& label, double timeSeconds) {
    const io::Image gpu = render::renderOffscreen(sharedRenderer(), scene, size, timeSeconds);
    const reference::ReferenceImage cpu = reference::renderReference(scene, size, timeSeconds);
    writeForInspection(label, gpu, cpu.image);
    ReferenceCheck check{reference::compareInterior(gpu, cpu, 2),
                         reference::compareBackground(gpu, cpu, 2)};
    std::printf("[ reference ] %-32s %s\n", label.c_str(), check.objects.summary().c_str());
    EXPECT_GT(check.objects.interiorPixels, 500u) << label << ": too few interior pixels to judge";
    EXPECT_GE(check.objects.fractionWithin(), minFractionWithin2)
        << label << ": " << check.objects.summary();
    EXPECT_LE(check.objects.maxDifference, maxAllowedDifference)
        << label << ": " << check.objects.summary();
    if (scene.sky) {
        std::printf("[ reference ] %-32s sky: %s\n", label.c_str(), check.sky.summary().c_str());
        EXPECT_GT(check.sky.interiorPixels, 500u) << label << ": too few sky pixels to judge";
        EXPECT_GE(check.sky.fractionWithin(), minFractionWithin2)
            << label << " sky: " << check.sky.summary();
        EXPECT_LE(check.sky.maxDifference, maxAllowedDifference)
            << label << " sky: " << check.sky.summary();
    }
    return check;
}

} // namespace shadelab::testing
