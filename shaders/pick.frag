// Picking: the object's number + 1 into an unsigned integer attachment (GL_R32UI), so 0 means
// no object and any number of objects fits, unlike the stencil's 255.

uniform uint uObjectId;

layout(location = 0) out uint fragObjectId;

void main() {
    fragObjectId = uObjectId;
}
