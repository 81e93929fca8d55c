// SPDX-License-Identifier: MIT
#pragma once
// How the Renderer draws. The defaults are what headless renders need: every object at full
// detail, so they match the CPU reference exactly. Culling and sorting never change a pixel
// (an object outside the frustum covers none; the depth test decides, whatever the order), so
// they are on everywhere, and so is skipping the hidden back faces of closed solids; LOD changes
// the triangles and is for the viewer and the bench.

namespace shadelab::render {

struct RendererOptions {
    // The course's way, kept so the gain stays measurable: every object in scene order, no
    // culling, no LOD, no sorting, the program bound again for every object.
    bool naive = false;
    // Coarser tessellations of procedural meshes when they cover few pixels (render/Lod.h).
    bool levelOfDetail = false;
    // Back faces of closed solids are not drawn while the camera is outside the object's
    // bounding sphere (render/ClosedMeshes.h): the same pixels for fewer fragments. Off only to
    // compare with the naive path pixel for pixel, or when the depth test is the lesson.
    bool cullBackFaces = true;
    // Runs of sorted draws that share program, material, texture and mesh become one
    // instanced draw (render/InstanceBuffer.h). The same pixels (tested); fewer calls and
    // uploads. On for the viewer and the bench, off by default so that the upload counts the
    // Observer tests check stay one draw per object.
    bool instancing = false;
    // Shadow maps for the lights that cast shadows (SCENE_FORMAT.md, "Shadows"); the viewer's
    // key and checkbox turn them off. A scene where no light casts shadows draws none either way.
    bool shadows = true;
    // A material's normal, specular, roughness, occlusion and emissive maps (docs/lighting.md,
    // "Maps"). Off, every surface is drawn as if it had none, so the viewer's key and the page's
    // checkbox show what the maps add; the emissive colour, a material value, still glows.
    bool surfaceMaps = true;
    // Under the environment light, a specular lobe narrower than the first prefiltered level
    // reads a cube prefiltered at its own roughness (render/EnvironmentMaps.h), made when a
    // material first asks for it. Off, every lobe reads the blend of two levels: the viewer's
    // moving frames, so that a roughness slider dragged below 0.25 prefilters no cube per frame
    // (the resting frame after it makes the one it stops at).
    bool exactEnvironmentLobes = true;
};

} // namespace shadelab::render
