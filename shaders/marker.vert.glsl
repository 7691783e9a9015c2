// Expands one marker (an instance) into a screen-space quad around its centre.
#version 330 core
layout(location = 0) in vec2 aCentre;    // pixels (y down)
layout(location = 1) in vec3 aShape;     // radius, shape (0 disc, 1 square, 2 diamond), outline width
layout(location = 2) in vec4 aFill;      // straight alpha
layout(location = 3) in vec4 aOutline;

uniform vec2 uViewport;

flat out vec2 vCentre;
flat out vec3 vShape;
flat out vec4 vFill;
flat out vec4 vOutline;

void main() {
    float r = aShape.x + 1.5;
    vec2 corner = vec2((gl_VertexID % 2 == 0) ? -r : r, gl_VertexID < 2 ? -r : r);
    vec2 p = aCentre + corner;
    vCentre = aCentre;
    vShape = aShape;
    vFill = aFill;
    vOutline = aOutline;
    gl_Position = vec4(p.x / uViewport.x * 2.0 - 1.0, 1.0 - p.y / uViewport.y * 2.0, 0.0, 1.0);
}
