// The table of every kind's facts (kind_facts.hpp): one row per kind, in the order of the enum.
#include "curves/kind_facts.hpp"

#include <algorithm>
#include <cmath>

#include "curves/bspline.hpp"
#include "curves/catmull_rom.hpp"
#include "curves/natural_cubic.hpp"

namespace splinelab {

double domainMuToT(const Curve& c, double mu) {
    mu = std::clamp(std::isnan(mu) ? 0.0 : mu, 0.0, 1.0);
    const Domain d = curveDomain(c);
    return mu == 1.0 ? d.t1 : d.t0 + mu * (d.t1 - d.t0);
}

namespace {

// Which points lie on the curve.
bool everyPoint(const Curve&, size_t) { return true; }  // the interpolating kinds: knots
bool bezierEnds(const Curve& c, size_t index) { return index == 0 || index + 1 == c.points.size(); }
bool chainJoints(const Curve&, size_t index) { return index % 3 == 0; }
// Only a clamped end: the start is P0 when u_1 = ... = u_p, the end P(m-1) when u_m = ... = u_(m+p-1).
bool bsplineClampedEnds(const Curve& c, size_t index) {
    const size_t m = c.points.size();
    if (c.closed || (index != 0 && index + 1 != m)) return false;
    if (c.knots.empty()) return true;  // the clamped default
    const size_t p = static_cast<size_t>(std::max(c.degree, 1));
    if (c.knots.size() != m + p + 1) return false;
    return index == 0 ? c.knots[1] == c.knots[p] : c.knots[m] == c.knots[m + p - 1];
}

constexpr KindKey kBezierSplineKeys[] = {{"joints", "joint modes"}};
constexpr KindKey kHermiteKeys[] = {{"tangents", "tangents"}};
constexpr KindKey kBSplineKeys[] = {{"degree", "a degree"}, {"knots", "knots"}, {"weights", "weights"}};
constexpr KindKey kNaturalCubicKeys[] = {{"end_tangents", "end tangents"}};
constexpr KindKey kCatmullRomKeys[] = {{"alpha", "alpha"}};

// The examples span [-1, 1] x [-0.8, 1]; "Add curve" scales them to a fifth of the view.
constexpr StartPoint kBezierStart[] = {{-1, -0.5}, {-0.5, 1}, {0.5, 1}, {1, -0.5}};
constexpr StartPoint kBezierSplineStart[] = {{-1, 0}, {-0.8, 0.8}, {-0.3, 0.8}, {0, 0}, {0.3, -0.8}, {0.8, -0.8}, {1, 0}};
constexpr StartPoint kHermiteStart[] = {{-1, -0.3}, {0, 0.6}, {1, -0.3}};
constexpr StartPoint kThreeKnotsStart[] = {{-1, -0.5}, {0, 0.5}, {1, -0.5}};
constexpr StartPoint kPolynomialStart[] = {{-1, 0}, {-0.33, 0.7}, {0.33, -0.7}, {1, 0}};
// Degree 3 on the default clamped knots: five control points, two segments.
constexpr StartPoint kBSplineStart[] = {{-1, -0.5}, {-0.5, 1}, {0, -0.3}, {0.5, 1}, {1, -0.5}};
constexpr StartPoint kFourKnotsStart[] = {{-1, -0.3}, {-0.33, 0.6}, {0.33, -0.4}, {1, 0.3}};

using K = CurveKind;
using G = CurveGroup;

// Each row names its fields, so that a new kind's row reads as a checklist (kind_facts.hpp says what each means).
const KindFacts kFacts[] = {
    {.kind = K::Bezier, .name = "bezier", .group = G::Approximating, .listRank = 0, .counterpart = K::Polynomial,
     .closable = false, .count = {2, 1, 0, "a bezier needs at least 2 control points"}, .keys = {},
     .muToT = domainMuToT, .construction = Construction::DeCasteljau, .onCurve = bezierEnds, .localControl = false,
     .piece = "patch", .pieces = "patches", .ownRules = nullptr, .start = kBezierStart},
    {.kind = K::BezierSpline, .name = "bezier-spline", .group = G::Approximating, .listRank = 1, .counterpart = K::Hermite,
     .closable = false, .count = {4, 3, 0, "a bezier-spline needs 3k+1 points (4, 7, 10, ...)"}, .keys = kBezierSplineKeys,
     .muToT = domainMuToT, .construction = Construction::DeCasteljau, .onCurve = chainJoints, .localControl = true,
     .piece = "patch", .pieces = "patches", .ownRules = nullptr, .start = kBezierSplineStart},
    {.kind = K::Hermite, .name = "hermite", .group = G::Interpolating, .listRank = 0, .counterpart = K::BezierSpline,
     .closable = true, .count = {2, 1, 0, "a hermite curve needs at least 2 knots"}, .keys = kHermiteKeys,
     .muToT = domainMuToT, .construction = Construction::None, .onCurve = everyPoint, .localControl = true,
     .piece = "patch", .pieces = "patches", .ownRules = nullptr, .start = kHermiteStart},
    {.kind = K::Quadratic, .name = "quadratic", .group = G::Interpolating, .listRank = 4, .counterpart = K::Bezier,
     .closable = false, .count = {3, 1, 3, "a quadratic needs exactly 3 points"}, .keys = {},
     .muToT = domainMuToT, .construction = Construction::None, .onCurve = everyPoint, .localControl = false,
     .piece = "piece", .pieces = "pieces", .ownRules = nullptr, .start = kThreeKnotsStart},
    {.kind = K::Parabola, .name = "parabola", .group = G::Interpolating, .listRank = 5, .counterpart = K::Bezier,
     .closable = false, .count = {3, 1, 3, "a parabola needs exactly 3 points"}, .keys = {},
     .muToT = domainMuToT, .construction = Construction::None, .onCurve = everyPoint, .localControl = false,
     .piece = "piece", .pieces = "pieces", .ownRules = nullptr, .start = kThreeKnotsStart},
    {.kind = K::Polynomial, .name = "polynomial", .group = G::Interpolating, .listRank = 3, .counterpart = K::Bezier,
     .closable = false, .count = {2, 1, 0, "a polynomial needs at least 2 knots"}, .keys = {},
     .muToT = domainMuToT, .construction = Construction::None, .onCurve = everyPoint, .localControl = false,
     .piece = "piece", .pieces = "pieces", .ownRules = nullptr, .start = kPolynomialStart},
    // The C2 cubic families are each other's counterparts.
    {.kind = K::BSpline, .name = "bspline", .group = G::Approximating, .listRank = 2, .counterpart = K::NaturalCubic,
     .closable = true, .count = {2, 1, 0, "a bspline needs at least 2 control points (degree + 1)"}, .keys = kBSplineKeys,
     .muToT = domainMuToT, .construction = Construction::DeBoor, .onCurve = bsplineClampedEnds, .localControl = true,
     .piece = "span", .pieces = "spans", .ownRules = bsplineIssue, .start = kBSplineStart},
    {.kind = K::NaturalCubic, .name = "natural-cubic", .group = G::Interpolating, .listRank = 1, .counterpart = K::BSpline,
     .closable = true, .count = {2, 1, 0, "a natural-cubic needs at least 2 knots"}, .keys = kNaturalCubicKeys,
     .muToT = domainMuToT, .construction = Construction::None, .onCurve = everyPoint, .localControl = false,
     .piece = "piece", .pieces = "pieces", .ownRules = naturalCubicIssue, .start = kFourKnotsStart},
    // Its counterpart exactly, as a hermite to its spline.
    {.kind = K::CatmullRom, .name = "catmull-rom", .group = G::Interpolating, .listRank = 2, .counterpart = K::BezierSpline,
     .closable = true, .count = {2, 1, 0, "a catmull-rom needs at least 2 knots"}, .keys = kCatmullRomKeys,
     .muToT = domainMuToT, .construction = Construction::None, .onCurve = everyPoint, .localControl = true,
     .piece = "segment", .pieces = "segments", .ownRules = catmullRomIssue, .start = kFourKnotsStart},
};

constexpr size_t kKindCount = static_cast<size_t>(kLastKind) + 1;
static_assert(std::size(kFacts) == kKindCount, "every kind has its row in kFacts, in the order of the enum");

}  // namespace

std::span<const KindFacts> allKindFacts() { return kFacts; }

const KindFacts& kindFacts(CurveKind k) {
    const auto i = static_cast<size_t>(k);
    return kFacts[i < kKindCount ? i : 0];
}

std::optional<CurveKind> keyOwner(std::string_view key) {
    for (const KindFacts& f : kFacts)
        for (const KindKey& k : f.keys)
            if (k.key == key) return f.kind;
    return std::nullopt;
}

std::string keyRefusal(std::string_view key) {
    for (const KindFacts& f : kFacts)
        for (const KindKey& k : f.keys)
            if (k.key == key) return "only " + std::string(f.name) + " curves have " + std::string(k.what);
    return {};
}

bool ownsKey(CurveKind k, std::string_view key) { return keyOwner(key) == k; }
bool hasGradientHandles(CurveKind k) { return ownsKey(k, "tangents"); }
bool hasJointModes(CurveKind k) { return ownsKey(k, "joints"); }
bool hasWeights(CurveKind k) { return ownsKey(k, "weights"); }
bool hasKnotVector(CurveKind k) { return ownsKey(k, "knots"); }

std::string closableKindList() {
    std::vector<std::string_view> names;
    for (const KindFacts& f : kFacts)
        if (f.closable) names.push_back(f.name);
    std::string s;
    for (size_t i = 0; i < names.size(); ++i) {
        if (i > 0) s += i + 1 == names.size() ? " and " : ", ";
        s += names[i];
    }
    return s;
}

}  // namespace splinelab
