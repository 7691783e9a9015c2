// The kind controls' choices: the groups, the counterpart of a kind, and the two conversions asked of src/curves.
#include "editor/edits/kind_choice.hpp"

#include <algorithm>
#include <vector>

#include "curves/kind_facts.hpp"

namespace splinelab {

namespace {

// The kinds of one group in the order of their list ranks.
std::vector<CurveKind> kindsOf(CurveGroup group) {
    std::vector<const KindFacts*> rows;
    for (const KindFacts& f : allKindFacts())
        if (f.group == group) rows.push_back(&f);
    std::sort(rows.begin(), rows.end(), [](const KindFacts* a, const KindFacts* b) { return a->listRank < b->listRank; });
    std::vector<CurveKind> kinds;
    for (const KindFacts* f : rows) kinds.push_back(f->kind);
    return kinds;
}

}  // namespace

std::span<const KindGroup> kindGroups() {
    static const std::vector<CurveKind> interpolating = kindsOf(CurveGroup::Interpolating);
    static const std::vector<CurveKind> approximating = kindsOf(CurveGroup::Approximating);
    static const KindGroup groups[] = {{"interpolating", interpolating}, {"approximating", approximating}};
    return groups;
}

CurveKind counterpartKind(CurveKind k) { return kindFacts(k).counterpart; }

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
