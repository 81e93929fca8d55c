// SPDX-License-Identifier: MIT
// Trees and bushes: well formed, outward, within budget, in the unit cube, on the atlas, and
// the same for the same seed but different for different seeds.

#include <cstring>
#include <set>

#include <gtest/gtest.h>

#include "MeshChecks.h"
#include "geometry/Meshes.h"

namespace shadelab::geometry {
namespace {

bool identical(const MeshData& a, const MeshData& b) {
    return a.indices == b.indices && a.vertices.size() == b.vertices.size() &&
           std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(Vertex)) ==
               0;
}

void expectStandsInTheUnitCube(const MeshData& mesh) {
    float lowest = 1e9f;
    for (const Vertex& v : mesh.vertices) {
        lowest = std::min(lowest, v.position.y);
        for (int c = 0; c < 3; ++c) {
            ASSERT_LE(std::abs(v.position[c]), 1.0f + 1e-5f);
        }
    }
    EXPECT_NEAR(lowest, -1.0f, 1e-5f);
}

// Every vertex is in the trunk's band or the canopy's, both are used, and the trunk's band
// holds the lowest vertex (the trunk stands on the ground, not the leaves).
void expectAtlasBands(const MeshData& mesh) {
    bool trunk = false, canopy = false;
    const Vertex* lowest = &mesh.vertices.front();
    for (const Vertex& v : mesh.vertices) {
        const bool inTrunk = v.uv.y >= trunkVMin - 1e-6f && v.uv.y <= trunkVMax + 1e-6f;
        const bool inCanopy = v.uv.y >= canopyVMin - 1e-6f && v.uv.y <= canopyVMax + 1e-6f;
        ASSERT_TRUE(inTrunk || inCanopy) << "v = " << v.uv.y;
        trunk |= inTrunk;
        canopy |= inCanopy;
        lowest = v.position.y < lowest->position.y ? &v : lowest;
    }
    EXPECT_TRUE(trunk);
    EXPECT_TRUE(canopy);
    EXPECT_LT(lowest->uv.y, 0.5f);
    EXPECT_LT(trunkVMax, 0.5f);
    EXPECT_GE(canopyVMin, 0.5f);
}

void expectGoodPlant(const MeshData& mesh) {
    checks::expectWellFormed(mesh);
    checks::expectUvsWithin(mesh, 1.3f); // crowns are icospheres, u runs past 1 at the seam
    checks::expectTangentsAlongU(mesh);
    checks::expectNormalsAwayFromPartCentroids(mesh);
    expectStandsInTheUnitCube(mesh);
    expectAtlasBands(mesh);
}

TEST(Tree, ManySeedsAreWellFormedAndWithinBudget) {
    std::set<std::size_t> counts;
    for (std::uint32_t seed = 0; seed < 30; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const MeshData tree = makeTree({.seed = seed});
        expectGoodPlant(tree);
        EXPECT_LE(tree.triangleCount(), 1500u);
        counts.insert(tree.triangleCount());
    }
    // Conifers and broadleaves of 3 and 4 crowns have different counts; all should occur.
    EXPECT_GE(counts.size(), 3u);
}

TEST(Bush, ManySeedsAreWellFormedAndWithinBudget) {
    for (std::uint32_t seed = 0; seed < 30; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const MeshData bush = makeBush({.seed = seed});
        expectGoodPlant(bush);
        EXPECT_LE(bush.triangleCount(), 800u);
        float top = -1.0f, reach = 0.0f;
        for (const Vertex& v : bush.vertices) {
            top = std::max(top, v.position.y);
            reach = std::max({reach, std::abs(v.position.x), std::abs(v.position.z)});
        }
        EXPECT_LT(top + 1.0f, 2.0f * reach); // wider than tall
    }
}

// Leaf cards (TreeDesc::leafCards): the trunk of the same seed, then quads on the whole canopy
// band, each a flat card facing one way, at every level of detail and the same every time.
TEST(Tree, LeafCardsAreQuadsOnTheCanopyBandOverTheSameTrunk) {
    for (std::uint32_t seed = 0; seed < 30; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const MeshData solid = makeTree({.seed = seed});
        for (int detail = 0; detail <= 2; ++detail) {
            const MeshData cards = makeTree({.seed = seed, .detail = detail, .leafCards = true});
            checks::expectWellFormed(cards);
            checks::expectTangentsAlongU(cards);
            expectStandsInTheUnitCube(cards);
            expectAtlasBands(cards);
            EXPECT_LE(cards.triangleCount(), 1500u);
            std::size_t trunk = 0, solidTrunk = 0;
            for (const Vertex& v : solid.vertices) {
                solidTrunk += v.uv.y < 0.5f ? 1 : 0;
            }
            for (const Vertex& v : cards.vertices) {
                trunk += v.uv.y < 0.5f ? 1 : 0;
            }
            if (detail == 0) {
                EXPECT_EQ(trunk, solidTrunk); // the same trunk (scaled with the whole plant)
            }
            // After the trunk, every 4 vertices are one card: 2 triangles, one normal, the
            // band's corners (0 or 1 in u, its bottom or top in v).
            const std::size_t cardVertices = cards.vertices.size() - trunk;
            ASSERT_EQ(cardVertices % 4, 0u);
            for (std::size_t i = trunk; i < cards.vertices.size(); ++i) {
                const Vertex& v = cards.vertices[i];
                EXPECT_EQ(v.normal, cards.vertices[i - (i - trunk) % 4].normal);
                EXPECT_TRUE(v.uv.x == 0.0f || v.uv.x == 1.0f);
                EXPECT_TRUE(v.uv.y == canopyVMin || v.uv.y == canopyVMax);
            }
            EXPECT_GE(cardVertices / 4, 3u * 4u); // at least a few cards a crown or cone
        }
    }
    EXPECT_TRUE(identical(makeTree({.seed = 7, .leafCards = true}),
                          makeTree({.seed = 7, .leafCards = true})));
    EXPECT_FALSE(identical(makeTree({.seed = 7, .leafCards = true}), makeTree({.seed = 7})));
}

TEST(Plants, TheSameSeedGivesTheSameMeshAndAnotherSeedAnother) {
    EXPECT_TRUE(identical(makeTree({.seed = 7}), makeTree({.seed = 7})));
    EXPECT_TRUE(identical(makeBush({.seed = 7}), makeBush({.seed = 7})));
    EXPECT_FALSE(identical(makeTree({.seed = 7}), makeTree({.seed = 8})));
    EXPECT_FALSE(identical(makeBush({.seed = 7}), makeBush({.seed = 8})));
    EXPECT_FALSE(identical(makeTree({.seed = 7}), makeBush({.seed = 7})));
}

} // namespace
} // namespace shadelab::geometry
