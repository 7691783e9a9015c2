// The kind controls' choices (kind_choice.hpp) and the conversions they run on the editor's state: what is offered,
// what is refused and why (convertKeepingShape's own reason, shown on the greyed button and in the status).
#include <gtest/gtest.h>

#include <algorithm>

#include "editor/edits/edits.hpp"
#include "editor/edits/kind_choice.hpp"
#include "editor_test_support.hpp"

namespace splinelab {
namespace {

using test::makeCurve;
using test::stateWith;

TEST(KindGroups, ListEveryKindOnceInItsGroup) {
    std::vector<CurveKind> seen;
    for (const KindGroup& g : kindGroups())
        for (CurveKind k : g.kinds) {
            EXPECT_EQ(isInterpolating(k), g.name == "interpolating") << kindName(k);
            seen.push_back(k);
        }
    EXPECT_EQ(seen.size(), std::size(kAllKinds));
    for (CurveKind k : kAllKinds) EXPECT_EQ(std::count(seen.begin(), seen.end(), k), 1) << kindName(k);
}

TEST(KindGroups, TheCounterpartIsInTheOtherGroup) {
    for (CurveKind k : kAllKinds) EXPECT_NE(isInterpolating(counterpartKind(k)), isInterpolating(k)) << kindName(k);
}

Curve hermite4() {
    return makeCurve(CurveKind::Hermite, {Point(100, 100, 0), Point(250, 400, 0), Point(450, 200, 0), Point(650, 450, 0)}, "h");
}

TEST(KindChoice, AHermiteCurveOffersBothConversionsToABezierSpline) {
    const KindChoice k = kindChoice(hermite4(), CurveKind::BezierSpline);
    EXPECT_EQ(k.current, CurveKind::Hermite);
    EXPECT_TRUE(k.keepShape.possible) << k.keepShape.reason;
    EXPECT_TRUE(k.keepPoints.possible) << k.keepPoints.reason;
    EXPECT_TRUE(k.keepShape.reason.empty());
}

TEST(KindChoice, ACentripetalCatmullRomCannotKeepItsShapeAsHermite) {
    Curve c = makeCurve(CurveKind::CatmullRom, hermite4().points);
    c.alpha = 0.5;
    const KindChoice k = kindChoice(c, CurveKind::Hermite);
    EXPECT_FALSE(k.keepShape.possible);
    EXPECT_EQ(k.keepShape.reason, convertKeepingShape(c, CurveKind::Hermite).reason);
    EXPECT_NE(k.keepShape.reason.find("alpha"), std::string::npos) << k.keepShape.reason;
    EXPECT_TRUE(k.keepPoints.possible);
    c.alpha = 0;  // uniform: exactly the hermite kind's default gradients
    EXPECT_TRUE(kindChoice(c, CurveKind::Hermite).keepShape.possible);
}

TEST(KindChoice, ARationalBSplineCannotKeepItsShapeAsABezierSpline) {
    Curve c = makeCurve(CurveKind::BSpline, {Point(0, 0, 0), Point(100, 200, 0), Point(200, 0, 0), Point(300, 200, 0)});
    c.weights = {1, 2, 1, 1};
    const KindChoice k = kindChoice(c, CurveKind::BezierSpline);
    EXPECT_FALSE(k.keepShape.possible);
    EXPECT_FALSE(k.keepShape.reason.empty());
    EXPECT_TRUE(k.keepPoints.possible);
    c.weights.clear();
    EXPECT_TRUE(kindChoice(c, CurveKind::BezierSpline).keepShape.possible);
}

TEST(KindChoice, TheCurrentKindOffersNothing) {
    const KindChoice k = kindChoice(hermite4(), CurveKind::Hermite);
    EXPECT_FALSE(k.keepShape.possible);
    EXPECT_FALSE(k.keepPoints.possible);
}

TEST(KindChoice, EveryOfferedConversionSucceedsInTheEditor) {
    // Whatever the panel leaves enabled, changeKind does, and whatever it greys, changeKind refuses.
    const std::vector<Curve> curves = {
        hermite4(),
        makeCurve(CurveKind::Bezier, {Point(100, 100, 0), Point(200, 400, 0), Point(500, 400, 0), Point(600, 100, 0)}),
        makeCurve(CurveKind::Polynomial, {Point(100, 100, 0), Point(300, 400, 0), Point(500, 200, 0), Point(700, 300, 0)}),
        makeCurve(CurveKind::Parabola, {Point(100, 100, 0), Point(300, 400, 0), Point(500, 200, 0)}),
        makeCurve(CurveKind::NaturalCubic, hermite4().points),
        makeCurve(CurveKind::CatmullRom, hermite4().points),
        makeCurve(CurveKind::BSpline, {Point(0, 0, 0), Point(100, 200, 0), Point(200, 0, 0), Point(300, 200, 0), Point(400, 0, 0)}),
    };
    for (const Curve& c : curves)
        for (CurveKind target : kAllKinds) {
            if (target == c.kind) continue;
            const KindChoice k = kindChoice(c, target);
            for (const bool keepShape : {true, false}) {
                EditorState s = stateWith({c});
                const bool done = changeKind(s, 0, target, keepShape);
                const ConversionOffer& offer = keepShape ? k.keepShape : k.keepPoints;
                EXPECT_EQ(done, offer.possible) << kindName(c.kind) << " -> " << kindName(target) << (keepShape ? " shape" : " points");
                EXPECT_EQ(s.history.undoCount(), done ? 1u : 0u);
                if (done) {
                    EXPECT_EQ(s.doc.curves[0].kind, target);
                    if (keepShape) {  // the same shape: 1e-6 here is 1e-9 of the curve's size
                        EXPECT_LT(test::curveDeviation(c, curveDomain(c), s.doc.curves[0], curveDomain(s.doc.curves[0]), 50), 1e-6)
                            << kindName(c.kind) << " -> " << kindName(target);
                    }
                } else {
                    EXPECT_TRUE(s.status.error);
                    if (keepShape) {
                        EXPECT_NE(s.status.text.find(offer.reason), std::string::npos) << kindName(c.kind) << " -> " << kindName(target);
                    }
                }
            }
        }
}

}  // namespace
}  // namespace splinelab
