// The spline families' parameters as editor edits, each through replaceCurve: one undo step, checked by curveProblem.
#include "editor/edits/curve_params.hpp"
#include "editor/edits/edits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "curves/kind_facts.hpp"

namespace splinelab {

namespace {

// The curve exists and its kind has the parameter (the document key it owns).
bool hasParameter(const EditorState& s, int curve, const char* key) {
    return curve >= 0 && curve < static_cast<int>(s.doc.curves.size()) &&
           ownsKey(s.doc.curves[static_cast<size_t>(curve)].kind, key);
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

}  // namespace

std::string_view alphaName(double alpha) {
    for (const NamedAlpha& a : kNamedAlphas)
        if (a.alpha == alpha) return a.name;
    return {};
}

bool setCurveAlpha(EditorState& s, int curve, double alpha) {
    if (!hasParameter(s, curve, "alpha")) return false;
    if (!(alpha >= 0 && alpha <= 1)) {
        setStatus(s, "refused: alpha must be a number in [0, 1] (0 uniform, 0.5 centripetal, 1 chordal)", true);
        return false;
    }
    Curve c = s.doc.curves[static_cast<size_t>(curve)];
    if (c.alpha == alpha) return false;
    c.alpha = alpha;
    const std::string_view name = alphaName(alpha);
    const std::string text = "alpha " + number(alpha) + (name.empty() ? "" : " (" + std::string(name) + ")");
    if (!replaceCurve(s, curve, std::move(c), "set " + text)) return false;
    setStatus(s, "catmull-rom " + text);
    return true;
}

bool previewCurveAlpha(EditorState& s, int curve, double alpha) {
    if (!hasParameter(s, curve, "alpha") || !(alpha >= 0 && alpha <= 1)) return false;
    Curve& c = s.doc.curves[static_cast<size_t>(curve)];
    if (c.alpha == alpha) return false;
    c.alpha = alpha;
    noteEdit(s, {SceneEdit::Kind::Curve, curve, 0, -1});
    return true;
}

int maxDegreeFor(const Curve& c) {
    const int points = static_cast<int>(std::min<size_t>(c.points.size(), static_cast<size_t>(kMaxBSplineDegree) + 1));
    return std::max(1, points - 1);
}

bool setCurveDegree(EditorState& s, int curve, int degree) {
    if (!hasParameter(s, curve, "degree")) return false;
    Curve c = s.doc.curves[static_cast<size_t>(curve)];
    const int most = maxDegreeFor(c);
    if (degree < 1 || degree > most) {
        setStatus(s, "refused: degree " + std::to_string(degree) + " needs at least " + std::to_string(degree + 1) +
                         " control points and at most " + std::to_string(kMaxBSplineDegree) + "; this curve can take 1 to " +
                         std::to_string(most),
                  true);
        return false;
    }
    if (c.degree == degree) return false;
    const bool hadKnots = !c.knots.empty();
    c.degree = degree;
    c.knots.clear();  // m + p + 1 of them: the count changes with p
    if (!replaceCurve(s, curve, std::move(c), "set the degree to " + std::to_string(degree))) return false;
    setStatus(s, "bspline of degree " + std::to_string(degree) +
                     (hadKnots ? ": its knots are now the clamped uniform default" : ""));
    return true;
}

Point presentEndDerivative(const Curve& c, int end) {
    if (curveProblem(c)) return Point(0.0);
    const Domain d = curveDomain(c);
    return curveDeriv(c, end == 0 ? d.t0 : d.t1);
}

bool setEndTangent(EditorState& s, int curve, int end, std::optional<Point> tangent) {
    if (!hasParameter(s, curve, "end_tangents") || (end != 0 && end != 1)) return false;
    Curve c = s.doc.curves[static_cast<size_t>(curve)];
    if (c.closed) {
        setStatus(s, "refused: a closed natural-cubic has no ends; open it first", true);
        return false;
    }
    if (tangent) {
        if (c.dim == 2) tangent->z = 0;
        if (!isFinitePoint(*tangent)) {
            setStatus(s, "refused: an end tangent must be finite numbers", true);
            return false;
        }
    }
    if (c.endTangents[static_cast<size_t>(end)] == tangent) return false;
    c.endTangents[static_cast<size_t>(end)] = tangent;
    const std::string which = end == 0 ? "start" : "end";
    return replaceCurve(s, curve, std::move(c), tangent ? "clamp the " + which : "make the " + which + " natural");
}

}  // namespace splinelab
