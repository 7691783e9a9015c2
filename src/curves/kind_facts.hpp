// One row of facts per curve kind (the way kurbo's traits give each curve type its facts): what code outside
// src/curves asks instead of switching on the kind. A new kind is its file here, its row in kind_facts.cpp and its
// keys in src/io (docs/adding-a-kind.md).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "curves/curve.hpp"

namespace splinelab {

enum class CurveGroup : unsigned char { Interpolating, Approximating };

// What the construction layer shows at mu: de Casteljau's levels of the patch holding mu, de Boor's at t, or nothing.
enum class Construction : unsigned char { None, DeCasteljau, DeBoor };

// How many points a curve of the kind has: n = min + step k (k >= 0), and at most max.
struct PointCount {
    size_t min = 2;
    size_t step = 1;
    size_t max = 0;              // 0: no upper bound in the count rule (the curve layer's limits are apart)
    std::string_view rule;       // the loader's words, e.g. "a bezier-spline needs 3k+1 points (4, 7, 10, ...)";
                                 // the loader prints it with ", got N" after the curve's place
    bool allows(size_t n) const { return n >= min && (n - min) % step == 0 && (max == 0 || n <= max); }
};

// A document key that only curves of one kind have ("degree"), and what the refusal calls it ("a degree").
struct KindKey {
    std::string_view key;
    std::string_view what;
};

// Where a new curve's starting point lies, in units of the size it is given about the place it is added.
struct StartPoint {
    double x = 0, y = 0;
};

struct KindFacts {
    CurveKind kind;
    std::string_view name;                 // the document's "kind": "bezier", "bezier-spline", ...
    CurveGroup group;                       // interpolating: passes through its points
    int listRank;                          // the kind's place within its group in the kind combos
    CurveKind counterpart;                 // what the Convert controls offer first (in the other group)
    bool closable;                         // "closed": true is allowed
    PointCount count;
    std::span<const KindKey> keys;         // the document keys it owns beyond name, kind, points, closed, hidden
    double (*muToT)(const Curve& c, double mu);       // the construction parameter mu in [0, 1] to the curve's t
    Construction construction;
    bool (*onCurve)(const Curve& c, size_t index);    // point index lies on the curve (a knot, a Bezier end)
    bool localControl;                     // moving one point moves a few patches only (and each patch is made
                                           // from a few points: hasLocalPatches)
    std::string_view piece, pieces;        // what the influence readout calls its patches: "span", "spans"
    std::optional<CurveIssue> (*ownRules)(const Curve& c);  // the kind's own file's rules (counts included), or
                                                           // nullptr: curveProblem checks `count` itself
    std::span<const StartPoint> start;     // the points of a new curve of the kind ("Add curve")
};

// Every kind's row, in the order of the enum: row i is the kind whose value is i.
std::span<const KindFacts> allKindFacts();
const KindFacts& kindFacts(CurveKind k);

// The curve's t at the construction parameter mu (its kind's muToT).
inline double curveParameterAtMu(const Curve& c, double mu) { return kindFacts(c.kind).muToT(c, mu); }
// Whether points[index] lies on the curve (its kind's onCurve); drawn as a disc, the others as hollow squares.
inline bool isOnCurvePoint(const Curve& c, size_t index) { return kindFacts(c.kind).onCurve(c, index); }

// The kind that owns a document key ("degree" -> bspline), or nullopt when every kind may have it.
std::optional<CurveKind> keyOwner(std::string_view key);
// The refusal of key on another kind: "only bspline curves have a degree".
std::string keyRefusal(std::string_view key);
// Whether curves of kind k have the key's field (keyOwner(key) == k).
bool ownsKey(CurveKind k, std::string_view key);
// The fields that come with a key: gradient handles at the knots ("tangents"), a handle mode per joint ("joints"),
// a weight per control point ("weights").
bool hasGradientHandles(CurveKind k);
bool hasJointModes(CurveKind k);
bool hasWeights(CurveKind k);
bool hasKnotVector(CurveKind k);  // "knots": its patches are the spans of a knot vector
// The closable kinds as a sentence's list: "hermite, bspline, natural-cubic and catmull-rom".
std::string closableKindList();

// mu -> t along the curve's domain, mu clamped to [0, 1] (NaN to 0) and 1 mapped to the end exactly. For a
// bezier-spline this is also the construction's patch rule (CurvePatches::atConstructionMu: of k patches the one
// holding mu k), to the bit: j + (mu k - j) = mu k.
double domainMuToT(const Curve& c, double mu);

}  // namespace splinelab
