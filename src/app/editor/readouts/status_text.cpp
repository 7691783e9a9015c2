// The status bar's readouts: the cursor's world coordinates, the point under it, in digits a pixel resolves.
#include "editor/readouts/status_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "curves/patches.hpp"

namespace splinelab {

std::string pointName(const Document& doc, const PointRef& ref) {
    if (ref.curve < 0 || ref.curve >= static_cast<int>(doc.curves.size())) return "";
    const Curve& c = doc.curves[static_cast<size_t>(ref.curve)];
    if (ref.index < 0 || ref.index >= static_cast<int>(c.points.size())) return "";
    const std::string curve = c.name.empty() ? "curve " + std::to_string(ref.curve) : "curve \"" + c.name + "\"";
    const std::string k = std::to_string(ref.index);
    if (ref.handle) return "gradient of knot " + k + " of " + curve;
    return (isInterpolating(c.kind) ? "knot " : "P") + k + " of " + curve;
}

std::string formatCoordinate(double v, double pixelsPerUnit) {
    if (!std::isfinite(v)) return v != v ? "nan" : (v > 0 ? "inf" : "-inf");
    const double perPixel = pixelsPerUnit > 0 && std::isfinite(pixelsPerUnit) ? 1 / pixelsPerUnit : 1;
    const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(perPixel) - 1e-9)), 0, 12);
    char buf[64];
    std::snprintf(buf, sizeof buf, std::abs(v) < 1e15 ? "%.*f" : "%.*g", std::abs(v) < 1e15 ? decimals : 6, v);
    std::string out = buf;
    if (out.find_first_not_of("-0.") == std::string::npos) return "0";  // no "-0", no "-0.00"
    return out;
}

std::string cursorWorldText(const EditorState& s) {
    if (!s.cursorPixel || !s.view.canvas().contains(*s.cursorPixel)) return "";
    const glm::dvec2 w = s.view.pixelToWorld(*s.cursorPixel);
    return "x " + formatCoordinate(w.x, s.view.scale) + ", y " + formatCoordinate(w.y, s.view.scale);
}

std::string pointUnderCursorText(const EditorState& s) {
    const auto* drag = std::get_if<PointDrag>(&s.gesture);
    const std::optional<PointRef> ref = drag ? std::optional<PointRef>(drag->primary) : s.focus.selection.hovered;
    if (!ref) return "";
    const std::string name = pointName(s.doc, *ref);
    if (name.empty()) return "";
    const Curve& c = s.doc.curves[static_cast<size_t>(ref->curve)];
    Point p = c.points[static_cast<size_t>(ref->index)];
    if (ref->handle) {
        if (curveProblem(c)) return name;
        const size_t k = static_cast<size_t>(ref->index);  // the gradient itself, as the points table shows it (O(1))
        p = 3.0 * (knotHandle(c, k) - c.points[k]);
    }
    std::string out = name + ": (" + formatCoordinate(p.x, s.view.scale) + ", " + formatCoordinate(p.y, s.view.scale);
    if (c.dim == 3) out += ", " + formatCoordinate(p.z, s.view.scale);
    return out + ")";
}

}  // namespace splinelab
