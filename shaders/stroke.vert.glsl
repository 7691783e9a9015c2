// Expands one segment (an instance) into a screen-space quad covering its round-capped capsule plus 1 px.
#version 330 core
layout(location = 0) in vec2 aA;     // segment start, pixels (y down)
layout(location = 1) in vec2 aB;     // segment end
layout(location = 2) in float aS0;   // length along the stroke at aA, for dashes

uniform vec2 uViewport;              // target size in pixels
uniform float uHalfWidth;            // >= 0.5

flat out vec2 vA;
flat out vec2 vB;
flat out float vS0;

void main() {
    vec2 d = aB - aA;
    float len = length(d);
    vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    vec2 nrm = vec2(-dir.y, dir.x);
    float r = uHalfWidth + 1.0;
    // Triangle strip corners 0..3: start-right, start-left, end-right, end-left.
    vec2 base = gl_VertexID < 2 ? aA - dir * r : aB + dir * r;
    vec2 p = base + nrm * ((gl_VertexID % 2 == 0) ? -r : r);
    vA = aA;
    vB = aB;
    vS0 = aS0;
    gl_Position = vec4(p.x / uViewport.x * 2.0 - 1.0, 1.0 - p.y / uViewport.y * 2.0, 0.0, 1.0);
}
