// SPDX-License-Identifier: MIT
// Grading one model in this process (GradeFile.h).

#include "grade/GradeFile.h"

#include <chrono>

#include "grade/GradeDiagnosis.h"
#include "io/PngFile.h"
#include "lighting/Registry.h"
#include "reference/ImageCompare.h"

namespace shadelab::grade {
namespace {

// The difference, 8 times brighter, so that the 2/255 of the bound is visible: 32/255 grey.
io::Image differenceImage(const io::Image& a, const io::Image& b) {
    io::Image out(a.width(), a.height());
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            const io::Rgba p = a.at(x, y), q = b.at(x, y);
            const auto amplify = [](int u, int v) {
                return static_cast<std::uint8_t>(std::min(255, 8 * std::abs(u - v)));
            };
            out.set(x, y, {amplify(p.r, q.r), amplify(p.g, q.g), amplify(p.b, q.b), 255});
        }
    }
    return out;
}

std::string fileStem(const std::string& label) {
    std::string stem = std::filesystem::path(label).filename().string();
    for (char& c : stem) {
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') {
            c = '_';
        }
    }
    return stem;
}

void writePictures(const std::filesystem::path& dir, const std::string& label,
                   const std::vector<DrawnCase>& cases) {
    const std::filesystem::path folder = dir / fileStem(label);
    for (const DrawnCase& c : cases) {
        if (c.result.pass) {
            continue;
        }
        std::filesystem::create_directories(folder);
        const std::string stem = c.result.probe + "-" + c.result.mode;
        io::writePng(folder / (stem + ".png"), c.gpu);
        io::writePng(folder / (stem + "-reference.png"), c.reference.image);
        io::writePng(folder / (stem + "-difference.png"),
                     differenceImage(c.gpu, c.reference.image));
    }
}

} // namespace

bool withinBounds(const io::Image& gpu, const reference::ReferenceImage& reference,
                  CaseResult* result) {
    const reference::Comparison c = reference::compareInterior(gpu, reference, 2);
    const bool pass = c.interiorPixels > 0 && c.fractionWithin() >= 0.995 && c.maxDifference <= 8;
    if (result) {
        result->pass = pass;
        result->within = c.fractionWithin();
        result->maxDifference = c.maxDifference;
    }
    return pass;
}

FileResult gradeCandidate(render::Renderer& renderer, const Candidate& candidate,
                          const GradeRequest& request, const std::string& label) {
    const auto start = std::chrono::steady_clock::now();
    FileResult out;
    out.file = label;
    std::vector<DrawnCase> cases;
    for (const Probe* probe : request.probes) {
        for (const lighting::Shading shading : request.shadings) {
            scene::Scene reference = probeScene(*probe, request.values, shading);
            scene::Scene drawn = probeScene(*probe, request.values, shading);
            candidate.apply(drawn);
            DrawnCase c{probe,
                        shading,
                        render::renderOffscreen(renderer, drawn, probeSize),
                        reference::renderReference(reference, probeSize),
                        {}};
            c.result.probe = probe->name;
            c.result.mode = lighting::shadingName(shading);
            withinBounds(c.gpu, c.reference, &c.result);
            out.cases.push_back(c.result);
            cases.push_back(std::move(c));
        }
    }
    out.verdict =
        out.passed() == static_cast<int>(out.cases.size()) ? Verdict::Pass : Verdict::Fail;
    if (out.verdict == Verdict::Fail) {
        out.detail = diagnose(cases, request);
        if (request.pictures) {
            writePictures(*request.pictures, label, cases);
        }
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

} // namespace shadelab::grade
