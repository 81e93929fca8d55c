// SPDX-License-Identifier: MIT
#pragma once
// The resource budget of one scene: how much a scene file may ask for before anything is
// allocated. A 900-byte file can otherwise ask for eight 4096x4096 spheres (about 19 GB).
// Each reader charges what it is about to build (Validator::charge) and is refused, with the
// budget's name and how to raise it, before it allocates. The numbers are in
// docs/scene-format.md ("Limits"); each can be raised with an environment variable.
//
// Adding a resource: a Resource value, a line in resourceInfo() (Budget.cpp), and one call to
// check.charge(node, Resource::X, amount) where the reader learns the amount.

#include <cstdint>
#include <optional>
#include <string>

namespace shadelab::scene {

enum class Resource {
    Triangles, // drawn per frame: each object's mesh counts once per object
    Texels,    // texture image pixels, summed over the distinct images a scene loads
    Objects,   // entries of "objects"
    Lights,    // entries of "lights"
};

struct Budget {
    std::uint64_t triangles = 20'000'000; // SHADELAB_MAX_TRIANGLES
    std::uint64_t texels = 67'108'864;    // SHADELAB_MAX_TEXELS: 64 Mi, four 4096x4096 images
    std::uint64_t objects = 10'000;       // SHADELAB_MAX_OBJECTS
    std::uint64_t lights = 16;            // the shaders' light array; it cannot be raised
    // Not a sum but a size: the largest OBJ file read (geometry::maxObjFileBytes by default).
    std::uint64_t objFileBytes = 64u * 1024u * 1024u; // SHADELAB_MAX_OBJ_BYTES

    std::uint64_t limit(Resource what) const;

    // The defaults, with each SHADELAB_MAX_* variable that is set replacing its number. Throws
    // std::invalid_argument naming the variable when one is not a positive whole number.
    static Budget fromEnvironment();
};

// What a scene has asked for so far, against its budget.
class BudgetMeter {
public:
    explicit BudgetMeter(Budget budget) : budget_(budget) {}

    // Adds `amount`. Returns nothing within the budget; over it, the message (without a
    // position): "asks for N triangles in all, over the budget of M; ...how to raise it".
    std::optional<std::string> spend(Resource what, std::uint64_t amount);

    std::uint64_t spent(Resource what) const;
    const Budget& budget() const { return budget_; }

private:
    Budget budget_;
    std::uint64_t spent_[4] = {0, 0, 0, 0};
};

} // namespace shadelab::scene
