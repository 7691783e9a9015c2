// Insertion, appending and deletion on one curve: what stays exactly the same, what is refused.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "editor/model/curve_edits.hpp"
#include "curves/bezier.hpp"
#include "curves/hermite.hpp"
#include "curves/joint_modes.hpp"
#include "editor_test_support.hpp"

namespace splinelab {
namespace {

using test::makeCurve;

double dist(const Point& a, const Point& b) { return glm::length(a - b); }

Curve sampleSpline() {
    return makeCurve(CurveKind::BezierSpline, {Point(0, 0, 0), Point(1, 2, 0), Point(3, 2, 0), Point(4, 0, 0),
                                               Point(5, -2, 0), Point(7, -1, 0), Point(8, 1, 0)});
}

Curve sampleHermite() {
    return makeCurve(CurveKind::Hermite, {Point(0, 0, 0), Point(2, 3, 0), Point(5, 1, 0), Point(7, 4, 0)});
}

// ---- insertion -------------------------------------------------------------------------------------------

TEST(RaiseDegree, BezierIsTheSameCurveWithOneMorePoint) {
    const Curve c = makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(1, 3, 0), Point(4, 3, 0), Point(6, -1, 0), Point(8, 2, 0)});
    const CurveEditResult r = raiseDegree(c);
    ASSERT_TRUE(r.curve) << r.message;
    EXPECT_EQ(r.curve->points.size(), c.points.size() + 1);
    for (int i = 0; i <= 200; ++i) {
        const double t = i / 200.0;
        EXPECT_LT(dist(curveEval(*r.curve, t), curveEval(c, t)), 1e-9) << t;
    }
    EXPECT_FALSE(raiseDegree(sampleSpline()).curve);
}

TEST(InsertPoint, CubicBezierBecomesATwoPatchSplineOfTheSameShape) {
    const Curve c = makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(1, 3, 0), Point(4, 3, 0), Point(6, -1, 0)});
    const double t = 0.37;
    const CurveEditResult r = insertPointAt(c, t);
    ASSERT_TRUE(r.curve) << r.message;
    EXPECT_EQ(r.curve->kind, CurveKind::BezierSpline);
    ASSERT_EQ(r.curve->points.size(), 7u);
    EXPECT_EQ(r.newIndex, 3);
    EXPECT_LT(dist(r.curve->points[3], curveEval(c, t)), 1e-12);
    // De Casteljau's split: old mu in [0, t] is new patch 0 at mu / t, [t, 1] is patch 1 at (mu - t) / (1 - t).
    for (int i = 0; i <= 200; ++i) {
        const double mu = i / 200.0;
        const double v = mu <= t ? mu / t : 1 + (mu - t) / (1 - t);
        EXPECT_LT(dist(curveEval(*r.curve, v), curveEval(c, mu)), 1e-12) << mu;
    }
    EXPECT_EQ(r.curve->points.front(), c.points.front());
    EXPECT_EQ(r.curve->points.back(), c.points.back());
}

TEST(InsertPoint, OtherBeziersGetAPointOnTheNearestPolygonEdge) {
    // A quartic: control polygon (0,0) (2,4) (6,4) (8,0) (10,2); a click near the edge P1P2 at x = 3.
    const Curve c = makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(2, 4, 0), Point(6, 4, 0), Point(8, 0, 0), Point(10, 2, 0)});
    const CurveEditResult r = insertPointAt(c, 0.3, Point(3, 3.2, 0));
    ASSERT_TRUE(r.curve) << r.message;
    EXPECT_EQ(r.curve->kind, CurveKind::Bezier);
    ASSERT_EQ(r.curve->points.size(), 6u);
    EXPECT_EQ(r.newIndex, 2);
    EXPECT_EQ(r.curve->points[2], Point(3, 4, 0));  // the foot of the perpendicular on the horizontal edge
    EXPECT_NE(r.message.find("P1P2"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("curve changes"), std::string::npos) << r.message;
    // A straight bezier (2 points) stays the same segment: the new point is on it.
    const Curve line = makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(4, 0, 0)});
    const CurveEditResult l = insertPointAt(line, 0.5, Point(1, 1, 0));
    ASSERT_TRUE(l.curve);
    EXPECT_EQ(l.curve->points[1], Point(1, 0, 0));
}

TEST(InsertPoint, BezierSplineSplitsThePatchExactly) {
    const Curve c = sampleSpline();
    const double t = 1.3;  // patch 1 at local 0.3
    const CurveEditResult r = insertPointAt(c, t);
    ASSERT_TRUE(r.curve) << r.message;
    ASSERT_EQ(r.curve->points.size(), 10u);
    EXPECT_EQ(r.newIndex, 6);
    EXPECT_LT(dist(r.curve->points[6], curveEval(c, t)), 1e-12);
    // Old parameter -> new: patch 0 unchanged, patch 1 becomes patches 1 ([1, 1.3]) and 2 ([1.3, 2]).
    for (int i = 0; i <= 400; ++i) {
        const double u = 2.0 * i / 400;
        double v = u;
        if (u > 1 && u <= 1.3) v = 1 + (u - 1) / 0.3;
        else if (u > 1.3) v = 2 + (u - 1.3) / 0.7;
        EXPECT_LT(dist(curveEval(*r.curve, v), curveEval(c, u)), 1e-9) << u;
    }
    for (int k : {0, 3, 9}) EXPECT_EQ(r.curve->points[static_cast<size_t>(k)], c.points[static_cast<size_t>(k == 9 ? 6 : k)]);
}

TEST(InsertPoint, TheNewJointKeepsTheSplitsContinuityWhenEdited) {
    // Issue 24, item 6: the split's new joint has collinear handles (G1), of equal length at mu = 1/2 (C1 in t):
    // it becomes smooth, or symmetric at the middle, so that dragging one of its handles keeps the curve
    // unkinked (the other handle turns with it: collinear through the joint), where a corner would kink it.
    // The same for a long chain (the O(1) splice) and a cubic bezier becoming a bezier-spline.
    std::vector<Point> longChain{Point(0, 0, 0)};
    for (int j = 0; j < 30; ++j)
        longChain.insert(longChain.end(), {Point(3 * j + 1, 2, 0), Point(3 * j + 2, -1, 0), Point(3 * j + 3, 0, 0)});
    const std::vector<Curve> curves{sampleSpline(), makeCurve(CurveKind::BezierSpline, longChain),
                                    makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(1, 2, 0), Point(3, 2, 0), Point(4, 0, 0)})};
    for (const Curve& c : curves)
        for (const double mu : {0.5, 0.3}) {
            const double t = (c.kind == CurveKind::Bezier ? 0.0 : 1.0) + mu;
            CurveSpliceResult sp = insertSpliceAt(c, t);
            Curve r = c;
            ASSERT_TRUE(sp.splice || sp.curve) << sp.message;
            if (sp.splice) {
                applySplice(r, *sp.splice, true);
            } else {
                r = *sp.curve;
            }
            ASSERT_FALSE(curveProblem(r).has_value()) << *curveProblem(r);
            const size_t joint = (c.kind == CurveKind::Bezier ? 1 : 2);
            const JointMode want = mu == 0.5 ? JointMode::Symmetric : JointMode::Smooth;
            EXPECT_EQ(jointModeAt(r, joint), want) << c.points.size() << " points, mu " << mu;
            for (size_t k = 0; k < r.points.size() / 3 + 1; ++k) {
                if (k == joint) continue;
                EXPECT_EQ(jointModeAt(r, k), JointMode::Corner) << k;
            }
            EXPECT_NE(sp.message.find(std::string(jointModeName(want))), std::string::npos) << sp.message;
            // Drag the incoming handle off its line: the outgoing one follows onto the same line through the joint.
            const Point J = r.points[3 * joint];
            moveChainPoint(r, 3 * joint - 1, r.points[3 * joint - 1] + Point(0.2, 0.7, 0));
            const Point in = J - r.points[3 * joint - 1], out = r.points[3 * joint + 1] - J;
            EXPECT_NEAR(in.x * out.y - in.y * out.x, 0.0, 1e-12) << "the joint kinked";
            EXPECT_GT(glm::dot(in, out), 0.0);
        }
}

TEST(InsertPoint, BezierSplineRefusesAtAJoint) {
    const CurveEditResult r = insertPointAt(sampleSpline(), 1.0);
    EXPECT_FALSE(r.curve);
    EXPECT_FALSE(r.message.empty());
}

// The squared error of a split patch with gradient g at the new knot, sampled at (i + 0.5) / N in each half:
// written here from the Hermite basis, independently of the editor's code.
double splitError(const Curve& old, int patch, double s, const Point& g, int N = 64) {
    const std::vector<Point> T = curveTangents(old);
    const size_t a = static_cast<size_t>(patch), b = (a + 1) % old.points.size();
    auto H = [](const Point& p0, const Point& t0, const Point& p1, const Point& t1, double v) {
        return (2 * v * v * v - 3 * v * v + 1) * p0 + (v * v * v - 2 * v * v + v) * t0 + (-2 * v * v * v + 3 * v * v) * p1 +
               (v * v * v - v * v) * t1;
    };
    const Point m = H(old.points[a], T[a], old.points[b], T[b], s);
    double e = 0;
    for (int i = 0; i < N; ++i) {
        const double v = (i + 0.5) / N;
        const Point target1 = H(old.points[a], T[a], old.points[b], T[b], s * v);
        const Point target2 = H(old.points[a], T[a], old.points[b], T[b], s + (1 - s) * v);
        const Point d1 = H(old.points[a], T[a], m, g, v) - target1;
        const Point d2 = H(m, g, old.points[b], T[b], v) - target2;
        e += glm::dot(d1, d1) + glm::dot(d2, d2);
    }
    return e;
}

void checkHermiteInsertion(const Curve& c, double t) {
    const int j = static_cast<int>(std::floor(t));
    const double s = t - j;
    const CurveEditResult r = insertPointAt(c, t);
    ASSERT_TRUE(r.curve) << r.message;
    const Curve& h = *r.curve;
    ASSERT_EQ(h.points.size(), c.points.size() + 1);
    EXPECT_EQ(r.newIndex, j + 1);
    EXPECT_LT(dist(h.points[static_cast<size_t>(j + 1)], curveEval(c, t)), 1e-12);  // on the old curve
    // Every old knot is still a knot, in order.
    for (size_t i = 0, k = 0; i < h.points.size(); ++i) {
        if (static_cast<int>(i) == j + 1) continue;
        EXPECT_EQ(h.points[i], c.points[k++]);
    }
    // Patches other than j are exactly as they were (the neighbours' gradients were frozen).
    const Domain d = curveDomain(c);
    for (int i = 0; i <= 600; ++i) {
        const double u = d.t1 * i / 600;
        if (u > j && u < j + 1) continue;
        const double v = u <= j ? u : u + 1;
        EXPECT_LT(dist(curveEval(h, v), curveEval(c, u)), 1e-9) << u;
    }
    // The new gradient minimises the split patch's squared error: no small change of it does better.
    const Point g = *h.tangents[static_cast<size_t>(j + 1)];
    const double e0 = splitError(c, j, s, g);
    for (const Point& dir : {Point(1, 0, 0), Point(-1, 0, 0), Point(0, 1, 0), Point(0, -1, 0)})
        EXPECT_GE(splitError(c, j, s, g + 1e-3 * dir), e0);
    // ... and it is at least as good as the plain derivative there.
    EXPECT_LE(e0, splitError(c, j, s, curveDeriv(c, t)));
}

TEST(InsertPoint, HermiteReportsTheShapeChangeItMeasured) {
    for (const double t : {1.4, 0.25, 2.9}) {
        const Curve c = sampleHermite();
        const CurveEditResult r = insertPointAt(c, t);
        ASSERT_TRUE(r.curve && r.shapeChange) << r.message;
        const int j = static_cast<int>(std::floor(t));
        // Measured here independently: the nearest point of the other curve for each of 200 samples, both ways.
        const double truth = test::curveDeviation(c, Domain{double(j), j + 1.0}, *r.curve, Domain{double(j), j + 2.0});
        EXPECT_GT(truth, 1e-4) << t;  // a Hermite split does change the shape
        EXPECT_NEAR(*r.shapeChange, truth, 1e-3 * truth + 1e-9) << t;
    }
}

TEST(InsertPoint, HermiteNewKnotKeepsOtherPatchesExactly) {
    checkHermiteInsertion(sampleHermite(), 1.4);
    checkHermiteInsertion(sampleHermite(), 0.25);
    checkHermiteInsertion(sampleHermite(), 2.9);
}

TEST(InsertPoint, HermiteWithExplicitTangentsAndClosed) {
    Curve c = sampleHermite();
    c.tangents = {Point(3, 0, 0), std::nullopt, Point(0, -4, 0), std::nullopt};
    checkHermiteInsertion(c, 1.6);
    Curve closed = sampleHermite();
    closed.closed = true;
    checkHermiteInsertion(closed, 3.5);  // the closing patch, from the last knot to the first
}

TEST(InsertPoint, HermiteRefusesAtAKnot) { EXPECT_FALSE(insertPointAt(sampleHermite(), 2.0).curve); }

TEST(InsertPoint, PolynomialGetsANewKnotOnTheOldCurve) {
    const Curve c = makeCurve(CurveKind::Polynomial, {Point(0, 0, 0), Point(1, 2, 0), Point(3, -1, 0), Point(4, 1, 0)});
    const double t = 0.5;  // between knots 1 (t = 1/3) and 2 (t = 2/3)
    const CurveEditResult r = insertPointAt(c, t);
    ASSERT_TRUE(r.curve) << r.message;
    const Curve& p = *r.curve;
    ASSERT_EQ(p.points.size(), 5u);
    EXPECT_EQ(r.newIndex, 2);
    EXPECT_LT(dist(p.points[2], curveEval(c, t)), 1e-12);
    // The new polynomial interpolates every knot at i / 4.
    for (int i = 0; i <= 4; ++i) EXPECT_LT(dist(curveEval(p, i / 4.0), p.points[static_cast<size_t>(i)]), 1e-9);
}

TEST(InsertPoint, QuadraticAndParabolaRefuse) {
    const Curve q = makeCurve(CurveKind::Quadratic, {Point(0, 0, 0), Point(1, 2, 0), Point(2, 0, 0)});
    const CurveEditResult r = insertPointAt(q, 0.3);
    EXPECT_FALSE(r.curve);
    EXPECT_NE(r.message.find("3 points"), std::string::npos);
    Curve p = q;
    p.kind = CurveKind::Parabola;
    EXPECT_FALSE(insertPointAt(p, 0.3).curve);
}

TEST(InsertPoint, ThreeDimensionalBezierSplineKeepsZ) {
    Curve c = makeCurve(CurveKind::BezierSpline, {Point(0, 0, 0), Point(1, 1, 2), Point(2, 1, 3), Point(3, 0, 1)});
    c.dim = 3;
    const CurveEditResult r = insertPointAt(c, 0.5);
    ASSERT_TRUE(r.curve) << r.message;
    EXPECT_LT(dist(r.curve->points[3], curveEval(c, 0.5)), 1e-12);
    EXPECT_NE(r.curve->points[3].z, 0.0);
}

// ---- appending -------------------------------------------------------------------------------------------

TEST(AppendPoint, EveryKindThatCanGrow) {
    const Point p(10, 10, 0);
    for (CurveKind k : {CurveKind::Bezier, CurveKind::Polynomial, CurveKind::Hermite}) {
        const Curve c = makeCurve(k, {Point(0, 0, 0), Point(1, 1, 0)});
        const CurveEditResult r = appendPoint(c, p);
        ASSERT_TRUE(r.curve) << kindName(k) << ": " << r.message;
        EXPECT_EQ(r.curve->points.back(), p);
        EXPECT_EQ(r.newIndex, 2);
    }
}

TEST(AppendPoint, BezierSplineGetsASmoothPatch) {
    const Curve c = sampleSpline();
    const CurveEditResult r = appendPoint(c, Point(12, 3, 0));
    ASSERT_TRUE(r.curve) << r.message;
    ASSERT_EQ(r.curve->points.size(), 10u);
    EXPECT_EQ(r.curve->points.back(), Point(12, 3, 0));
    // The joint is smooth: the new first handle lies on the ray of the old last handle through the joint.
    const Point in = c.points[6] - c.points[5], out = r.curve->points[7] - c.points[6];
    EXPECT_NEAR(in.x * out.y - in.y * out.x, 0.0, 1e-12);
    EXPECT_GT(glm::dot(in, out), 0.0);
}

TEST(AppendPoint, HermiteWithTangentsKeepsOnePerKnot) {
    Curve c = sampleHermite();
    c.tangents = {Point(1, 0, 0), std::nullopt, std::nullopt, std::nullopt};
    const CurveEditResult r = appendPoint(c, Point(9, 0, 0));
    ASSERT_TRUE(r.curve) << r.message;
    EXPECT_EQ(r.curve->tangents.size(), r.curve->points.size());
}

TEST(AppendPoint, FixedCountKindsRefuse) {
    EXPECT_FALSE(appendPoint(makeCurve(CurveKind::Quadratic, {Point(0, 0, 0), Point(1, 2, 0), Point(2, 0, 0)}), Point(3, 3, 0)).curve);
}

// ---- deletion ---------------------------------------------------------------------------------------------

TEST(DeletePoints, ParabolaKeepsThreePoints) {
    const Curve c = makeCurve(CurveKind::Parabola, {Point(0, 0, 0), Point(1, 2, 0), Point(2, 0, 0)});
    const int which[] = {1};
    const CurveEditResult r = deletePoints(c, which, {});
    EXPECT_FALSE(r.curve);
    EXPECT_NE(r.message.find("3 points"), std::string::npos);
}

TEST(DeletePoints, BezierKeepsTwoPoints) {
    const Curve c = makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(1, 2, 0), Point(2, 0, 0)});
    const int one[] = {1};
    const CurveEditResult r = deletePoints(c, one, {});
    ASSERT_TRUE(r.curve);
    EXPECT_EQ(r.curve->points, (std::vector<Point>{Point(0, 0, 0), Point(2, 0, 0)}));
    const int two[] = {0, 1};
    EXPECT_FALSE(deletePoints(c, two, {}).curve);
}

TEST(DeletePoints, BezierSplineJointTakesItsHandles) {
    const Curve c = sampleSpline();
    const int joint[] = {3};
    const CurveEditResult r = deletePoints(c, joint, {});
    ASSERT_TRUE(r.curve) << r.message;
    ASSERT_EQ(r.curve->points.size(), 4u);  // the ends kept, the outer handles refitted along their directions
    EXPECT_EQ(r.curve->points[0], c.points[0]);
    EXPECT_EQ(r.curve->points[3], c.points[6]);
    auto along = [](const Point& from, const Point& to, const Point& p) {
        const Point u = to - from, v = p - from;
        return std::abs(u.x * v.y - u.y * v.x) <= 1e-12 * glm::dot(u, u) && glm::dot(u, v) > 0;
    };
    EXPECT_TRUE(along(c.points[0], c.points[1], r.curve->points[1]));
    EXPECT_TRUE(along(c.points[6], c.points[5], r.curve->points[2]));
    ASSERT_TRUE(r.shapeChange.has_value());
    const int end[] = {6};
    const CurveEditResult e = deletePoints(c, end, {});
    ASSERT_TRUE(e.curve) << e.message;
    EXPECT_EQ(e.curve->points, (std::vector<Point>(c.points.begin(), c.points.begin() + 4)));
    const int handle[] = {2};
    EXPECT_FALSE(deletePoints(c, handle, {}).curve);
    const int both[] = {0, 6};
    EXPECT_FALSE(deletePoints(c, both, {}).curve);  // nothing would be left of either patch
}

TEST(DeletePoints, ABezierSplineJointsPatchesMergeIntoTheBestCubic) {
    // Issue 24, item 6. A chain split from one cubic by de Casteljau (at 0.3 and then 0.6 of the rest): deleting a
    // joint gives that cubic's own piece back, exactly, and deleting both inner joints the cubic itself.
    const std::vector<Point> cubic{Point(0, 0, 0), Point(2, 5, 0), Point(7, -2, 0), Point(9, 3, 0)};
    const BezierHalves first = bezierSplit(cubic, 0.3), rest = bezierSplit(first.right, 0.6);
    std::vector<Point> chain = first.left;
    chain.insert(chain.end(), rest.left.begin() + 1, rest.left.end());
    chain.insert(chain.end(), rest.right.begin() + 1, rest.right.end());
    const Curve c = makeCurve(CurveKind::BezierSpline, chain);
    const int both[] = {3, 6};
    const CurveEditResult all = deletePoints(c, both, {});
    ASSERT_TRUE(all.curve) << all.message;
    ASSERT_EQ(all.curve->points.size(), 4u);
    for (size_t k = 0; k < 4; ++k) EXPECT_LT(dist(all.curve->points[k], cubic[k]), 1e-12) << k;
    EXPECT_LT(*all.shapeChange, 1e-4);  // the same curve: only the two sample polylines' chords differ
    const int second[] = {6};
    const CurveEditResult one = deletePoints(c, second, {});
    ASSERT_TRUE(one.curve) << one.message;
    for (size_t k = 0; k < 4; ++k) EXPECT_LT(dist(one.curve->points[3 + k], first.right[k]), 1e-12) << k;
    // Any two patches: the handles are the least-squares optimum over the samples the fit defines (16 per patch at
    // mu = (i + 1/2) / 16, the cubic's parameter split by the handle lengths at the joint, a : b): changing either
    // length along its direction makes the sum of squared distances larger.
    const Curve d = sampleSpline();
    const int joint[] = {3};
    const CurveEditResult r = deletePoints(d, joint, {});
    ASSERT_TRUE(r.curve) << r.message;
    const double a = dist(d.points[3], d.points[2]), b = dist(d.points[4], d.points[3]), split = a / (a + b);
    auto cost = [&](double dAlpha, double dBeta) {
        std::vector<Point> q = r.curve->points;
        q[1] += dAlpha * (d.points[1] - d.points[0]) / dist(d.points[1], d.points[0]);
        q[2] += dBeta * (d.points[5] - d.points[6]) / dist(d.points[5], d.points[6]);
        double sum = 0;
        for (int patch = 0; patch < 2; ++patch)
            for (int i = 0; i < 16; ++i) {
                const double mu = (i + 0.5) / 16, u = patch == 0 ? split * mu : split + (1 - split) * mu;
                const Point old = bezierEval(std::span<const Point>(d.points.data() + 3 * patch, 4), mu);
                const Point now = bezierEval(q, u);
                sum += glm::dot(old - now, old - now);
            }
        return sum;
    };
    const double best = cost(0, 0);
    for (double e : {1e-3, -1e-3}) {
        EXPECT_GT(cost(e, 0), best);
        EXPECT_GT(cost(0, e), best);
    }
    // The old rule (keep the outer handles) is farther from the curve than the refit.
    std::vector<Point> kept{d.points[0], d.points[1], d.points[5], d.points[6]};
    const std::vector<Point> refit = r.curve->points;
    double keptCost = 0;
    for (int patch = 0; patch < 2; ++patch)
        for (int i = 0; i < 16; ++i) {
            const double mu = (i + 0.5) / 16, u = patch == 0 ? split * mu : split + (1 - split) * mu;
            const Point old = bezierEval(std::span<const Point>(d.points.data() + 3 * patch, 4), mu), now = bezierEval(kept, u);
            keptCost += glm::dot(old - now, old - now);
        }
    EXPECT_LT(best, keptCost);
}

TEST(DeletePoints, HermiteKnotAndHandle) {
    Curve c = sampleHermite();
    c.tangents = {Point(1, 0, 0), std::nullopt, Point(0, 1, 0), std::nullopt};
    const int knot[] = {0};
    const CurveEditResult r = deletePoints(c, knot, {});
    ASSERT_TRUE(r.curve) << r.message;
    EXPECT_EQ(r.curve->points.size(), 3u);
    EXPECT_EQ(r.curve->tangents, (std::vector<std::optional<Point>>{std::nullopt, Point(0, 1, 0), std::nullopt}));
    const int handle[] = {1};  // the explicit gradient, now of knot 1
    const CurveEditResult h = deletePoints(*r.curve, {}, std::span<const int>(handle, 1));
    ASSERT_TRUE(h.curve);
    EXPECT_TRUE(h.curve->tangents.empty());  // every gradient is the default again: none stored
}

// ---- positions ----------------------------------------------------------------------------------------------

TEST(PointPosition, HandleIsKnotPlusGradientOverThree) {
    Curve c = sampleHermite();
    const std::vector<Point> T = curveTangents(c);
    EXPECT_EQ(pointPosition(c, PointRef{0, 1, true}), c.points[1] + T[1] / 3.0);
    setPointPosition(c, PointRef{0, 1, true}, Point(4, 4, 0));
    ASSERT_EQ(c.tangents.size(), 4u);
    EXPECT_EQ(*c.tangents[1], 3.0 * (Point(4, 4, 0) - c.points[1]));
    EXPECT_LT(dist(pointPosition(c, PointRef{0, 1, true}), Point(4, 4, 0)), 1e-12);
}

}  // namespace
}  // namespace splinelab

namespace splinelab {
namespace {

// Boehm's insertion keeps the curve and its parameter: the new curve at t is the old one at t, everywhere.
TEST(InsertPoint, BSplineInsertsAKnotAndKeepsTheCurve) {
    for (bool rational : {false, true}) {
        Curve c = test::makeCurve(CurveKind::BSpline, {Point(0, 0, 0), Point(1, 3, 0), Point(4, 3, 0), Point(6, -1, 0),
                                                       Point(8, 2, 0), Point(9, 0, 0)});
        if (rational) c.weights = {1, 2, 0.5, 1, 3, 1};
        const Domain d = curveDomain(c);
        const double t = d.t0 + 0.37 * (d.t1 - d.t0);
        const CurveEditResult r = insertPointAt(c, t, std::nullopt);
        ASSERT_TRUE(r.curve) << r.message;
        EXPECT_EQ(r.curve->points.size(), c.points.size() + 1);
        EXPECT_EQ(r.curve->knots.size(), c.points.size() + 1 + static_cast<size_t>(c.degree) + 1);
        for (int k = 0; k <= 200; ++k) {
            const double u = d.t0 + (d.t1 - d.t0) * k / 200.0;
            EXPECT_LT(glm::length(glm::dvec3(curveEval(*r.curve, u) - curveEval(c, u))), 1e-12) << u;
        }
        EXPECT_NE(r.message.find("the same curve"), std::string::npos);
    }
    Curve closed = test::makeCurve(CurveKind::BSpline, {Point(0, 0, 0), Point(4, 0, 0), Point(4, 4, 0), Point(0, 4, 0)});
    closed.closed = true;
    EXPECT_FALSE(insertPointAt(closed, 1.5, std::nullopt).curve);
}

// An interpolating spline gets a knot at the curve's point under the click, and still passes through every knot.
TEST(InsertPoint, NaturalCubicAndCatmullRomGetAKnotOnTheCurve) {
    for (CurveKind kind : {CurveKind::NaturalCubic, CurveKind::CatmullRom})
        for (bool closed : {false, true}) {
            Curve c = test::makeCurve(kind, {Point(0, 0, 0), Point(2, 3, 0), Point(5, 1, 0), Point(7, 4, 0)});
            c.closed = closed;
            const double t = closed ? 3.4 : 1.25;
            const Point at = curveEval(c, t);
            const CurveEditResult r = insertPointAt(c, t, std::nullopt);
            ASSERT_TRUE(r.curve) << r.message;
            ASSERT_EQ(r.curve->points.size(), 5u);
            EXPECT_EQ(r.curve->points[static_cast<size_t>(r.newIndex)], at);
            for (size_t j = 0; j < 5; ++j)
                EXPECT_LT(glm::length(glm::dvec3(curveEval(*r.curve, static_cast<double>(j)) - r.curve->points[j])), 1e-12);
            EXPECT_FALSE(insertPointAt(c, 2.0, std::nullopt).curve);  // a knot is there
        }
}

TEST(AppendPoint, NewFamiliesTakeAPointAtTheEnd) {
    for (CurveKind kind : {CurveKind::BSpline, CurveKind::NaturalCubic, CurveKind::CatmullRom}) {
        Curve c = test::makeCurve(kind, {Point(0, 0, 0), Point(2, 3, 0), Point(5, 1, 0), Point(7, 4, 0)});
        if (kind == CurveKind::BSpline) c.weights = {1, 1, 2, 1};
        const CurveEditResult r = appendPoint(c, Point(9, 9, 0));
        ASSERT_TRUE(r.curve) << r.message;
        EXPECT_EQ(r.curve->points.back(), Point(9, 9, 0));
        if (kind == CurveKind::BSpline) {
            EXPECT_EQ(r.curve->weights.size(), 5u);
        }
        const CurveEditResult d = deletePoints(*r.curve, std::vector<int>{1}, {});
        ASSERT_TRUE(d.curve) << d.message;
        EXPECT_EQ(d.curve->points.size(), 4u);
        if (kind == CurveKind::BSpline) {
            EXPECT_EQ(d.curve->weights, (std::vector<double>{1, 2, 1, 1}));
        }
    }
}

}  // namespace
}  // namespace splinelab
