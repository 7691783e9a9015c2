// The edits of whole curves, each one undo step: add, remove, rename, hide, close, change the kind, replace.
#include <algorithm>

#include "curves/curve.hpp"
#include "editor/edits/edit_steps.hpp"
#include "editor/edits/edits.hpp"
#include "editor/edits/placement.hpp"

namespace splinelab {

bool addCurve(EditorState& s, CurveKind kind) {
    const Box2 vis = s.view.visibleWorld();
    glm::dvec2 c = (vis.min + vis.max) * 0.5;
    double r = std::min(vis.max.x - vis.min.x, vis.max.y - vis.min.y) / 5;
    // In empty space: the examples span [-1, 1] x [-0.8, 1] r, and the curves swing out a little further. At a
    // fifth of the view, else smaller, else (a crowded view) at the centre.
    bool placed = false;
    for (int attempt = 0; attempt < 3 && !placed; ++attempt, r /= 1.6) {
        const double rp = s.view.worldToPixels(r);
        if (const auto at = emptyPlaceInView(s.doc.curves, s.view, glm::dvec2(2.3 * rp, 2.2 * rp))) {
            c = s.view.pixelToWorld(*at + glm::dvec2(0, 0.1 * rp));  // the box is centred on y = 0.1 r
            placed = true;
        }
    }
    if (!placed) r = std::min(vis.max.x - vis.min.x, vis.max.y - vis.min.y) / 5;
    auto at = [&](double x, double y) { return Point(c.x + x * r, c.y + y * r, 0.0); };
    Curve curve;
    curve.kind = kind;
    switch (kind) {
        case CurveKind::Bezier: curve.points = {at(-1, -0.5), at(-0.5, 1), at(0.5, 1), at(1, -0.5)}; break;
        case CurveKind::BezierSpline:
            curve.points = {at(-1, 0), at(-0.8, 0.8), at(-0.3, 0.8), at(0, 0), at(0.3, -0.8), at(0.8, -0.8), at(1, 0)};
            break;
        case CurveKind::Hermite: curve.points = {at(-1, -0.3), at(0, 0.6), at(1, -0.3)}; break;
        case CurveKind::Quadratic:
        case CurveKind::Parabola: curve.points = {at(-1, -0.5), at(0, 0.5), at(1, -0.5)}; break;
        case CurveKind::Polynomial: curve.points = {at(-1, 0), at(-0.33, 0.7), at(0.33, -0.7), at(1, 0)}; break;
        case CurveKind::BSpline:  // degree 3 on the default clamped knots: five control points, two segments
            curve.points = {at(-1, -0.5), at(-0.5, 1), at(0, -0.3), at(0.5, 1), at(1, -0.5)};
            break;
        case CurveKind::NaturalCubic:
        case CurveKind::CatmullRom: curve.points = {at(-1, -0.3), at(-0.33, 0.6), at(0.33, -0.4), at(1, 0.3)}; break;
    }
    curve.name = std::string(kindName(kind)) + " " + std::to_string(s.doc.curves.size());
    if (auto problem = curveProblem(curve)) {  // only when the view is degenerate
        setStatus(s, "cannot add a curve here: " + *problem, true);
        return false;
    }
    const int index = static_cast<int>(s.doc.curves.size());
    s.doc.curves.push_back(curve);
    noteEdit(s, {SceneEdit::Kind::Inserted, index, 0, -1});
    s.history.record("add a " + std::string(kindName(kind)), {CurveEdit{index, std::nullopt, curve}});
    selectCurve(s, index);
    setStatus(s, "added " + curve.name + (placed ? "" : " at the centre: the view has no empty place for it"));
    return true;
}

bool removeCurve(EditorState& s, int curve) {
    if (!validCurveIndex(s, curve)) return false;
    Curve before = curveAt(s, curve);
    s.doc.curves.erase(s.doc.curves.begin() + curve);
    noteEdit(s, {SceneEdit::Kind::Removed, curve, 0, -1});
    s.history.record("delete a curve", {CurveEdit{curve, std::move(before), std::nullopt}});
    clearSelection(s);
    s.focus.selection.hovered.reset();
    return true;
}

bool renameCurve(EditorState& s, int curve, const std::string& name) {
    if (!validCurveIndex(s, curve)) return false;
    Curve c = curveAt(s, curve);
    c.name = name;
    return recordCurveChange(s, curve, std::move(c), "rename a curve");
}

bool setCurveHidden(EditorState& s, int curve, bool hidden) {
    if (!validCurveIndex(s, curve)) return false;
    Curve c = curveAt(s, curve);
    c.hidden = hidden;
    return recordCurveChange(s, curve, std::move(c), hidden ? "hide a curve" : "show a curve");
}

bool setCurveClosed(EditorState& s, int curve, bool closed) {
    if (!validCurveIndex(s, curve)) return false;
    Curve c = curveAt(s, curve);
    if (c.kind != CurveKind::Hermite && c.kind != CurveKind::BSpline && c.kind != CurveKind::NaturalCubic &&
        c.kind != CurveKind::CatmullRom)
        return false;
    if (c.closed == closed) return false;
    c.closed = closed;
    if (closed && c.kind == CurveKind::BSpline) c.knots.clear();  // the periodic uniform knots
    if (closed && c.kind == CurveKind::NaturalCubic) c.endTangents = {};  // a closed curve has no ends
    if (auto problem = curveProblem(c)) {
        setStatus(s, "refused: " + *problem, true);
        return false;
    }
    return recordCurveChange(s, curve, std::move(c), closed ? "close a curve" : "open a curve");
}

bool changeKind(EditorState& s, int curve, CurveKind kind, bool keepShape) {
    if (!validCurveIndex(s, curve)) return false;
    const Curve& c = curveAt(s, curve);
    const std::string from(kindName(c.kind)), to(kindName(kind));
    if (c.kind == kind) return false;
    ShapeConversion shape = keepShape ? convertKeepingShape(c, kind) : ShapeConversion{};
    KeptPoints kept = keepShape ? KeptPoints{} : reinterpretKeepingPoints(c, kind);
    std::optional<Curve> r = keepShape ? std::move(shape.curve) : std::optional<Curve>(std::move(kept.curve));
    if (!r) {  // convertKeepingShape says why, in a line for the user
        setStatus(s, shape.reason.empty() ? "no exact conversion from " + from + " to " + to + " for this curve" : shape.reason, true);
        return false;
    }
    if (auto problem = savedCurveProblem(*r)) {
        setStatus(s, "refused: as " + to + ", " + *problem, true);
        return false;
    }
    recordCurveChange(s, curve, std::move(*r), (keepShape ? "convert to " : "reinterpret as ") + to);
    s.focus.selection.points.clear();
    validateSelection(s);
    setStatus(s, keepShape          ? from + " converted to " + to + ": the same shape"
                 : kept.change.empty() ? "the same points read as " + to + ": see how the curve changes"
                                       : "the points read as " + to + ", " + kept.change + ": see how the curve changes");
    return true;
}

bool replaceCurve(EditorState& s, int curve, Curve replacement, const std::string& label) {
    if (!validCurveIndex(s, curve)) return false;
    if (auto problem = savedCurveProblem(replacement)) {
        setStatus(s, "refused: " + *problem, true);
        return false;
    }
    const bool changed = recordCurveChange(s, curve, std::move(replacement), label);
    validateSelection(s);
    return changed;
}

}  // namespace splinelab
