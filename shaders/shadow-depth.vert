// The shadow pass: every shadow-casting object's triangles into one layer of the depth map,
// from the light's view. Only depth is written.

layout(location = ATTRIB_POSITION) in vec3 aPosition;

uniform mat4 uLightMatrix; // the layer's projection * view * the object's model matrix

void main() { gl_Position = uLightMatrix * vec4(aPosition, 1.0); }
