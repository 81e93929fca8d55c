// SPDX-License-Identifier: MIT
// The diagnosis of a failing file (GradeDiagnosis.h).

#include "grade/GradeDiagnosis.h"

#include <algorithm>
#include <cstdlib>
#include <map>

#include "grade/GradeMistakes.h"
#include "lighting/Parameters.h"
#include "lighting/Registry.h"
#include "reference/ImageCompare.h"

namespace shadelab::grade {
namespace {

bool matches(const std::vector<DrawnCase>& cases, const GradeRequest& request,
             const reference::ReferenceMistake& mistake) {
    // The failing cases first: most mistakes are told apart there, before the passing ones.
    std::vector<const DrawnCase*> order;
    for (const DrawnCase& c : cases) {
        order.push_back(&c);
    }
    std::stable_partition(order.begin(), order.end(),
                          [](const DrawnCase* c) { return !c->result.pass; });
    for (const DrawnCase* c : order) {
        const scene::Scene scene = probeScene(*c->probe, request.values, c->shading);
        if (!withinBounds(c->gpu, reference::renderReference(scene, probeSize, 0.0, mistake))) {
            return false;
        }
    }
    return true;
}

int largestDifference(io::Rgba a, io::Rgba b) {
    return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

// Where a failing case's wrong pixels lie: where the lights add nothing to the reference
// (the dark side), where its specular term does (the highlight), or elsewhere (the lit diffuse).
struct Where {
    long dark = 0, highlight = 0, diffuse = 0;
};

Where classify(const DrawnCase& c, const GradeRequest& request) {
    scene::Scene unlit = probeScene(*c.probe, request.values, c.shading);
    scene::LightsState state = unlit.lights.state();
    state.lights.clear();
    unlit.lights.setAll(state);
    const reference::ReferenceImage dark = reference::renderReference(unlit, probeSize);
    lighting::Material matte = request.values;
    matte.rs = glm::vec3(0.0f);
    const bool hasSpecular = lighting::modelReads(request.against, "rs");
    const reference::ReferenceImage diffuse =
        reference::renderReference(probeScene(*c.probe, matte, c.shading), probeSize);
    Where where;
    const io::Image& ref = c.reference.image;
    for (int y = 0; y < ref.height(); ++y) {
        for (int x = 0; x < ref.width(); ++x) {
            if (!reference::isInterior(c.reference, x, y) ||
                largestDifference(c.gpu.at(x, y), ref.at(x, y)) <= 2) {
                continue;
            }
            if (largestDifference(ref.at(x, y), dark.image.at(x, y)) <= 2) {
                ++where.dark;
            } else if (hasSpecular && largestDifference(ref.at(x, y), diffuse.image.at(x, y)) > 2) {
                ++where.highlight;
            } else {
                ++where.diffuse;
            }
        }
    }
    return where;
}

std::string percent(long part, long whole) {
    return std::to_string(whole == 0 ? 0 : (100 * part + whole / 2) / whole) + "%";
}

std::string whereItDiffers(const std::vector<DrawnCase>& cases, const GradeRequest& request) {
    std::map<std::string, std::string> modesByProbe;
    std::vector<std::string> probeOrder;
    Where total;
    for (const DrawnCase& c : cases) {
        if (c.result.pass) {
            continue;
        }
        std::string& modes = modesByProbe[c.result.probe];
        if (modes.empty()) {
            probeOrder.push_back(c.result.probe);
        }
        modes += (modes.empty() ? "" : ", ") + c.result.mode;
        const Where w = classify(c, request);
        total.dark += w.dark;
        total.highlight += w.highlight;
        total.diffuse += w.diffuse;
    }
    std::string text = "it matches no mistake of the catalogue; it differs in ";
    for (std::size_t i = 0; i < probeOrder.size(); ++i) {
        text += (i ? "; " : "") + probeOrder[i] + " (" + modesByProbe[probeOrder[i]] + ")";
    }
    const long all = total.dark + total.highlight + total.diffuse;
    text += ", its wrong pixels " + percent(total.dark, all) + " on the dark side, " +
            percent(total.highlight, all) + " in the highlight, " + percent(total.diffuse, all) +
            " in the lit diffuse";
    return text;
}

} // namespace

std::string diagnose(const std::vector<DrawnCase>& cases, const GradeRequest& request) {
    const std::string_view model = lighting::model(request.against).name;
    std::vector<std::string_view> found;
    for (const Mistake& mistake : mistakeCatalogue()) {
        if (!inCatalogueOf(mistake, model)) {
            continue;
        }
        const reference::ReferenceMistake inPlace = mistake.inPlace(request.against);
        if (inPlace.any() && matches(cases, request, inPlace)) {
            found.push_back(mistake.name);
        }
    }
    if (found.empty()) {
        return whereItDiffers(cases, request);
    }
    std::string text = "it matches the mistake \"" + std::string(found.front()) + "\"";
    for (std::size_t i = 1; i < found.size(); ++i) {
        text += " or \"" + std::string(found[i]) + "\"";
    }
    return text;
}

} // namespace shadelab::grade
