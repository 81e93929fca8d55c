// SPDX-License-Identifier: MIT
// The panel's material sections: one widget per parameter-table row the model reads.

#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <imgui.h>

#include "lighting/ModelFile.h"
#include "lighting/Parameters.h"
#include "lighting/Registry.h"
#include "scene/SceneEdits.h"
#include "viewer/PanelSections.h"

namespace shadelab::viewer {
namespace {

// One widget per row of the parameter table that the chosen model reads, so a slider always

// changes the picture; the row gives the label, the kind and the slider's range.

void parameterWidget(const lighting::Parameter& p, lighting::Material& m) {
    const std::string label(p.label);
    glm::vec3 value = lighting::valueOf(p, m);
    bool changed = false;
    switch (p.kind) {
    case lighting::ParameterKind::Colour:
        changed = ImGui::ColorEdit3(label.c_str(), glm::value_ptr(value), hdrColor);
        break;
    case lighting::ParameterKind::Scalar: {
        // Exponents span orders of magnitude; the others read best to three places.
        const char* format = p.slider.logarithmic ? "%.1f" : "%.3f";
        changed = ImGui::SliderFloat(label.c_str(), &value.x, p.slider.min, p.slider.max, format,
                                     p.slider.logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
        value = glm::vec3(value.x);
        break;
    }
    case lighting::ParameterKind::Choice: {
        std::vector<std::string> names(p.choices.begin(), p.choices.end());
        std::vector<const char*> items;
        for (const std::string& name : names) {
            items.push_back(name.c_str());
        }
        int index = static_cast<int>(value.x);
        changed = ImGui::Combo(label.c_str(), &index, items.data(), static_cast<int>(items.size()));
        value = glm::vec3(static_cast<float>(index));
        break;
    }
    }
    if (changed) {
        lighting::setValue(p, m, value);
    }
}

// A model file's parameters, generated from its declarations (docs/model-files.md): a float
// is a slider over its declared range, a bool a checkbox, a color a colour picker in [0, 1].
void fileParameterWidget(std::size_t index, lighting::Material& m) {
    const lighting::ModelParameter& p = m.file->parameters[index];
    glm::vec3 value = lighting::modelFileValue(m, index);
    bool changed = false;
    switch (p.type) {
    case lighting::ModelParameterType::Float: {
        // A range over two orders of magnitude (an exponent) reads best on a log scale.
        const bool logarithmic = p.min > 0.0f && p.max >= 100.0f * p.min;
        changed = ImGui::SliderFloat(p.name.c_str(), &value.x, p.min, p.max,
                                     logarithmic ? "%.1f" : "%.3f",
                                     logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
        value = glm::vec3(value.x);
        break;
    }
    case lighting::ModelParameterType::Bool: {
        bool on = value.x != 0.0f;
        changed = ImGui::Checkbox(p.name.c_str(), &on);
        value = glm::vec3(on ? 1.0f : 0.0f);
        break;
    }
    case lighting::ModelParameterType::Colour:
        changed =
            ImGui::ColorEdit3(p.name.c_str(), glm::value_ptr(value), ImGuiColorEditFlags_Float);
        break;
    }
    // The range is the file's own: a typed value outside it is held to it, as the loader would.
    if (changed && lighting::modelValueProblem(p, value).empty()) {
        lighting::setModelFileValue(m, index, value);
    }
}

void materialParameters(lighting::Material& m) {
    if (m.file) {
        ImGui::TextDisabled("%s: saved changes reload it", m.file->fileName.c_str());
        for (std::size_t i = 0; i < m.file->parameters.size(); ++i) {
            fileParameterWidget(i, m);
        }
    } else {
        for (const lighting::Parameter& p : lighting::parameters()) {
            if (lighting::modelReads(m.model, p.key)) {
                parameterWidget(p, m);
            }
        }
    }
    // The surface rows after the model's own, from the same table: opacity and alphaMode
    // (docs/lighting.md, "Transparency") appear here with no code of their own.
    ImGui::Separator();
    ImGui::TextDisabled("surface");
    for (const lighting::Parameter& p : lighting::parameters()) {
        if (lighting::isSurfaceParameter(p)) {
            parameterWidget(p, m);
        }
    }
}

// A material's model, shading and the parameters its model reads, edited on a copy: what
// changed comes back, so the caller asks for it as a command and undo sees every change.
struct MaterialEdits {
    lighting::Material edited;
    std::optional<lighting::ModelId> model;
    std::optional<lighting::Shading> shading;
};

MaterialEdits editMaterial(const lighting::Material& current) {
    const auto models = lighting::models();
    MaterialEdits out{current, std::nullopt, std::nullopt};
    lighting::Material& m = out.edited;
    // A model file shows as its file; choosing a built-in replaces it.
    const std::string shown = m.file ? m.file->fileName : std::string(models[m.model].name);
    if (ImGui::BeginCombo("model", shown.c_str())) {
        for (std::size_t k = 0; k < models.size(); ++k) {
            const std::string name = std::to_string(k + 1) + " " + std::string(models[k].name);
            if (ImGui::Selectable(name.c_str(), !m.file && m.model == k)) {
                out.model = static_cast<lighting::ModelId>(k);
            }
        }
        ImGui::EndCombo();
    }
    int shading = static_cast<int>(m.shading);
    for (lighting::Shading s : lighting::allShadings) {
        if (s != lighting::Shading::Flat) {
            ImGui::SameLine();
        }
        if (ImGui::RadioButton(std::string(lighting::shadingName(s)).c_str(), &shading,
                               static_cast<int>(s))) {
            out.shading = s;
        }
    }
    materialParameters(m);
    return out;
}

// One object's material. An edit makes it the object's own (copy on write), so an object that
// names a material, or shares one, says so: the named material itself is edited below.
void objectMaterial(const PanelView& view, std::size_t i, PanelRequests& requests) {
    const scene::Object& object = view.scene.objects[i];
    const scene::MaterialId id = object.material;
    const std::size_t users = scene::usersOf(view.scene, id);
    if (view.scene.materials.isNamed(id)) {
        ImGui::TextDisabled("material \"%s\" (%zu objects): an edit here makes it this "
                            "object's own",
                            view.scene.materials.name(id).c_str(), users);
    } else if (users > 1) {
        ImGui::TextDisabled("material shared by %zu objects: an edit here makes it this "
                            "object's own",
                            users);
    }
    const lighting::Material& current = view.scene.materialOf(object);
    const MaterialEdits edits = editMaterial(current);
    if (!(edits.edited == current)) {
        requests.emplace_back(SetMaterial{i, edits.edited});
    }
    if (ImGui::SmallButton("apply to every object")) {
        for (std::size_t k = 0; k < view.scene.objects.size(); ++k) {
            requests.emplace_back(SetMaterial{k, edits.edited});
        }
    }
    // A new model goes through the session as the model keys do, so it takes its preset.
    if (edits.model) {
        requests.emplace_back(SetObjectModel{i, *edits.model});
    }
    if (edits.shading) {
        lighting::Material wanted = edits.edited;
        wanted.shading = *edits.shading;
        requests.emplace_back(SetMaterial{i, wanted});
    }
}

// A named material of the file: an edit reaches every object that names it.
void namedMaterial(const PanelView& view, scene::MaterialId id, PanelRequests& requests) {
    const lighting::Material& current = view.scene.materials[id].params;
    const MaterialEdits edits = editMaterial(current);
    lighting::Material wanted = edits.edited;
    if (edits.model) {
        // As the model keys switch a model: the built-in replaces a file's, with its preset.
        lighting::useModelFile(wanted, nullptr);
        wanted.model = *edits.model;
        wanted = lighting::withPreset(wanted);
    }
    if (edits.shading) {
        wanted.shading = *edits.shading;
    }
    if (!(wanted == current)) {
        requests.emplace_back(SetSharedMaterial{id, wanted});
    }
}

} // namespace

std::string objectLabel(const scene::Object& object, std::size_t i) {
    return (object.name.empty() ? "object " + std::to_string(i) : object.name) + " (" +
           (object.mesh ? object.meshLabel : std::string("group")) + ")";
}

void selectionSection(const PanelView& view, PanelRequests& requests) {
    if (view.selected < 0 || static_cast<std::size_t>(view.selected) >= view.scene.objects.size()) {
        ImGui::TextWrapped("Click an object to select it; right-click plants a tree.");
        return;
    }
    const auto i = static_cast<std::size_t>(view.selected);
    if (!ImGui::CollapsingHeader("Selected", ImGuiTreeNodeFlags_DefaultOpen)) {
        return;
    }
    ImGui::Text("%s, object %zu", objectLabel(view.scene.objects[i], i).c_str(), i);
    ImGui::TextWrapped("Del deletes it, B shows its Bezier curve; T, R, S show handles that move, "
                       "turn and scale it (Ctrl+Z undoes)");
    const scene::Placement& placed = view.scene.objects[i].placement;
    if (!placed.isIdentity()) {
        ImGui::TextDisabled("gizmo: moved [%.3g, %.3g, %.3g], turned %.1f deg, scaled [%.3g, "
                            "%.3g, %.3g]",
                            placed.offset.x, placed.offset.y, placed.offset.z,
                            static_cast<double>(glm::degrees(glm::angle(placed.rotation))),
                            placed.scale.x, placed.scale.y, placed.scale.z);
    }
    if (view.scene.objects[i].mesh) {
        ImGui::PushID("selected");
        objectMaterial(view, i, requests);
        ImGui::PopID();
    }
}

void materialsSection(const PanelView& view, PanelRequests& requests) {
    if (!ImGui::CollapsingHeader("Materials", ImGuiTreeNodeFlags_DefaultOpen)) {
        return;
    }
    // The file's named materials first: each is one material, however many objects name it.
    for (const scene::MaterialId id : view.scene.materials.namedIds()) {
        ImGui::PushID(-1 - static_cast<int>(id));
        if (ImGui::TreeNodeEx("named", 0, "material \"%s\" (%zu objects)",
                              view.scene.materials.name(id).c_str(),
                              scene::usersOf(view.scene, id))) {
            namedMaterial(view, id, requests);
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    for (std::size_t i = 0; i < view.scene.objects.size(); ++i) {
        scene::Object& object = view.scene.objects[i];
        if (!object.mesh) {
            continue; // a group has no material
        }
        ImGui::PushID(static_cast<int>(i));
        const std::string label = objectLabel(object, i);
        // The first object starts open, so the panel shows at once what can be tuned.
        if (ImGui::TreeNodeEx("object", i == 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0, "%s",
                              label.c_str())) {
            objectMaterial(view, i, requests);
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
}

} // namespace shadelab::viewer
