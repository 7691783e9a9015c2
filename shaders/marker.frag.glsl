// A marker from its signed distance: the outline band [r - w, r] over the fill, both anti-aliased.
#version 330 core
flat in vec2 vCentre;
flat in vec3 vShape;
flat in vec4 vFill;
flat in vec4 vOutline;

uniform vec2 uViewport;

out vec4 fragColour;         // premultiplied alpha

void main() {
    vec2 q = vec2(gl_FragCoord.x, uViewport.y - gl_FragCoord.y) - vCentre;
    float r = vShape.x;
    float d;
    if (vShape.y < 0.5) {
        d = length(q) - r;
    } else if (vShape.y < 1.5) {
        vec2 a = abs(q) - vec2(r);
        d = length(max(a, 0.0)) + min(max(a.x, a.y), 0.0);
    } else {
        d = (abs(q.x) + abs(q.y) - r) * 0.70710678;
    }
    float outer = clamp(0.5 - d, 0.0, 1.0);
    float inner = clamp(0.5 - (d + vShape.z), 0.0, 1.0);
    vec4 fill = vec4(vFill.rgb * vFill.a, vFill.a);
    vec4 outline = vec4(vOutline.rgb * vOutline.a, vOutline.a);
    vec4 colour = fill * inner + outline * (outer - inner);
    if (colour.a <= 0.0) discard;
    fragColour = colour;
}
