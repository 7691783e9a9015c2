// Coverage of a pixel by a round-capped capsule (box-filtered distance), optionally dashed. The coverage also
// goes to the depth buffer, so the renderer keeps only the best-covering segment of a batch per pixel.
#version 330 core
flat in vec2 vA;
flat in vec2 vB;
flat in float vS0;

uniform vec2 uViewport;
uniform float uHalfWidth;    // >= 0.5; thinner lines fade through uAlphaScale instead
uniform float uAlphaScale;
uniform vec4 uColour;        // straight alpha
uniform vec2 uDash;          // (dash, gap) in pixels; dash == 0: solid

out vec4 fragColour;         // premultiplied alpha

void main() {
    vec2 p = vec2(gl_FragCoord.x, uViewport.y - gl_FragCoord.y);
    vec2 ab = vB - vA;
    float len2 = dot(ab, ab);
    float h = len2 > 0.0 ? clamp(dot(p - vA, ab) / len2, 0.0, 1.0) : 0.0;
    float dist = length(p - (vA + ab * h));
    float coverage = clamp(uHalfWidth + 0.5 - dist, 0.0, 1.0);
    if (uDash.x > 0.0) {
        float s = vS0 + h * sqrt(len2);
        float phase = mod(s, uDash.x + uDash.y);
        coverage *= clamp(min(phase, uDash.x - phase) + 0.5, 0.0, 1.0);
    }
    coverage *= uAlphaScale * uColour.a;
    if (coverage <= 0.0) discard;
    gl_FragDepth = 1.0 - 0.5 * coverage;
    fragColour = vec4(uColour.rgb * coverage, coverage);
}
