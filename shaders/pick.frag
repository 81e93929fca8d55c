// SPDX-License-Identifier: MIT
// Picking: the object's number + 1 into an unsigned integer attachment (GL_R32UI), so 0 means
// no object and any number of objects fits, unlike the stencil's 255.

uniform uint uObjectId;
// Where the depth buffer cannot be read back (WebGL2), a second pass writes the depth's bits
// instead (render/PickPass.cpp); false, its never-set value, elsewhere.
uniform bool uDepthAsId;

layout(location = 0) out uint fragObjectId;

void main() {
    fragObjectId = uDepthAsId ? floatBitsToUint(gl_FragCoord.z) : uObjectId;
}
