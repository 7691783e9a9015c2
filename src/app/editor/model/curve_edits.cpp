// Point insertion, appending, deletion and moves on one curve, each checked to leave a valid curve.
#include "editor/model/curve_edits.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <set>

#include <glm/geometric.hpp>

#include "curves/bezier.hpp"
#include "curves/bspline.hpp"
#include "curves/hermite.hpp"
#include "curves/joint_modes.hpp"
#include "curves/kind_facts.hpp"
#include "curves/measure.hpp"
#include "curves/patches.hpp"

namespace splinelab {

namespace {

// A parameter this close to a joint is the joint: splitting there would add a zero-length patch.
constexpr double kJointEpsilon = 1e-9;

CurveEditResult refuse(std::string message) { return CurveEditResult{std::nullopt, std::move(message), -1, std::nullopt}; }

CurveEditResult checked(Curve c, std::string message, int newIndex) {
    if (auto problem = curveProblem(c)) return refuse("refused: it would make the curve invalid (" + *problem + ")");
    return CurveEditResult{std::move(c), std::move(message), newIndex, std::nullopt};
}

Point flat(const Curve& c, Point p) {
    if (c.dim == 2) p.z = 0.0;
    return p;
}

// A bezier-spline's patch holding t, split there by de Casteljau: 7 points replace its 4, the same curve. As a
// splice: the patch's two handles replaced by five points (the split's handles and the new joint between them).
CurveSpliceResult splitChainSplice(const Curve& c, double t) {
    const int patches = static_cast<int>(c.points.size() - 1) / 3;
    t = std::clamp(t, 0.0, static_cast<double>(patches));
    const int j = std::min(static_cast<int>(std::floor(t)), patches - 1);
    const double mu = t - j;
    if (mu < kJointEpsilon || mu > 1 - kJointEpsilon) return {std::nullopt, std::nullopt, "there is a joint here already", -1, std::nullopt};
    const auto first = c.points.begin() + 3 * j;
    const BezierHalves h = bezierSplit(std::span<const Point>(&*first, 4), mu);
    std::vector<Point> mid = h.left;
    mid.insert(mid.end(), h.right.begin() + 1, h.right.end());  // 7 points replace 4
    for (Point& p : mid) p = flat(c, p);
    PointSplice sp;
    // The old joints stay exactly (the split's arithmetic may round them): only the handles between them change.
    sp.points = {static_cast<size_t>(3 * j + 1), {*(first + 1), *(first + 2)}, {mid.begin() + 1, mid.end() - 1}};
    // The new joint keeps the split's continuity when it is next edited (as convert's chains do): its handles are
    // collinear (G1, smooth), and of equal length at mu = 1/2 (C1 in t, symmetric); a corner only where the cubic
    // stops (a cusp). A curve without modes gets them, corners but this one.
    std::vector<MeasurePiece> halves{{h.left, {}, 0.0, 1.0}, {h.right, {}, 1.0, 2.0}};
    const std::vector<JointContinuity> split = curveJointContinuity(piecedCurve(std::move(halves), c.dim));
    const JointMode mode = split.size() == 1 ? jointModeForContinuity(split[0].parametric, split[0].geometric) : JointMode::Corner;
    if (!c.jointModes.empty()) {
        sp.jointModes = {static_cast<size_t>(j + 1), {}, {mode}};
    } else if (mode != JointMode::Corner) {
        sp.jointModes = {static_cast<size_t>(j + 1), {}, {mode}};
        sp.jointModesAllocated = true;
    }
    return {std::move(sp), std::nullopt,
            "patch split at the click: the same curve, one more joint, " + std::string(jointModeName(mode)), 3 * j + 3,
            std::nullopt};
}

CurveEditResult appliedToCopy(const Curve& c, CurveSpliceResult r) {
    if (!r.splice) return refuse(std::move(r.message));
    Curve copy = c;
    applySplice(copy, *r.splice, true);
    CurveEditResult out = checked(std::move(copy), std::move(r.message), r.newIndex);
    if (out.curve) out.shapeChange = r.shapeChange;
    return out;
}

CurveEditResult splitChainPatch(const Curve& c, double t) { return appliedToCopy(c, splitChainSplice(c, t)); }

double distanceToSegment(const Point& p, const Point& a, const Point& b) {
    const Point ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double u = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + u * ab));
}

// A bezier of degree other than 3: no kind holds its exact split, so a control point goes into the polygon edge
// nearest to the click, at the foot of the perpendicular from it.
CurveEditResult insertIntoPolygon(const Curve& c, const Point& clicked) {
    size_t best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i + 1 < c.points.size(); ++i) {
        const double d = distanceToSegment(clicked, c.points[i], c.points[i + 1]);
        if (d < bestDistance) bestDistance = d, best = i;
    }
    const Point a = c.points[best], b = c.points[best + 1], ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double u = len2 > 0 ? std::clamp(glm::dot(clicked - a, ab) / len2, 0.0, 1.0) : 0.5;
    Curve r = c;
    const int at = static_cast<int>(best) + 1;
    r.points.insert(r.points.begin() + at, flat(c, a + u * ab));
    const std::string i = std::to_string(best), j = std::to_string(best + 1);
    return checked(std::move(r),
                   "control point P" + j + " inserted into the polygon edge P" + i + "P" + j +
                       ": the curve changes (only a cubic splits into patches; Raise degree keeps the shape)",
                   at);
}

// The larger of the two one-sided distances between the polylines through a and b: how far either strays
// from the other.
double polylineDeviation(std::span<const Point> a, std::span<const Point> b) {
    auto oneSided = [](std::span<const Point> from, std::span<const Point> to) {
        double worst = 0;
        for (const Point& p : from) {
            double d = std::numeric_limits<double>::infinity();
            for (size_t i = 0; i + 1 < to.size(); ++i) d = std::min(d, distanceToSegment(p, to[i], to[i + 1]));
            worst = std::max(worst, d);
        }
        return worst;
    };
    return std::max(oneSided(a, b), oneSided(b, a));
}

// Samples per patch for the shape change: the polylines' chords then err by about (length / 256)^2 x curvature
// / 8, far below a pixel on any patch that fits on a screen.
constexpr int kDeviationSamples = 256;

// Deleting bezier-spline joints a + 3 .. b - 3 merges patches a .. b into one: the best cubic with the run's ends
// and end directions (fitCubicToChain; drawing programs do the same), and how far it strays from the run.
struct MergedPatch {
    Point h1, h2;  // the new points[a + 1] and points[b - 1]
    double deviation;
};
MergedPatch mergedPatch(const Curve& c, size_t a, size_t b) {
    const std::span<const Point> run(c.points.data() + a, b - a + 1);
    const std::array<Point, 2> h = fitCubicToChain(run);
    MergedPatch m{flat(c, h[0]), flat(c, h[1]), 0.0};
    const std::array<Point, 4> patch{run.front(), m.h1, m.h2, run.back()};
    const size_t patches = (b - a) / 3;
    std::vector<Point> before, after;
    for (size_t k = 0; k < patches; ++k)
        for (int i = 0; i < kDeviationSamples; ++i) before.push_back(bezierEval(run.subspan(3 * k, 4), double(i) / kDeviationSamples));
    before.push_back(run.back());
    const double samples = static_cast<double>(kDeviationSamples * patches);
    for (size_t i = 0; i <= kDeviationSamples * patches; ++i) after.push_back(bezierEval(patch, double(i) / samples));
    m.deviation = polylineDeviation(before, after);
    return m;
}

// A new knot in hermite patch j at s: the neighbours' gradients frozen (explicit), the new knot's the best split
// gradient. As a splice of knots j, j + 1 by j, the new knot, j + 1 with their gradients; a closed curve's last
// patch (the new knot after the last, the first knot's gradient frozen) wraps round, and is the diff of the copy.
CurveSpliceResult hermiteSplitSplice(const Curve& c, double t) {
    const int n = static_cast<int>(c.points.size());
    const int patches = hermitePatchCount(n, c.closed);
    t = std::clamp(t, 0.0, static_cast<double>(patches));
    int j = std::min(static_cast<int>(std::floor(t)), patches - 1);
    const double s = t - j;
    if (s < kJointEpsilon || s > 1 - kJointEpsilon) return {std::nullopt, std::nullopt, "there is a knot here already", -1, std::nullopt};
    const size_t a = static_cast<size_t>(j), b = static_cast<size_t>((j + 1) % n);
    const Point Ta = curveTangentAt(c, a), Tb = curveTangentAt(c, b);
    const CubicCoeffs patch = hermitePatchCoeffs(c.points[a], Ta, c.points[b], Tb);
    const Point m = flat(c, patch.eval(s));
    const Point g = flat(c, bestSplitGradient(c.points[a], Ta, c.points[b], Tb, s));
    const Point fa = flat(c, Ta), fb = flat(c, Tb);
    auto tangentAt = [&](size_t i) { return i < c.tangents.size() ? c.tangents[i] : std::optional<Point>(); };
    CurveSpliceResult r{PointSplice{}, std::nullopt, "new knot; the other patches are unchanged", static_cast<int>(a + 1), std::nullopt};
    if (b == a + 1) {
        r.splice->points = {a, {c.points[a], c.points[b]}, {c.points[a], m, c.points[b]}};
        r.splice->tangents = {a, {tangentAt(a), tangentAt(b)}, {fa, g, fb}};
        r.splice->tangentsStoredBefore = !c.tangents.empty();
        r.splice->tangentsStoredAfter = true;
    } else {
        Curve copy = c;
        copy.points.push_back(m);
        if (copy.tangents.empty()) copy.tangents.assign(static_cast<size_t>(n), std::nullopt);
        copy.tangents[a] = fa;
        copy.tangents[b] = fb;
        copy.tangents.push_back(g);
        r.splice = spliceBetween(c, copy);
    }
    // How far the split patch moved: old patch j on [j, j + 1] against the new patches j, j + 1 on [j, j + 2],
    // evaluated as curveEval evaluates the new curve (its patches j, j + 1 and the knot after them).
    const CubicCoeffs left = hermitePatchCoeffs(c.points[a], fa, m, g), right = hermitePatchCoeffs(m, g, c.points[b], fb);
    std::vector<Point> before, after;
    for (int i = 0; i <= kDeviationSamples; ++i) before.push_back(curveEval(c, j + double(i) / kDeviationSamples));
    for (int i = 0; i <= 2 * kDeviationSamples; ++i) {
        const PatchAt at = unitPatchAt(j + double(i) / kDeviationSamples, static_cast<size_t>(patches + 1));
        const auto k = static_cast<int>(at.index);
        after.push_back(k == j ? left.eval(at.mu) : k == j + 1 ? right.eval(at.mu) : c.points[b]);
    }
    r.shapeChange = polylineDeviation(before, after);
    return r;
}

CurveEditResult insertIntoHermite(const Curve& c, double t) { return appliedToCopy(c, hermiteSplitSplice(c, t)); }

bool anyTangentBut(const std::vector<std::optional<Point>>& tangents, size_t skip) {
    // Outwards from the skipped entry: an explicit gradient is usually near an edit, and the search stops there.
    const size_t n = tangents.size();
    for (size_t d = 1; d <= n; ++d) {
        if (skip >= d && tangents[skip - d]) return true;
        if (skip + d < n && tangents[skip + d]) return true;
        if (skip < d && skip + d >= n) break;
    }
    return false;
}

}  // namespace

namespace {
template <class T>
void applyRun(std::vector<T>& v, const SpliceRun<T>& r, bool forward) {
    const std::vector<T>& from = forward ? r.removed : r.inserted;
    const std::vector<T>& to = forward ? r.inserted : r.removed;
    if (from.empty() && to.empty()) return;
    assert(r.at + from.size() <= v.size());
    const auto at = v.begin() + static_cast<std::ptrdiff_t>(r.at);
    const size_t common = std::min(from.size(), to.size());
    std::copy(to.begin(), to.begin() + static_cast<std::ptrdiff_t>(common), at);
    const auto rest = at + static_cast<std::ptrdiff_t>(common);
    if (to.size() > common) v.insert(rest, to.begin() + static_cast<std::ptrdiff_t>(common), to.end());
    else if (from.size() > common) v.erase(rest, at + static_cast<std::ptrdiff_t>(from.size()));
}

template <class T>
SpliceRun<T> diffRun(const std::vector<T>& x, const std::vector<T>& y) {
    size_t p = 0;
    while (p < x.size() && p < y.size() && x[p] == y[p]) ++p;
    size_t q = 0;
    while (q < x.size() - p && q < y.size() - p && x[x.size() - 1 - q] == y[y.size() - 1 - q]) ++q;
    const auto px = static_cast<std::ptrdiff_t>(p), qx = static_cast<std::ptrdiff_t>(q);
    return {p, std::vector<T>(x.begin() + px, x.end() - qx), std::vector<T>(y.begin() + px, y.end() - qx)};
}

std::vector<std::optional<Point>> perPointTangents(const Curve& c) {
    return c.tangents.empty() ? std::vector<std::optional<Point>>(c.points.size()) : c.tangents;
}
}  // namespace

void applySplice(Curve& c, const PointSplice& s, bool forward) {
    const size_t before = c.points.size();
    applyRun(c.points, s.points, forward);
    const bool storedFrom = forward ? s.tangentsStoredBefore : s.tangentsStoredAfter;
    const bool storedTo = forward ? s.tangentsStoredAfter : s.tangentsStoredBefore;
    if (storedFrom || storedTo) {
        if (!storedFrom) c.tangents.assign(before, std::nullopt);
        applyRun(c.tangents, s.tangents, forward);
        if (!storedTo) c.tangents.clear();
    }
    applyRun(c.weights, s.weights, forward);
    applyRun(c.knots, s.knots, forward);
    if (s.jointModesAllocated && forward) c.jointModes.assign((before - 1) / 3 + 1, JointMode::Corner);
    applyRun(c.jointModes, s.jointModes, forward);
    if (s.jointModesAllocated && !forward) c.jointModes.clear();
}

std::optional<PointSplice> spliceBetween(const Curve& a, const Curve& b) {
    if (a.name != b.name || a.kind != b.kind || a.dim != b.dim || a.closed != b.closed || a.hidden != b.hidden ||
        a.degree != b.degree || a.alpha != b.alpha || a.endTangents != b.endTangents)
        return std::nullopt;
    PointSplice s;
    s.points = diffRun(a.points, b.points);
    s.tangentsStoredBefore = !a.tangents.empty();
    s.tangentsStoredAfter = !b.tangents.empty();
    if (s.tangentsStoredBefore || s.tangentsStoredAfter) s.tangents = diffRun(perPointTangents(a), perPointTangents(b));
    s.weights = diffRun(a.weights, b.weights);
    s.knots = diffRun(a.knots, b.knots);
    s.jointModes = diffRun(a.jointModes, b.jointModes);
    return s;
}

namespace {
CurveSpliceResult asSplice(const Curve& c, CurveEditResult r) {
    CurveSpliceResult out{std::nullopt, std::nullopt, std::move(r.message), r.newIndex, r.shapeChange};
    if (!r.curve) return out;
    out.splice = spliceBetween(c, *r.curve);
    if (!out.splice) out.curve = std::move(r.curve);
    return out;
}
}  // namespace

CurveSpliceResult insertSpliceAt(const Curve& c, double t, std::optional<Point> clicked) {
    if (c.points.size() > kSpliceDirectMinPoints) {  // the two chains split a patch in place, in O(1)
        if (c.kind == CurveKind::BezierSpline) return splitChainSplice(c, t);
        if (c.kind == CurveKind::Hermite) return hermiteSplitSplice(c, t);
    }
    return asSplice(c, insertPointAt(c, t, clicked));
}

CurveSpliceResult deleteSplice(const Curve& c, std::span<const int> points, std::span<const int> handles) {
    const size_t n = c.points.size();
    // The two chains lose one knot (a hermite's) or one joint and its handles (a bezier-spline's) in place.
    const bool chain = c.kind == CurveKind::BezierSpline || c.kind == CurveKind::Hermite;
    if (chain && n > kSpliceDirectMinPoints && handles.empty() && points.size() == 1 && points[0] >= 0 &&
        static_cast<size_t>(points[0]) < n) {
        const size_t i = static_cast<size_t>(points[0]);
        PointSplice sp;
        if (c.kind == CurveKind::Hermite) {
            sp.points = {i, {c.points[i]}, {}};
            if (!c.tangents.empty()) {
                sp.tangents = {i, {c.tangents[i]}, {}};
                sp.tangentsStoredBefore = true;
                sp.tangentsStoredAfter = anyTangentBut(c.tangents, i);  // all default: the array goes, as deletePoints does
            }
        } else {
            if (i % 3 != 0)
                return {std::nullopt, std::nullopt,
                        "a bezier-spline handle cannot go alone: delete a joint to merge its two patches", -1, std::nullopt};
            std::optional<double> shapeChange;
            if (i > 0 && i < n - 1) {  // the two patches merge: their outer handles refitted (deletePoints)
                const MergedPatch m = mergedPatch(c, i - 3, i + 3);
                const auto from = c.points.begin() + static_cast<std::ptrdiff_t>(i - 2);
                sp.points = {i - 2, {from, from + 5}, {m.h1, m.h2}};
                shapeChange = m.deviation;
            } else {
                const size_t lo = i == n - 1 ? i - 2 : 0;
                sp.points = {lo, {c.points.begin() + static_cast<std::ptrdiff_t>(lo), c.points.begin() + static_cast<std::ptrdiff_t>(lo + 3)}, {}};
            }
            if (!c.jointModes.empty()) sp.jointModes = {i / 3, {c.jointModes[i / 3]}, {}};
            return {std::move(sp), std::nullopt, "1 point deleted", -1, shapeChange};
        }
        return {std::move(sp), std::nullopt, "1 point deleted", -1, std::nullopt};
    }
    return asSplice(c, deletePoints(c, points, handles));
}

Point bestSplitGradient(const Point& p0, const Point& t0, const Point& p1, const Point& t1, double s, int samples) {
    const CubicCoeffs patch = hermitePatchCoeffs(p0, t0, p1, t1);
    const Point m = patch.eval(s);
    // The new curve is linear in the unknown gradient g: left(v) = h00 p0 + h10 t0 + h01 m + h11 g on the
    // old [0, s], right(w) = h00 m + h10 g + h01 p1 + h11 t1 on the old [s, 1]. Least squares per component.
    Point num(0.0);
    double den = 0.0;
    for (int i = 0; i < samples; ++i) {
        const double v = (i + 0.5) / samples;
        const std::array<double, 4> h = hermiteBasis(v);  // h00, h10, h01, h11
        const Point restL = h[0] * p0 + h[1] * t0 + h[2] * m;
        num += h[3] * (patch.eval(s * v) - restL);
        den += h[3] * h[3];
        const Point restR = h[0] * m + h[2] * p1 + h[3] * t1;
        num += h[1] * (patch.eval(s + (1 - s) * v) - restR);
        den += h[1] * h[1];
    }
    return den > 0 ? num / den : patch.deriv(s);
}

CurveEditResult insertPointAt(const Curve& c, double t, std::optional<Point> clicked) {
    if (auto problem = curveProblem(c)) return refuse("the curve is invalid: " + *problem);
    switch (c.kind) {
        case CurveKind::Bezier: {
            if (c.points.size() == 4) {
                Curve spline = c;
                spline.kind = CurveKind::BezierSpline;
                CurveEditResult r = splitChainPatch(spline, t);
                if (r.curve)
                    r.message = "cubic bezier split at the click: now a bezier-spline of two patches, the same curve, its joint " +
                                std::string(jointModeName(jointModeAt(*r.curve, 1)));
                return r;
            }
            // The click is a place on screen (x, y): in 3D the curve's own point stands for it.
            return insertIntoPolygon(c, clicked && c.dim == 2 ? *clicked : curveEval(c, t));
        }
        case CurveKind::BezierSpline: return splitChainPatch(c, t);
        case CurveKind::Hermite: return insertIntoHermite(c, t);
        case CurveKind::Polynomial: {
            const int n = static_cast<int>(c.points.size()) - 1;
            t = std::clamp(t, 0.0, 1.0);
            const double k = t * n;
            const double nearest = std::round(k);
            if (std::abs(k - nearest) < kJointEpsilon * n) return refuse("there is a knot here already");
            const int at = static_cast<int>(std::floor(k)) + 1;
            Curve r = c;
            r.points.insert(r.points.begin() + at, flat(c, curveEval(c, t)));
            return checked(std::move(r),
                           "new knot: the polynomial now has degree " + std::to_string(n + 1) +
                               " and passes through every knot, but its shape between them changes",
                           at);
        }
        case CurveKind::Quadratic:
        case CurveKind::Parabola:
            return refuse(std::string(kindName(c.kind)) + " has exactly 3 points: switch its kind to add one");
        case CurveKind::BSpline: {
            if (c.closed)
                return refuse("a closed bspline has uniform knots: open it to insert a knot (the same curve)");
            const Domain d = curveDomain(c);
            t = std::clamp(t, d.t0, d.t1);
            auto r = bsplineInsertKnot(c, t);
            if (!r) return refuse("a knot at t = " + std::to_string(t) + " is already there " +
                                  std::to_string(c.degree) + " times");
            return checked(std::move(*r), "knot inserted at t = " + std::to_string(t) +
                                              " (Boehm): the same curve, one more control point",
                           static_cast<int>(bsplineSpan(c, t)));
        }
        case CurveKind::NaturalCubic:
        case CurveKind::CatmullRom: {
            // Knot j is at t = j: the new knot goes between floor(t) and the next, where the click is.
            const Domain d = curveDomain(c);
            t = std::clamp(t, d.t0, d.t1);
            const double nearest = std::round(t);
            if (std::abs(t - nearest) < kJointEpsilon * std::max(1.0, d.t1)) return refuse("there is a knot here already");
            const int at = static_cast<int>(std::floor(t)) + 1;
            Curve r = c;
            r.points.insert(r.points.begin() + at, flat(c, curveEval(c, t)));
            return checked(std::move(r),
                           kindFacts(c.kind).localControl
                               ? "new knot at the click: the curve still passes through every knot; the four segments "
                                 "around it change"
                               : "new knot at the click: the spline still passes through every knot; its shape "
                                 "changes most near the new knot and less farther away",
                           at);
        }
    }
    return refuse("cannot insert here");
}

CurveEditResult raiseDegree(const Curve& c) {
    if (c.kind != CurveKind::Bezier) return refuse("only a bezier's degree can be raised");  // one piece of any degree
    if (auto problem = curveProblem(c)) return refuse("the curve is invalid: " + *problem);
    Curve r = c;
    r.points = bezierElevate(c.points);
    for (Point& p : r.points) p = flat(c, p);
    return checked(std::move(r),
                   "degree raised to " + std::to_string(r.points.size() - 1) + ": the same curve, one more control point", -1);
}

CurveEditResult appendPoint(const Curve& c, const Point& point) {
    if (auto problem = curveProblem(c)) return refuse("the curve is invalid: " + *problem);
    const Point p = flat(c, point);
    Curve r = c;
    switch (c.kind) {
        case CurveKind::Bezier:
        case CurveKind::Polynomial: r.points.push_back(p); break;
        case CurveKind::Hermite:
            r.points.push_back(p);
            if (!r.tangents.empty()) r.tangents.push_back(std::nullopt);
            break;
        case CurveKind::BezierSpline: {
            const Point last = c.points.back(), prev = c.points[c.points.size() - 2];
            const double reach = glm::length(p - last) / 3;
            const Point out = last - prev;
            const double outLength = glm::length(out);
            // The new patch leaves the joint along the previous patch's end direction (a smooth joint).
            // Otherwise (and at its far end) the handles of the straight chord: a third of it from each end.
            const Point c1 = outLength > 0 ? last + out * (reach / outLength) : hermiteHandle(last, p - last);
            const Point c2 = hermiteHandle(p, last - p);
            r.points.insert(r.points.end(), {flat(c, c1), flat(c, c2), p});
            if (!r.jointModes.empty()) r.jointModes.push_back(JointMode::Corner);
            break;
        }
        case CurveKind::Quadratic:
        case CurveKind::Parabola:
            return refuse(std::string(kindName(c.kind)) + " has exactly 3 points: switch its kind to add one");
        case CurveKind::BSpline:
            if (!c.knots.empty())
                return refuse("this bspline has its own knot vector: double-click the curve to insert a knot");
            r.points.push_back(p);
            if (!r.weights.empty()) r.weights.push_back(1.0);
            break;
        case CurveKind::NaturalCubic:
        case CurveKind::CatmullRom: r.points.push_back(p); break;
    }
    return checked(std::move(r), "point appended", static_cast<int>(r.points.size()) - 1);
}

CurveEditResult deletePoints(const Curve& c, std::span<const int> points, std::span<const int> handles) {
    const int n = static_cast<int>(c.points.size());
    std::set<int> remove;
    for (int i : points) {
        if (i < 0 || i >= n) continue;
        if (c.kind == CurveKind::BezierSpline) {
            if (i % 3 != 0)
                return refuse("a bezier-spline handle cannot go alone: delete a joint to merge its two patches");
            const int lo = i == n - 1 ? i - 2 : (i == 0 ? 0 : i - 1);
            for (int k = lo; k < lo + 3; ++k) remove.insert(k);
        } else {
            remove.insert(i);
        }
    }
    Curve r = c;
    // A run of deleted inner joints merges its patches into one, whose outer handles are refitted to them (before
    // the erasures: their indices stay). Not where the run reaches a deleted end joint (nothing to merge into).
    std::optional<double> shapeChange;
    if (c.kind == CurveKind::BezierSpline) {
        const std::set<int> asked(points.begin(), points.end());
        auto inner = [&](int j) { return j > 0 && j < n - 1 && asked.count(j) > 0; };
        for (int j : asked) {
            if (j % 3 != 0 || !inner(j) || inner(j - 3)) continue;  // a run starts here
            int e = j;
            while (inner(e + 3)) e += 3;
            const int a = j - 3, b = e + 3;
            if (asked.count(a) || asked.count(b)) continue;
            const MergedPatch m = mergedPatch(c, static_cast<size_t>(a), static_cast<size_t>(b));
            r.points[static_cast<size_t>(a + 1)] = m.h1;
            r.points[static_cast<size_t>(b - 1)] = m.h2;
            shapeChange = std::max(shapeChange.value_or(0.0), m.deviation);
        }
    }
    std::vector<std::optional<Point>> tangents = c.tangents;
    for (int i : handles)
        if (i >= 0 && static_cast<size_t>(i) < tangents.size()) tangents[static_cast<size_t>(i)] = std::nullopt;
    if (!c.knots.empty() && !remove.empty())  // only a bspline has knots
        return refuse("this bspline has its own knot vector: change its kind or its knots to remove a control point");
    for (auto it = remove.rbegin(); it != remove.rend(); ++it) {
        r.points.erase(r.points.begin() + *it);
        if (!tangents.empty()) tangents.erase(tangents.begin() + *it);
        if (static_cast<size_t>(*it) < r.weights.size()) r.weights.erase(r.weights.begin() + *it);
        // A bezier-spline loses one joint (index multiple of 3) with its two handles: its mode goes too.
        if (!r.jointModes.empty() && *it % 3 == 0) r.jointModes.erase(r.jointModes.begin() + *it / 3);
    }
    if (std::all_of(tangents.begin(), tangents.end(), [](const auto& t) { return !t; })) tangents.clear();
    r.tangents = std::move(tangents);
    if (const PointCount& count = kindFacts(c.kind).count; count.max == count.min && !remove.empty())
        return refuse(std::string(kindName(c.kind)) + " keeps exactly " + std::to_string(count.min) + " points");
    if (auto problem = curveProblem(r)) return refuse("refused: " + *problem);
    const size_t removed = remove.size();
    std::string what = removed == 1 ? "1 point deleted" : std::to_string(removed) + " points deleted";
    if (removed == 0) what = "gradient reset to the default";
    return CurveEditResult{std::move(r), what, -1, shapeChange};
}

Point pointPosition(const Curve& c, const PointRef& ref) {
    const Point& knot = c.points[static_cast<size_t>(ref.index)];
    if (!ref.handle) return knot;
    return knotHandle(c, static_cast<size_t>(ref.index));  // O(1): a drag in 10^6 knots starts at once
}

void setPointPosition(Curve& c, const PointRef& ref, const Point& position) {
    const Point p = flat(c, position);
    const size_t i = static_cast<size_t>(ref.index);
    if (!ref.handle) {
        c.points[i] = p;
        return;
    }
    if (c.tangents.empty()) c.tangents.assign(c.points.size(), std::nullopt);
    c.tangents[i] = gradientFromHandle(c.points[i], p);
}

double weightOf(const Curve& c, size_t index) { return index < c.weights.size() ? c.weights[index] : 1.0; }

}  // namespace splinelab
