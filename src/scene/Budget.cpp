// SPDX-License-Identifier: MIT
// The resource budget of one scene (see Budget.h).

#include "scene/Budget.h"

#include <cerrno>
#include <cstdlib>
#include <stdexcept>

#include "scene/Lights.h"

namespace shadelab::scene {

static_assert(Budget{}.lights == maxLights, "the light budget is the shaders' array size");

namespace {

struct ResourceInfo {
    const char* noun;     // "triangles"
    const char* variable; // the environment variable that raises it, or nullptr
    const char* note;     // what it counts, for the message
};

const ResourceInfo& resourceInfo(Resource what) {
    static const ResourceInfo info[] = {
        {"triangles", "SHADELAB_MAX_TRIANGLES", "each object draws its mesh's triangles"},
        {"texels", "SHADELAB_MAX_TEXELS", "the pixels of every texture image"},
        {"objects", "SHADELAB_MAX_OBJECTS", "entries of \"objects\""},
        {"lights", nullptr, "the shaders hold a fixed array of lights"},
    };
    return info[static_cast<int>(what)];
}

std::uint64_t fromVariable(const char* name, std::uint64_t fallback) {
    const char* text = std::getenv(name);
    if (text == nullptr || *text == '\0') {
        return fallback;
    }
    errno = 0;
    char* end = nullptr;
    const unsigned long long value = std::strtoull(text, &end, 10);
    if (errno != 0 || *end != '\0' || value == 0 || text[0] == '-' || text[0] == '+') {
        throw std::invalid_argument(std::string(name) + " must be a positive whole number, e.g. " +
                                    name + "=" + std::to_string(fallback));
    }
    return value;
}

} // namespace

std::uint64_t Budget::limit(Resource what) const {
    switch (what) {
    case Resource::Triangles:
        return triangles;
    case Resource::Texels:
        return texels;
    case Resource::Objects:
        return objects;
    case Resource::Lights:
        return lights;
    }
    return 0;
}

Budget Budget::fromEnvironment() {
    Budget budget;
    budget.triangles = fromVariable("SHADELAB_MAX_TRIANGLES", budget.triangles);
    budget.texels = fromVariable("SHADELAB_MAX_TEXELS", budget.texels);
    budget.objects = fromVariable("SHADELAB_MAX_OBJECTS", budget.objects);
    budget.objFileBytes = fromVariable("SHADELAB_MAX_OBJ_BYTES", budget.objFileBytes);
    return budget;
}

std::optional<std::string> BudgetMeter::spend(Resource what, std::uint64_t amount) {
    std::uint64_t& spent = spent_[static_cast<int>(what)];
    const std::uint64_t limit = budget_.limit(what);
    // Compared by subtraction, so a hostile amount cannot wrap the sum around below the limit.
    if (spent <= limit && amount <= limit - spent) {
        spent += amount;
        return std::nullopt;
    }
    const ResourceInfo& info = resourceInfo(what);
    std::string message = "over the " + std::string(info.noun) + " budget: this asks for " +
                          std::to_string(amount) + " " + info.noun + ", and the scene may use " +
                          std::to_string(limit) + " in all (" + info.note + ")";
    if (info.variable != nullptr) {
        message += "; use fewer, or raise the budget with the environment variable " +
                   std::string(info.variable) + "=N";
    } else {
        message += ", which cannot be raised; use fewer";
    }
    return message;
}

std::uint64_t BudgetMeter::spent(Resource what) const {
    return spent_[static_cast<int>(what)];
}

} // namespace shadelab::scene
