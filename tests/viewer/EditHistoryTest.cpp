// SPDX-License-Identifier: MIT
// The undo history (viewer/EditHistory.h) on a scene without a window: snapshots, what counts
// as a change, the bound, groups, and redo dropped by a new edit.

#include <gtest/gtest.h>

#include "scene/SceneEdits.h"
#include "scene/SceneLoader.h"
#include "viewer/EditHistory.h"

namespace shadelab::viewer {
namespace {

TEST(EditHistory, ADeleteUndoneGivesTheSceneBackAndRedoDeletesAgain) {
    scene::Scene scene = scene::loadBuiltinScene("four-spheres");
    EditHistory history;
    SceneSnapshot before = snapshotOf(scene, 1, -1);
    before.label = "delete";
    scene::removeObject(scene, 1);
    ASSERT_TRUE(changedSince(before, scene));
    history.record(std::move(before), "");
    ASSERT_EQ(scene.objects.size(), 3u);

    const auto back = history.undo(snapshotOf(scene, -1, -1));
    ASSERT_TRUE(back);
    restoreSnapshot(scene, *back);
    EXPECT_EQ(scene.objects.size(), 4u);
    EXPECT_EQ(scene.objects[1].name, "west");
    EXPECT_EQ(back->selectedObject, 1) << "the deleted object comes back selected";
    EXPECT_EQ(back->label, "delete");
    EXPECT_EQ(history.undoCount(), 0u);
    EXPECT_EQ(history.redoCount(), 1u);

    const auto forward = history.redo(snapshotOf(scene, 1, -1));
    ASSERT_TRUE(forward);
    restoreSnapshot(scene, *forward);
    EXPECT_EQ(scene.objects.size(), 3u);
    EXPECT_EQ(forward->label, "delete");
    EXPECT_FALSE(history.redo(snapshotOf(scene, -1, -1))) << "nothing more to redo";
}

TEST(EditHistory, WhatCountsAsAChange) {
    scene::Scene scene = scene::loadBuiltinScene("four-spheres");
    const SceneSnapshot before = snapshotOf(scene, -1, -1);
    EXPECT_FALSE(changedSince(before, scene));
    EXPECT_FALSE(changedSince(snapshotOf(scene, 2, 0), scene)) << "a selection is no edit";
    scene.objects[0].placement.offset.x = 0.5f;
    EXPECT_TRUE(changedSince(before, scene)) << "a gizmo move";
    scene.objects[0].placement = {};
    scene::ownSurface(scene, 2).params.h = 7.0f;
    EXPECT_TRUE(changedSince(before, scene)) << "a parameter";
    restoreSnapshot(scene, before);
    EXPECT_FALSE(changedSince(before, scene));
    scene::Light light = scene.lights.lights()[0];
    light.position.x = 1.0f;
    scene.lights.set(0, light);
    EXPECT_TRUE(changedSince(before, scene)) << "a light moved";
    restoreSnapshot(scene, before);
    scene.lights.setAmbient(glm::vec3(0.25f));
    EXPECT_TRUE(changedSince(before, scene)) << "the ambient";
    restoreSnapshot(scene, before);
    scene.materials.edit(scene.materials.namedIds().front()).params.h = 3.0f;
    EXPECT_TRUE(changedSince(before, scene)) << "a named material";
    restoreSnapshot(scene, before);
    scene.shadowMaps.size = 512;
    EXPECT_TRUE(changedSince(before, scene)) << "the shadow maps";
}

TEST(EditHistory, IsBoundedAndANewEditDropsRedo) {
    scene::Scene scene = scene::loadBuiltinScene("four-spheres");
    EditHistory history(5);
    for (int i = 0; i < 8; ++i) {
        SceneSnapshot before = snapshotOf(scene, -1, -1);
        before.label = "edit " + std::to_string(i);
        scene::ownSurface(scene, 0).params.h = static_cast<float>(i + 1);
        history.record(std::move(before), "");
    }
    EXPECT_EQ(history.undoCount(), 5u) << "the oldest three are gone";
    for (int i = 7; i >= 3; --i) {
        const auto back = history.undo(snapshotOf(scene, -1, -1));
        ASSERT_TRUE(back);
        EXPECT_EQ(back->label, "edit " + std::to_string(i));
        restoreSnapshot(scene, *back);
    }
    EXPECT_FALSE(history.undo(snapshotOf(scene, -1, -1)));
    EXPECT_FLOAT_EQ(scene.materialOf(0).h, 3.0f) << "as edit 3 found it";
    EXPECT_EQ(history.redoCount(), 5u);
    history.record(snapshotOf(scene, -1, -1), "");
    EXPECT_EQ(history.redoCount(), 0u);
}

TEST(EditHistory, AnOpenGroupIsOneEntryUntilClosed) {
    EditHistory history;
    scene::Scene scene = scene::loadBuiltinScene("four-spheres");
    EXPECT_FALSE(history.continues("light drag"));
    history.record(snapshotOf(scene, -1, -1), "light drag");
    EXPECT_TRUE(history.continues("light drag"));
    EXPECT_FALSE(history.continues("gizmo drag"));
    EXPECT_FALSE(history.continues("")) << "an ungrouped edit is always its own";
    history.close();
    EXPECT_FALSE(history.continues("light drag"));
    history.record(snapshotOf(scene, -1, -1), "");
    EXPECT_FALSE(history.continues(""));
    EXPECT_EQ(history.undoCount(), 2u);
}

} // namespace
} // namespace shadelab::viewer
