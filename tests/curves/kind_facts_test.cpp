// The table of kind facts against the enum and against checks made here from the curves themselves: every kind has
// exactly one row, and each row's claims (closes, counts, on-curve points, mu -> t, local control) hold.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "curves/kind_facts.hpp"
#include "curves/patches.hpp"
#include "test_support.hpp"

namespace splinelab {
namespace {

// Every value of the enum from the first to kLastKind, counted here rather than taken from kAllKinds.
std::vector<CurveKind> enumValues() {
    std::vector<CurveKind> out;
    for (int i = 0; i <= static_cast<int>(kLastKind); ++i) out.push_back(static_cast<CurveKind>(i));
    return out;
}

Curve startCurve(const KindFacts& f) {
    Curve c;
    c.kind = f.kind;
    for (const StartPoint& p : f.start) c.points.push_back(Point(p.x, p.y, 0));
    return c;
}

// The distance from p to the curve: the best of many samples, then Gauss-Newton on (C - p) . C' = 0, which
// converges quadratically where p lies on the curve (the nearest of all the points tried).
double distanceToCurve(const Curve& c, const Point& p) {
    const Domain d = curveDomain(c);
    double best = d.t0, bestDist = INFINITY;
    for (int i = 0; i <= 4000; ++i) {
        const double t = d.t0 + (d.t1 - d.t0) * i / 4000.0;
        if (const double e = test::dist(curveEval(c, t), p); e < bestDist) best = t, bestDist = e;
    }
    double t = best;
    for (int k = 0; k < 60; ++k) {
        const Point r = curveEval(c, t) - p, v = curveDeriv(c, t);
        const double vv = v.x * v.x + v.y * v.y + v.z * v.z;
        if (!(vv > 0)) break;
        t = std::clamp(t - (r.x * v.x + r.y * v.y + r.z * v.z) / vv, d.t0, d.t1);
        bestDist = std::min(bestDist, test::dist(curveEval(c, t), p));
    }
    return bestDist;
}

// n points on a wave with distinct x, n the smallest count of the kind's rule that is at least want.
Curve longCurve(const KindFacts& f, size_t want) {
    size_t n = f.count.min;
    while (n < want && (f.count.max == 0 || n + f.count.step <= f.count.max)) n += f.count.step;
    Curve c;
    c.kind = f.kind;
    for (size_t i = 0; i < n; ++i) c.points.push_back(Point(static_cast<double>(i), std::sin(1.3 * i), 0));
    return c;
}

TEST(KindFacts, EveryKindHasExactlyOneRowInTheOrderOfTheEnum) {
    const auto rows = allKindFacts();
    for (CurveKind k : enumValues()) {
        const auto n = std::count_if(rows.begin(), rows.end(), [&](const KindFacts& f) { return f.kind == k; });
        EXPECT_EQ(n, 1) << "kind " << static_cast<int>(k);
        EXPECT_EQ(kindFacts(k).kind, k) << "kind " << static_cast<int>(k);
    }
    EXPECT_EQ(rows.size(), enumValues().size());
    EXPECT_EQ(std::vector<CurveKind>(kAllKinds.begin(), kAllKinds.end()), enumValues());
}

TEST(KindFacts, NamesAreDistinctAndReadBack) {
    std::set<std::string_view> names;
    for (const KindFacts& f : allKindFacts()) {
        EXPECT_TRUE(names.insert(f.name).second) << f.name;
        EXPECT_EQ(kindFromName(f.name), f.kind);
        EXPECT_EQ(kindName(f.kind), f.name);
        EXPECT_NE(f.count.rule.find(f.name), std::string_view::npos) << f.count.rule;  // the message names its kind
    }
    EXPECT_FALSE(kindFromName("bezier "));
}

TEST(KindFacts, GroupsListEachKindAtItsOwnRank) {
    for (CurveGroup g : {CurveGroup::Interpolating, CurveGroup::Approximating}) {
        std::vector<int> ranks;
        for (const KindFacts& f : allKindFacts())
            if (f.group == g) ranks.push_back(f.listRank);
        std::sort(ranks.begin(), ranks.end());
        for (size_t i = 0; i < ranks.size(); ++i) EXPECT_EQ(ranks[i], static_cast<int>(i));
    }
    for (const KindFacts& f : allKindFacts())
        EXPECT_NE(kindFacts(f.counterpart).group, f.group) << f.name << "'s counterpart is in its own group";
}

TEST(KindFacts, EachKeyHasOneOwner) {
    std::set<std::string_view> keys;
    for (const KindFacts& f : allKindFacts())
        for (const KindKey& k : f.keys) {
            EXPECT_TRUE(keys.insert(k.key).second) << k.key;
            EXPECT_EQ(keyOwner(k.key), f.kind);
            EXPECT_EQ(keyRefusal(k.key), "only " + std::string(f.name) + " curves have " + std::string(k.what));
        }
    for (const char* shared : {"name", "kind", "points", "closed", "hidden"}) EXPECT_FALSE(keyOwner(shared)) << shared;
}

TEST(KindFacts, StartPointsSatisfyTheCountRuleAndMakeAValidCurve) {
    for (const KindFacts& f : allKindFacts()) {
        const Curve c = startCurve(f);
        EXPECT_TRUE(f.count.allows(c.points.size())) << f.name;
        EXPECT_FALSE(f.count.allows(f.count.min - 1)) << f.name;
        EXPECT_EQ(curveProblem(c), std::nullopt) << f.name;
    }
}

TEST(KindFacts, ACountBelowTheRuleIsRefused) {
    for (const KindFacts& f : allKindFacts()) {
        Curve c = startCurve(f);
        c.points.resize(f.count.min - 1);
        EXPECT_TRUE(curveProblem(c)) << f.name;
    }
}

TEST(KindFacts, AClosableKindClosesAndNoOtherDoes) {
    for (const KindFacts& f : allKindFacts()) {
        Curve c = startCurve(f);
        c.closed = true;
        if (!f.closable) {
            EXPECT_TRUE(curveProblem(c)) << f.name;
            continue;
        }
        ASSERT_EQ(curveProblem(c), std::nullopt) << f.name;
        const Domain d = curveDomain(c);
        EXPECT_LT(test::dist(curveEval(c, d.t0), curveEval(c, d.t1)), 1e-12) << f.name;
        // and it is not the open curve: that one ends elsewhere
        const Curve open = startCurve(f);
        EXPECT_GT(test::dist(curveEval(open, curveDomain(open).t0), curveEval(open, curveDomain(open).t1)), 0.1) << f.name;
    }
    EXPECT_EQ(closableKindList(), "hermite, bspline, natural-cubic and catmull-rom");
}

TEST(KindFacts, OnCurvePointsLieOnTheCurveAndTheOthersDoNot) {
    for (const KindFacts& f : allKindFacts()) {
        const Curve c = startCurve(f);
        bool everyOn = true;
        for (size_t i = 0; i < c.points.size(); ++i) {
            const double e = distanceToCurve(c, c.points[i]);
            if (f.onCurve(c, i)) EXPECT_LT(e, 1e-12) << f.name << " point " << i;
            else EXPECT_GT(e, 1e-3) << f.name << " point " << i;
            everyOn = everyOn && f.onCurve(c, i);
        }
        // Interpolating: the curve passes through its points; approximating: some are only controls.
        EXPECT_EQ(everyOn, f.group == CurveGroup::Interpolating) << f.name;
        EXPECT_EQ(isInterpolating(f.kind), f.group == CurveGroup::Interpolating) << f.name;
    }
}

TEST(KindFacts, MuRunsOverTheWholeDomain) {
    for (const KindFacts& f : allKindFacts()) {
        const Curve c = startCurve(f);
        const Domain d = curveDomain(c);
        EXPECT_EQ(f.muToT(c, 0.0), d.t0) << f.name;
        EXPECT_EQ(f.muToT(c, 1.0), d.t1) << f.name;
        EXPECT_EQ(f.muToT(c, -1.0), d.t0) << f.name;
        EXPECT_EQ(f.muToT(c, NAN), d.t0) << f.name;
        double last = d.t0;
        for (double mu = 0.125; mu <= 1.0; mu += 0.125) {
            const double t = f.muToT(c, mu);
            EXPECT_GT(t, last) << f.name << " mu " << mu;
            last = t;
        }
    }
}

TEST(KindFacts, LocalControlMeansAFarPointLeavesTheStartAlone) {
    for (const KindFacts& f : allKindFacts()) {
        const Curve c = longCurve(f, 19);
        ASSERT_EQ(curveProblem(c), std::nullopt) << f.name;
        if (c.points.size() < 19) {  // a fixed count: no point is far from the start
            EXPECT_FALSE(f.localControl) << f.name;
            continue;
        }
        Curve moved = c;
        moved.points[c.points.size() / 2 + 1].y += 1;  // index 10 of 19: far from the first patch of every kind
        const Domain d = curveDomain(c);
        double change = 0;
        for (double s : {0.0, 0.01, 0.02, 0.05}) {
            const double t = d.t0 + s * (d.t1 - d.t0);
            change = std::max(change, test::dist(curveEval(c, t), curveEval(moved, t)));
        }
        if (f.localControl) EXPECT_EQ(change, 0.0) << f.name;
        else EXPECT_GT(change, 1e-9) << f.name;
        EXPECT_EQ(hasLocalPatches(c), f.localControl) << f.name;
    }
}

// Render draws on-curve points as discs: cases of the rule beyond the start curves.
TEST(KindFacts, ABSplineTouchesOnlyItsClampedEnds) {
    // A clamped B-spline interpolates its end control points (the basis N_0,p(t0) = 1 there); inner control
    // points are off the curve, and a periodic (closed) one touches none of them.
    Curve b = test::makeCurve(CurveKind::BSpline, {{0, 0, 0}, {1, 2, 0}, {3, 2, 0}, {4, 0, 0}, {6, 1, 0}});
    EXPECT_TRUE(isOnCurvePoint(b, 0));
    for (size_t i = 1; i < 4; ++i) EXPECT_FALSE(isOnCurvePoint(b, i)) << i;
    EXPECT_TRUE(isOnCurvePoint(b, 4));
    b.knots = {0, 0, 0, 0.5, 1, 2, 3, 3, 3};  // start knot only three-fold: the curve does not start at P0
    ASSERT_EQ(curveProblem(b), std::nullopt);
    EXPECT_FALSE(isOnCurvePoint(b, 0));
    EXPECT_GT(distanceToCurve(b, b.points[0]), 1e-3);
    b.knots.clear();
    b.closed = true;
    for (size_t i = 0; i < 5; ++i) {
        EXPECT_FALSE(isOnCurvePoint(b, i)) << i;
        EXPECT_GT(distanceToCurve(b, b.points[i]), 1e-3) << i;
    }
}

TEST(KindFacts, DeBoorsMuSpansABSplinesOwnKnots) {
    Curve c = test::makeCurve(CurveKind::BSpline, {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 1, 0}});
    c.degree = 2;
    c.knots = {-1, -1, -1, 0.5, 3, 3, 3};
    EXPECT_EQ(curveParameterAtMu(c, 0), -1);
    EXPECT_EQ(curveParameterAtMu(c, 1), 3);
    EXPECT_DOUBLE_EQ(curveParameterAtMu(c, 0.25), 0);
}

}  // namespace
}  // namespace splinelab
