// SPDX-License-Identifier: MIT
#include "figures/Pitfalls.h"

#include <algorithm>
#include <functional>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "figures/ContactSheet.h"
#include "figures/FilterPitfall.h"
#include "figures/PitfallScenes.h"
#include "figures/Raster.h"
#include "figures/ShadowPitfalls.h"
#include "lighting/Registry.h"
#include "scene/SceneEdits.h"

namespace shadelab::figures {
namespace {

// A wrong projection for a panel: computed from the scene's camera and the panel's size.
using ProjectionMistake = std::function<glm::mat4(const scene::CameraDesc&, scene::ImageSize)>;

struct PanelSpec {
    PanelRole role;
    std::string label;
    const char* scene; // scenes/pitfalls/NAME.json
    render::TeachingMistakes mistakes{};
    ProjectionMistake projection{};
    // > 0: an inset that magnifies the panel's centre this many times, for a mistake whose
    // picture is too small to read. It is a real render at that many times the resolution.
    int insetMagnification = 0;
    // Changes the loaded scene for this panel only (the model and exponent of (g)).
    std::function<void(scene::Scene&)> edit{};
};

struct PitfallSpec {
    char letter;
    std::string slug, title, caption;
    std::vector<PanelSpec> panels;
};

// Restores "no mistakes" however the render ends, so a teaching path can never leak into a
// later figure.
class MistakesInPlace {
public:
    MistakesInPlace(render::Renderer& renderer, const render::TeachingMistakes& mistakes)
        : renderer_(renderer) {
        renderer_.setTeachingMistakes(mistakes);
    }
    ~MistakesInPlace() { renderer_.setTeachingMistakes({}); }
    MistakesInPlace(const MistakesInPlace&) = delete;
    MistakesInPlace& operator=(const MistakesInPlace&) = delete;

private:
    render::Renderer& renderer_;
};

// The scenes are scenes/pitfalls/*.json (figures/PitfallScenes.h):
// - depth-order: the near sphere is drawn first and the far cube last, so without the depth
//   test (a) the cube wins everywhere they overlap;
// - squashed-spheres: two identical squashed spheres either side of the origin; with w = 1
//   (b) the translation tilts their normals apart, so the same object is lit differently
//   depending on where it is;
// - sphere-and-cube: (c)'s round and flat surfaces;
// - light-behind: (d), the lecture's Test 2, a light straight behind the sphere and h = 1;
// - floor-sphere-cube: (e), (f), round and square things and a floor, so stretching and
//   flipping are obvious;
// - highlight: (g), one sphere whose model and exponent each panel sets.

// (g)'s panels: the highlight scene's sphere with this model and exponent.
std::function<void(scene::Scene&)> highlightOf(const char* model, float h) {
    return [model, h](scene::Scene& scene) {
        lighting::Material& material = scene::ownSurface(scene, 0).params;
        material.model = *lighting::findModel(model);
        material.h = h;
    };
}

const std::vector<PitfallSpec>& pitfallSpecs() {
    static const std::vector<PitfallSpec> specs{
        {'a',
         "a-no-depth-test",
         "(a) The depth test is off",
         "Without glEnable(GL_DEPTH_TEST) the last triangle drawn wins: the far cube, drawn "
         "after the near sphere, paints over it, and the sphere's back faces show through.",
         {{PanelRole::Mistake,
           "no glEnable(GL_DEPTH_TEST)",
           "depth-order",
           {.depthTestDisabled = true}},
          {PanelRole::Fix, "glEnable(GL_DEPTH_TEST)", "depth-order"}}},
        {'b',
         "b-normals-by-model-matrix",
         "(b) Normals multiplied by the model matrix, w = 1",
         "Two identical squashed spheres, lit from the right: (M * vec4(n, 1)).xyz adds each "
         "one's translation to its normals, turning the right one to the light and the left one "
         "away; the normal matrix lights them alike.",
         {{PanelRole::Mistake,
           "(uModel * vec4(aNormal, 1.0)).xyz",
           "squashed-spheres",
           {.normalsByModelMatrixW1 = true}},
          {PanelRole::Fix, "normal matrix: transpose(inverse(mat3(M)))", "squashed-spheres"}}},
        {'c',
         "c-attribute-offset",
         "(c) The normal attribute at byte offset 3",
         "The offset of glVertexAttribPointer is in bytes: (void*)3 reads the normal from inside "
         "the position's floats; the normal starts at (void*)(3 * sizeof(float)).",
         {{PanelRole::Mistake,
           "glVertexAttribPointer(..., (void*)3)",
           "sphere-and-cube",
           {.normalOffsetThreeBytes = true}},
          {PanelRole::Fix, "(void*)(3 * sizeof(float))", "sphere-and-cube"}}},
        {'d',
         "d-specular-facing-guard",
         "(d) Specular light without the facing guard",
         "The lecture's Test 2: light straight behind the sphere, h = 1. Without the [N\u00b7L > "
         "0] "
         "guard (R\u00b7V)^h still lights the front; with it only the ambient term remains.",
         {{PanelRole::Mistake,
           "rs * pow(max(dot(R, V), 0), h)",
           "light-behind",
           {.specularWithoutFacingGuard = true}},
          {PanelRole::Fix, "specular only where N\u00b7L > 0", "light-behind"}}},
        {'e',
         "e-fixed-aspect-ratio",
         "(e) A fixed aspect ratio",
         "A projection made once for a square window stretches the picture in any other target "
         "(the lecture's Test 3); take the aspect ratio from the target, as a float division.",
         {{PanelRole::Mistake,
           "glm::perspective(fovY, 1.0f, ...)",
           "floor-sphere-cube",
           {},
           [](const scene::CameraDesc& c, scene::ImageSize) {
               // The mistake: the aspect ratio of the square start-up window, never updated.
               return glm::perspective(glm::radians(c.fovYDegrees), 1.0f, c.near, c.far);
           }},
          {PanelRole::Fix, "aspect = float(width) / float(height)", "floor-sphere-cube"}}},
        {'f',
         "f-degrees-as-radians",
         "(f) Degrees passed where glm::perspective wants radians",
         "glm::perspective(60.0f, ...) reads 60 radians: tan(30 rad) is about \u22126.4, so the "
         "scene comes out tiny and upside down; pass glm::radians(60.0f).",
         {{PanelRole::Mistake,
           "glm::perspective(60.0f, ...)",
           "floor-sphere-cube",
           {},
           [](const scene::CameraDesc& c, scene::ImageSize size) {
               // The mistake itself: the field of view in degrees where radians are expected.
               return glm::perspective(c.fovYDegrees, size.aspectRatio(), c.near, c.far);
           },
           4},
          {PanelRole::Fix, "glm::perspective(glm::radians(60.0f), ...)", "floor-sphere-cube"}}},
        {'g',
         "g-blinn-exponent",
         "(g) Blinn-Phong given Phong's exponent",
         "Blinn-Phong's half-vector angle is about half Phong's mirror angle, so it needs about "
         "4\u00d7 the exponent: h = 32 is far too broad, h = 128 looks like Phong's h = 32.",
         {{PanelRole::Mistake,
           "blinn, h = 32 (Phong's value)",
           "highlight",
           {},
           {},
           0,
           highlightOf("blinn", 32)},
          {PanelRole::Fix,
           "blinn, h = 128 (about 4\u00d7)",
           "highlight",
           {},
           {},
           0,
           highlightOf("blinn", 128)},
          {PanelRole::Reference,
           "phong, h = 32: the look to match",
           "highlight",
           {},
           {},
           0,
           highlightOf("phong", 32)}}},
        {'n',
         "n-sky-mirrored-in-full",
         "(n) The sky's reflection weighed by rs alone",
         "Under a sky that lights the scene, rs = 1 times the prefiltered sky mirrors all of it on "
         "top of the diffuse colour, and the sphere goes white. The lobe (R\u00b7l)^h reflects "
         "only 2/(h+1) of a white sky (0.06 at h = 32), as much as it reflects lights.",
         {{PanelRole::Mistake, "Ks = rs", "sky-sphere", {.skyWeighedByRsAlone = true}},
          {PanelRole::Fix, "Ks = rs \u00b7 2/(h+1), the lobe's share", "sky-sphere"}}},
    };
    return specs;
}

constexpr Color paper{255, 255, 255};
constexpr Color ink{25, 25, 25};
constexpr Color captionInk{70, 70, 70};
constexpr int margin = 10, gap = 10, titleHeight = 30, labelHeight = 24, lineHeight = 17;
constexpr double captionSize = 12.5;

Color roleColor(PanelRole role) {
    switch (role) {
    case PanelRole::Mistake:
        return {200, 35, 35};
    case PanelRole::Fix:
        return {25, 135, 55};
    case PanelRole::Reference:
        return {70, 90, 140};
    }
    return ink;
}

const char* roleName(PanelRole role) {
    switch (role) {
    case PanelRole::Mistake:
        return "MISTAKE";
    case PanelRole::Fix:
        return "FIX";
    case PanelRole::Reference:
        return "FOR REFERENCE";
    }
    return "";
}

} // namespace

io::Image composePitfall(const PitfallFigure& pitfall, const Font& font) {
    const int panelWidth = pitfall.panels.front().image.width();
    const int panelHeight = pitfall.panels.front().image.height();
    const int count = static_cast<int>(pitfall.panels.size());
    const int width = 2 * margin + count * panelWidth + (count - 1) * gap;
    const std::vector<std::string> lines =
        font.wrap(pitfall.caption, captionSize, width - 2.0 * margin);
    const int height = margin + titleHeight + labelHeight + panelHeight + 8 +
                       static_cast<int>(lines.size()) * lineHeight + margin;
    io::Image image(width, height, toRgba(paper));
    font.draw(image, pitfall.title, margin, margin + 19, 17, ink);
    for (int i = 0; i < count; ++i) {
        const PitfallPanel& panel = pitfall.panels[static_cast<std::size_t>(i)];
        const int x = margin + i * (panelWidth + gap);
        const int y = margin + titleHeight + labelHeight;
        const Color color = roleColor(panel.role);
        const double roleWidth = font.width(roleName(panel.role), 12) + 8;
        font.draw(image, roleName(panel.role), x - 3, y - 12, 12, color);
        double size = 12.5;
        while (size > 8.0 && font.width(panel.label, size) > panelWidth + 3 - roleWidth) {
            size -= 0.5; // long code lines shrink rather than run into the next panel
        }
        font.draw(image, panel.label, x - 3 + roleWidth, y - 12, size, ink);
        // A frame in the role's colour, so mistake and fix read apart even in a thumbnail.
        fillRect(image, x - 3, y - 3, panelWidth + 6, panelHeight + 6, color);
        image.blit(panel.image, x, y);
    }
    const int captionTop = margin + titleHeight + labelHeight + panelHeight + 8;
    for (std::size_t l = 0; l < lines.size(); ++l) {
        font.draw(image, lines[l], margin, captionTop + 13 + static_cast<double>(l) * lineHeight,
                  captionSize, captionInk);
    }
    return image;
}

namespace {

scene::Scene panelScene(const PitfallSpec& spec, const PanelSpec& panel, scene::ImageSize size) {
    scene::Scene scene = pitfallScene(panel.scene);
    scene.name = spec.slug;
    if (panel.edit) {
        panel.edit(scene);
    }
    if (panel.projection) {
        scene.camera.setProjectionOverride(panel.projection(scene.camera.desc(), size));
    }
    return scene;
}

io::Image renderPanel(render::Renderer& renderer, const Font& font, const PitfallSpec& spec,
                      const PanelSpec& panel, scene::ImageSize size, int samples) {
    const MistakesInPlace inPlace(renderer, panel.mistakes);
    scene::Scene scene = panelScene(spec, panel, size);
    io::Image image = render::renderOffscreen(renderer, scene, size, 0.0, samples);
    if (panel.insetMagnification > 0) {
        const int m = panel.insetMagnification;
        const scene::ImageSize large{size.width * m, size.height * m};
        scene::Scene again = panelScene(spec, panel, large);
        const io::Image big = render::renderOffscreen(renderer, again, large, 0.0, samples);
        const int w = size.width * 2 / 5, h = size.height * 2 / 5;
        io::Image inset(w, h);
        inset.blit(big, -(large.width - w) / 2, -(large.height - h) / 2);
        const int x = size.width - w - 8, y = size.height - h - 8;
        fillRect(image, x - 1, y - 1, w + 2, h + 2, {230, 230, 230});
        image.blit(inset, x, y);
        font.draw(image, "centre, " + std::to_string(m) + "\u00d7 magnified", x + w, y - 6, 11,
                  {230, 230, 230}, Anchor::End);
    }
    return image;
}

} // namespace

std::vector<PitfallFigure> renderPitfalls(render::Renderer& renderer, const Font& font,
                                          scene::ImageSize panelSize, int samples) {
    std::vector<PitfallFigure> figures;
    for (const PitfallSpec& spec : pitfallSpecs()) {
        PitfallFigure figure{spec.letter, spec.slug, spec.title, spec.caption, {}, {}};
        for (const PanelSpec& panel : spec.panels) {
            figure.panels.push_back({panel.role, panel.label,
                                     renderPanel(renderer, font, spec, panel, panelSize, samples)});
        }
        figure.figure = composePitfall(figure, font);
        figures.push_back(std::move(figure));
    }
    // (h)-(l), the shadow maps' mistakes, have their own file.
    for (PitfallFigure& figure : renderShadowPitfalls(renderer, font, panelSize, samples)) {
        figures.push_back(std::move(figure));
    }
    // (m), texture filtering, has its own file too.
    figures.push_back(renderFilterPitfall(renderer, font, panelSize, samples));
    // In the order of their letters, whichever file made them.
    std::stable_sort(
        figures.begin(), figures.end(),
        [](const PitfallFigure& a, const PitfallFigure& b) { return a.letter < b.letter; });
    return figures;
}

} // namespace shadelab::figures
