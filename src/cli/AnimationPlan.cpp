// SPDX-License-Identifier: MIT
#include "cli/AnimationPlan.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace shadelab::cli {
namespace {

// A number as a user would write it back: 0.5, 25, 1e+06.
std::string shortNumber(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

} // namespace

AnimationOutput animationOutputOf(const std::string& output) {
    if (!output.empty() && output.back() == '/') {
        return AnimationOutput::PngFolder;
    }
    std::error_code ec;
    if (std::filesystem::is_directory(output, ec)) {
        return AnimationOutput::PngFolder;
    }
    std::string extension = std::filesystem::path(output).extension().string();
    for (char& c : extension) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    if (extension == ".gif") {
        return AnimationOutput::Gif;
    }
    if (extension == ".mp4") {
        return AnimationOutput::Mp4;
    }
    throw UsageError("-o '" + output +
                     "' is neither a folder nor a .gif or .mp4 file; write -o frames/ for "
                     "numbered PNGs, -o out.gif or -o out.mp4");
}

AnimationPlan parseAnimationPlan(const Arguments& parsed, const std::string& output) {
    AnimationPlan plan;
    plan.output = animationOutputOf(output);
    plan.outputPath = output;
    while (plan.outputPath.size() > 1 && plan.outputPath.back() == '/') {
        plan.outputPath.pop_back();
    }
    if (const auto text = parsed.value("--from")) {
        plan.from = parseNumber(*text, "--from");
    }
    const auto to = parsed.value("--to");
    if (!to) {
        throw UsageError("animate needs --to T1, the time in seconds where the animation ends; "
                         "write e.g. --from 0 --to 2");
    }
    plan.to = parseNumber(*to, "--to");
    if (!(plan.to > plan.from)) {
        throw UsageError("--to " + *to + " must be later than --from " + shortNumber(plan.from) +
                         "; write e.g. --from " + shortNumber(plan.from) + " --to " +
                         shortNumber(plan.from + 2.0));
    }
    if (const auto text = parsed.value("--fps")) {
        plan.fps = parseNumber(*text, "--fps");
        if (!(plan.fps >= minAnimationFps) || plan.fps > maxAnimationFps) {
            throw UsageError("--fps " + *text + " is out of range; give frames a second from " +
                             shortNumber(minAnimationFps) + " to " + shortNumber(maxAnimationFps) +
                             ", e.g. --fps 25");
        }
    }
    if (plan.output == AnimationOutput::Gif && plan.fps > maxGifFps) {
        throw UsageError("--fps " + shortNumber(plan.fps) +
                         " is too fast for a GIF, which browsers slow down above " +
                         shortNumber(maxGifFps) + " frames a second; use --fps " +
                         shortNumber(maxGifFps) + " or less, or write .mp4");
    }
    // The last frame starts before --to: a loop of --from 0 --to 1 at 8 fps is 8 frames, and
    // its first frame follows its last without a repeat. The tolerance keeps 0.3 * 10 at 3.
    const double span = (plan.to - plan.from) * plan.fps;
    if (!(span <= maxAnimationFrames)) {
        throw UsageError("--from " + shortNumber(plan.from) + " --to " + shortNumber(plan.to) +
                         " at --fps " + shortNumber(plan.fps) + " makes " + shortNumber(span) +
                         " frames, more than the " + std::to_string(maxAnimationFrames) +
                         " allowed; shorten the range or lower --fps");
    }
    plan.frames = std::max(1, static_cast<int>(std::ceil(span - 1e-9)));
    if (const auto text = parsed.value("--orbit")) {
        plan.orbitDegreesPerSecond = parseNumber(*text, "--orbit");
        if (std::abs(plan.orbitDegreesPerSecond) > 36000.0) {
            throw UsageError("--orbit " + *text +
                             " is out of range; give degrees a second from -36000 to 36000, "
                             "e.g. --orbit 45");
        }
    }
    return plan;
}

scene::CameraDesc orbitedCamera(const scene::CameraDesc& camera, double degrees) {
    if (degrees == 0.0) {
        return camera; // bit for bit the scene's own camera, as `render` sees it
    }
    // Rodrigues' rotation of the eye about the axis through the target along `up`, in double so
    // that a long orbit does not drift.
    const glm::dvec3 axis = glm::normalize(glm::dvec3(camera.up));
    const glm::dvec3 offset = glm::dvec3(camera.eye) - glm::dvec3(camera.target);
    const double angle = glm::radians(degrees);
    const double c = std::cos(angle), s = std::sin(angle);
    const glm::dvec3 turned =
        offset * c + glm::cross(axis, offset) * s + axis * glm::dot(axis, offset) * (1.0 - c);
    scene::CameraDesc result = camera;
    result.eye = glm::vec3(glm::dvec3(camera.target) + turned);
    return result;
}

} // namespace shadelab::cli
