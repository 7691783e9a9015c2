// The kind controls' choices: the groups, the counterpart of a kind, and the two conversions asked of src/curves.
#include "editor/kind_choice.hpp"

namespace splinelab {

namespace {

constexpr CurveKind kInterpolating[] = {CurveKind::Hermite,    CurveKind::NaturalCubic, CurveKind::CatmullRom,
                                        CurveKind::Polynomial, CurveKind::Quadratic,    CurveKind::Parabola};
constexpr CurveKind kApproximating[] = {CurveKind::Bezier, CurveKind::BezierSpline, CurveKind::BSpline};
constexpr KindGroup kGroups[] = {{"interpolating", kInterpolating}, {"approximating", kApproximating}};

}  // namespace

std::span<const KindGroup> kindGroups() { return kGroups; }

CurveKind counterpartKind(CurveKind k) {
    switch (k) {
        case CurveKind::Bezier: return CurveKind::Polynomial;
        case CurveKind::BezierSpline: return CurveKind::Hermite;
        case CurveKind::Hermite: return CurveKind::BezierSpline;
        case CurveKind::Polynomial:
        case CurveKind::Quadratic:
        case CurveKind::Parabola: return CurveKind::Bezier;
        case CurveKind::BSpline: return CurveKind::NaturalCubic;  // the C2 cubic families
        case CurveKind::NaturalCubic: return CurveKind::BSpline;
        case CurveKind::CatmullRom: return CurveKind::BezierSpline;  // exact, as a hermite to its spline
    }
    return CurveKind::Bezier;
}

KindChoice kindChoice(const Curve& c, CurveKind target) {
    KindChoice k;
    k.current = c.kind;
    k.target = target;
    if (target == c.kind) {
        k.keepShape.reason = k.keepPoints.reason = "the curve is a " + std::string(kindName(target)) + " already";
        return k;
    }
    if (const auto problem = curveProblem(c)) {
        k.keepShape.reason = k.keepPoints.reason = "the curve is not valid: " + *problem;
        return k;
    }
    const ShapeConversion shape = convertKeepingShape(c, target);
    k.keepShape.possible = shape.curve && !curveProblem(*shape.curve);
    k.keepShape.reason = shape.curve ? (k.keepShape.possible ? "" : *curveProblem(*shape.curve)) : shape.reason;
    const Curve points = reinterpretKeepPoints(c, target);
    const auto problem = curveProblem(points);
    k.keepPoints.possible = !problem;
    if (problem) k.keepPoints.reason = *problem;
    return k;
}

}  // namespace splinelab
