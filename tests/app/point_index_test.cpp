// The pick index against pickPoint's scan: the same answer on random documents, views and options, and after
// random edits through the editor's tools (drag, nudge, insert, delete, undo, redo, kind change, curves added,
// removed, hidden, closed, a document opened).
#include <gtest/gtest.h>

#include <random>

#include "editor/edits/edits.hpp"
#include "editor/files/document_files.hpp"
#include "editor/model/curve_edits.hpp"
#include "editor/model/point_index.hpp"
#include "editor/tools/gestures.hpp"
#include "editor_test_support.hpp"

namespace splinelab {
namespace {

using test::makeCurve;

struct Rng {
    std::mt19937_64 gen;
    explicit Rng(std::uint64_t seed) : gen(seed) {}
    double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
    int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(gen); }
    bool chance(double p) { return uniform(0, 1) < p; }
};

// Random curves in [0, 800] x [0, 600], with duplicated points (exact ties) and points on a coarse lattice
// (equal distances), hidden curves, explicit and default gradients, open and closed Hermite splines.
Curve randomCurve(Rng& r) {
    static const CurveKind kinds[] = {CurveKind::Hermite, CurveKind::Hermite, CurveKind::BezierSpline,
                                      CurveKind::Bezier, CurveKind::Polynomial, CurveKind::Quadratic};
    const CurveKind kind = kinds[r.integer(0, 5)];
    int n = r.integer(2, 60);
    if (kind == CurveKind::BezierSpline) n = 3 * r.integer(1, 20) + 1;
    if (kind == CurveKind::Quadratic) n = 3;
    if (kind == CurveKind::Polynomial) n = std::min(n, 12);
    std::vector<Point> pts;
    for (int i = 0; i < n; ++i) {
        if (i > 0 && r.chance(0.1)) pts.push_back(pts[static_cast<size_t>(r.integer(0, i - 1))]);
        else if (r.chance(0.3)) pts.push_back(Point(10.0 * r.integer(0, 80), 10.0 * r.integer(0, 60), 0.0));
        else pts.push_back(Point(r.uniform(0, 800), r.uniform(0, 600), 0.0));
    }
    Curve c = makeCurve(kind, std::move(pts));
    if (kind == CurveKind::Hermite) {
        c.closed = r.chance(0.3);
        if (r.chance(0.5)) {
            c.tangents.assign(c.points.size(), std::nullopt);
            for (auto& t : c.tangents)
                if (r.chance(0.4)) t = Point(r.uniform(-90, 90), r.uniform(-90, 90), 0.0);
        }
    }
    c.hidden = r.chance(0.1);
    return c;
}

PickOptions randomOptions(Rng& r, int curves) {
    PickOptions o;
    o.radiusPx = r.chance(0.2) ? 0.0 : r.uniform(1, 30);
    o.preferredCurve = r.integer(-1, curves);
    o.points = !r.chance(0.15);
    o.handles = !r.chance(0.15);
    return o;
}

ViewTransform randomView(Rng& r) {
    ViewTransform v = ViewTransform::fit(Box2{{0, 0}, {800, 600}}, {800, 600});
    const double zoom = std::pow(2.0, r.uniform(-12, 6));  // far out (everything under the radius) to far in
    return v.zoomedAbout({r.uniform(0, 800), r.uniform(0, 600)}, zoom);
}

// Pixels on points and handles (exact hits and ties), near them, and anywhere.
glm::dvec2 randomPixel(Rng& r, const std::vector<Curve>& curves, const ViewTransform& v) {
    if (curves.empty() || r.chance(0.2)) return {r.uniform(-50, 850), r.uniform(-50, 650)};
    const Curve& c = curves[static_cast<size_t>(r.integer(0, static_cast<int>(curves.size()) - 1))];
    if (c.points.empty()) return {0, 0};
    const int i = r.integer(0, static_cast<int>(c.points.size()) - 1);
    Point p = c.points[static_cast<size_t>(i)];
    if (c.kind == CurveKind::Hermite && !curveProblem(c) && r.chance(0.4)) p = pointPosition(c, PointRef{0, i, true});
    glm::dvec2 q = v.worldToPixel(p);
    if (r.chance(0.6)) q += glm::dvec2(r.uniform(-12, 12), r.uniform(-12, 12));
    return q;
}

std::string describe(const std::optional<PointRef>& r) {
    if (!r) return "none";
    return "curve " + std::to_string(r->curve) + " index " + std::to_string(r->index) + (r->handle ? " handle" : "");
}

void expectSameAsScan(const PointIndex& index, const std::vector<Curve>& curves, Rng& r, int queries,
                      const std::string& context) {
    for (int q = 0; q < queries; ++q) {
        const ViewTransform v = randomView(r);
        const PickOptions o = randomOptions(r, static_cast<int>(curves.size()));
        const glm::dvec2 pixel = randomPixel(r, curves, v);
        const auto expected = pickPoint(curves, v, pixel, o);
        const auto got = index.pick(curves, v, pixel, o);
        ASSERT_EQ(describe(got), describe(expected)) << context << ", query " << q << " at (" << pixel.x << ", "
                                                     << pixel.y << "), scale " << v.scale << ", radius "
                                                     << o.radiusPx << ", preferred " << o.preferredCurve;
    }
}

std::string describe(const std::optional<CurveHit>& h) {
    if (!h) return "none";
    return "curve " + std::to_string(h->curve);
}

// The index's curve pick against pickCurve's full search: the same curve, distance and parameter.
void expectSameCurvePick(const PointIndex& index, const std::vector<Curve>& curves, Rng& r, int queries,
                         const std::string& context) {
    for (int q = 0; q < queries; ++q) {
        const ViewTransform v = randomView(r);
        const double radius = r.uniform(0.5, 20);
        const int preferred = r.integer(-1, static_cast<int>(curves.size()));
        glm::dvec2 pixel = randomPixel(r, curves, v);
        if (!curves.empty() && r.chance(0.5)) {  // on or near a curve, where hits are
            const Curve& c = curves[static_cast<size_t>(r.integer(0, static_cast<int>(curves.size()) - 1))];
            if (!curveProblem(c)) {
                const Domain d = curveDomain(c);
                pixel = v.worldToPixel(curveEval(c, r.uniform(d.t0, d.t1))) + glm::dvec2(r.uniform(-8, 8), r.uniform(-8, 8));
            }
        }
        const auto expected = pickCurve(curves, v, pixel, radius, preferred);
        const auto got = index.pickCurve(curves, v, pixel, radius, preferred);
        ASSERT_EQ(describe(got), describe(expected)) << context << ", query " << q;
        if (got) {
            EXPECT_NEAR(got->distancePx, expected->distancePx, 1e-9) << context << ", query " << q;
            EXPECT_NEAR(got->t, expected->t, 1e-9 * std::max(1.0, curveDomain(curves[static_cast<size_t>(got->curve)]).t1))
                << context << ", query " << q;
        }
    }
}

TEST(PointIndex, AgreesWithTheScanOnRandomDocuments) {
    Rng r(20240501);
    for (int doc = 0; doc < 60; ++doc) {
        std::vector<Curve> curves;
        const int count = r.integer(0, 6);
        for (int i = 0; i < count; ++i) curves.push_back(randomCurve(r));
        PointIndex index;
        index.rebuild(curves);
        expectSameAsScan(index, curves, r, 300, "document " + std::to_string(doc));
        expectSameCurvePick(index, curves, r, 40, "document " + std::to_string(doc));
    }
}

TEST(PointIndex, DegenerateAndFarAwayPoints) {
    std::vector<Curve> curves{
        makeCurve(CurveKind::Hermite, {Point(5, 5, 0), Point(5, 5, 0), Point(5, 5, 0)}),  // one place
        makeCurve(CurveKind::Bezier, {Point(-1e90, 3, 0), Point(400, 300, 0), Point(1e90, 1e90, 0)}),
        makeCurve(CurveKind::BezierSpline, {Point(0, 0, 0), Point(0, 0, 0), Point(1e-9, 0, 0), Point(2e-9, 0, 0)})};
    PointIndex index;
    index.rebuild(curves);
    Rng r(7);
    expectSameAsScan(index, curves, r, 2000, "degenerate");
    const ViewTransform v = ViewTransform::fit(Box2{{0, 0}, {800, 600}}, {800, 600});
    EXPECT_EQ(describe(index.pick(curves, v, v.worldToPixel(Point(5, 5, 0)), PickOptions{})), "curve 0 index 2");
}

// One edit through the editor's tools, chosen at random; refusals are fine (the document stays as it was).
void randomEdit(EditorState& s, Rng& r, std::string& what) {
    const int curves = static_cast<int>(s.doc.curves.size());
    const int ci = curves > 0 ? r.integer(0, curves - 1) : -1;
    const int kind = r.integer(0, 13);
    auto anyPointPixel = [&]() { return randomPixel(r, s.doc.curves, s.view); };
    switch (kind) {
        case 0:
        case 1:
        case 2: {  // a drag of whatever is under the mouse, over a few steps
            what = "drag";
            pointerDown(s, anyPointPixel(), Modifiers{r.chance(0.2), false});
            glm::dvec2 p = std::get_if<PointDrag>(&s.gesture) ? std::get_if<PointDrag>(&s.gesture)->startPixel : glm::dvec2(0, 0);
            for (int k = r.integer(1, 5); k > 0; --k) {
                p += glm::dvec2(r.uniform(-60, 60), r.uniform(-60, 60));
                pointerMove(s, p, Modifiers{false, r.chance(0.2)});
            }
            if (r.chance(0.15)) cancelDrag(s);
            else pointerUp(s);
            break;
        }
        case 3:
            what = "nudge";
            pointerDown(s, anyPointPixel(), Modifiers{});
            pointerUp(s);
            nudgeSelection(s, {r.uniform(-20, 20), r.uniform(-20, 20)});
            break;
        case 4:
            what = "insert";
            if (ci >= 0) insertAt(s, ci, r.uniform(curveDomain(s.doc.curves[ci]).t0, curveDomain(s.doc.curves[ci]).t1));
            break;
        case 5:
            what = "delete";
            pointerDown(s, anyPointPixel(), Modifiers{});
            pointerUp(s);
            deleteSelection(s);
            break;
        case 6: what = "undo"; undo(s); break;
        case 7: what = "redo"; redo(s); break;
        case 8:
            what = "kind change";
            if (ci >= 0) changeKind(s, ci, kAllKinds[r.integer(0, 5)], r.chance(0.5));
            break;
        case 9:
            what = "add a curve";
            addCurve(s, kAllKinds[r.integer(0, 5)]);
            break;
        case 10:
            what = "remove a curve";
            if (ci >= 0 && curves > 1) removeCurve(s, ci);
            break;
        case 11:
            what = "hide or close";
            if (ci >= 0) {
                if (r.chance(0.5)) setCurveHidden(s, ci, !s.doc.curves[ci].hidden);
                else setCurveClosed(s, ci, !s.doc.curves[ci].closed);
            }
            break;
        case 12:
            what = "set a gradient";
            if (ci >= 0 && s.doc.curves[ci].kind == CurveKind::Hermite) {
                const int k = r.integer(0, static_cast<int>(s.doc.curves[ci].points.size()) - 1);
                if (r.chance(0.5)) setPoint(s, PointRef{ci, k, true}, Point(r.uniform(-90, 90), r.uniform(-90, 90), 0.0));
                else setTangentDefault(s, ci, k);
            }
            break;
        case 13: {
            what = "open another document";
            Document doc;
            doc.view = Box2{{0, 0}, {800, 600}};
            for (int i = r.integer(1, 4); i > 0; --i) doc.curves.push_back(randomCurve(r));
            for (Curve& c : doc.curves) c.hidden = false;
            adoptDocument(s, std::move(doc), "");
            break;
        }
    }
}

TEST(PointIndex, StaysCurrentThroughRandomEdits) {
    Rng r(99);
    for (int run = 0; run < 12; ++run) {
        std::vector<Curve> curves;
        for (int i = r.integer(1, 4); i > 0; --i) curves.push_back(randomCurve(r));
        for (Curve& c : curves) c.hidden = false;
        EditorState s = test::stateWith(curves);
        for (int step = 0; step < 120; ++step) {
            std::string what;
            randomEdit(s, r, what);
            ASSERT_EQ(s.pickIndex.curveCount(), s.doc.curves.size()) << what;
            expectSameAsScan(s.pickIndex, s.doc.curves, r, 25,
                             "run " + std::to_string(run) + ", step " + std::to_string(step) + " after " + what);
            expectSameCurvePick(s.pickIndex, s.doc.curves, r, 5,
                                "run " + std::to_string(run) + ", step " + std::to_string(step) + " after " + what);
            // And against an index built afresh, which must agree with the followed one point for point.
            PointIndex fresh;
            fresh.rebuild(s.doc.curves);
            const ViewTransform v = s.view;
            for (int q = 0; q < 10; ++q) {
                const glm::dvec2 pixel = randomPixel(r, s.doc.curves, v);
                PickOptions o = randomOptions(r, static_cast<int>(s.doc.curves.size()));
                ASSERT_EQ(describe(s.pickIndex.pick(s.doc.curves, v, pixel, o)),
                          describe(fresh.pick(s.doc.curves, v, pixel, o)))
                    << "after " << what;
            }
        }
    }
}

// A large curve: the index answers the scan's answer while a drag moves knots across many cells.
TEST(PointIndex, ALongHermiteSplineWhileDragging) {
    Rng r(5);
    std::vector<Point> knots;
    for (int i = 0; i < 20000; ++i) knots.push_back(Point(i * 0.04, 300 + 200 * std::sin(i * 0.01), 0.0));
    EditorState s = test::stateWith({makeCurve(CurveKind::Hermite, knots)});
    for (int k = 0; k < 30; ++k) {
        const int i = r.integer(0, 19999);
        pointerDown(s, s.view.worldToPixel(s.doc.curves[0].points[static_cast<size_t>(i)]), Modifiers{});
        ASSERT_TRUE(std::get_if<PointDrag>(&s.gesture));
        pointerMove(s, std::get_if<PointDrag>(&s.gesture)->startPixel + glm::dvec2(r.uniform(-300, 300), r.uniform(-300, 300)), Modifiers{});
        pointerUp(s);
        expectSameAsScan(s.pickIndex, s.doc.curves, r, 50, "drag " + std::to_string(k));
        expectSameCurvePick(s.pickIndex, s.doc.curves, r, 3, "drag " + std::to_string(k));
    }
}

// Long chains, where the curve pick searches chunks: the same hits as the whole search while drags move points
// of both kinds (joints and handles of a spline, knots of a closed hermite) across chunk boundaries.
TEST(PointIndex, CurvePickOnLongChainsWhileDragging) {
    Rng r(11);
    std::vector<Point> knots, spline;
    for (int i = 0; i < 3000; ++i) knots.push_back(Point(i * 0.25, 300 + 200 * std::sin(i * 0.01), 0.0));
    for (int i = 0; i < 3 * 2000 + 1; ++i) spline.push_back(Point(i * 0.12, 200 + 150 * std::cos(i * 0.013), 0.0));
    Curve closed = makeCurve(CurveKind::Hermite, knots);
    closed.closed = true;
    EditorState s = test::stateWith({closed, makeCurve(CurveKind::BezierSpline, spline)});
    for (int k = 0; k < 40; ++k) {
        const int ci = r.integer(0, 1);
        const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
        const int i = r.chance(0.3) ? (r.chance(0.5) ? 0 : static_cast<int>(c.points.size()) - 1)
                                    : r.integer(0, static_cast<int>(c.points.size()) - 1);
        pointerDown(s, s.view.worldToPixel(c.points[static_cast<size_t>(i)]), Modifiers{});
        if (!std::get_if<PointDrag>(&s.gesture)) continue;
        pointerMove(s, std::get_if<PointDrag>(&s.gesture)->startPixel + glm::dvec2(r.uniform(-300, 300), r.uniform(-300, 300)), Modifiers{});
        pointerUp(s);
        expectSameCurvePick(s.pickIndex, s.doc.curves, r, 20, "drag " + std::to_string(k));
    }
}

// Long curves of the other local families (a NURBS, a closed NURBS, a bspline with its own knots, some repeated so
// that spans are empty, a catmull-rom): the chunked curve pick gives the whole search's hits while drags move their
// points, and after a knot vector replaced by a curve edit.
TEST(PointIndex, CurvePickOnLongBSplinesAndNurbsWhileDragging) {
    Rng r(12);
    auto wave = [&](int n, double y, double dx) {
        std::vector<Point> P;
        for (int i = 0; i < n; ++i) P.push_back(Point(i * dx, y + 150 * std::sin(i * 0.011) + r.uniform(-10, 10), 0.0));
        return P;
    };
    Curve nurbs = makeCurve(CurveKind::BSpline, wave(3000, 300, 0.25));
    nurbs.degree = 3;
    for (size_t i = 0; i < nurbs.points.size(); ++i) nurbs.weights.push_back(r.uniform(0.3, 3.0));
    Curve closedNurbs = makeCurve(CurveKind::BSpline, wave(1500, 250, 0.5));
    closedNurbs.degree = 2;
    closedNurbs.closed = true;
    for (size_t i = 0; i < closedNurbs.points.size(); ++i) closedNurbs.weights.push_back(r.uniform(0.5, 2.0));
    Curve own = makeCurve(CurveKind::BSpline, wave(2000, 350, 0.375));
    own.degree = 4;
    own.knots.assign(5, 0.0);
    for (int v = 1; own.knots.size() < own.points.size(); ++v)
        for (int q = 0; q < (v % 5 == 0 ? 3 : 1) && own.knots.size() < own.points.size(); ++q) own.knots.push_back(v * 0.5);
    own.knots.insert(own.knots.end(), 5, own.knots.back() + 1.0);
    Curve cr = makeCurve(CurveKind::CatmullRom, wave(2500, 200, 0.3));
    const std::vector<Curve> curves{nurbs, closedNurbs, own, cr};
    for (const Curve& c : curves) ASSERT_FALSE(curveProblem(c).has_value()) << *curveProblem(c);
    EditorState s = test::stateWith(curves);
    for (int k = 0; k < 24; ++k) {
        const int ci = r.integer(0, 3);
        const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
        const int i = r.chance(0.3) ? (r.chance(0.5) ? 0 : static_cast<int>(c.points.size()) - 1)
                                    : r.integer(0, static_cast<int>(c.points.size()) - 1);
        pointerDown(s, s.view.worldToPixel(c.points[static_cast<size_t>(i)]), Modifiers{});
        if (!std::get_if<PointDrag>(&s.gesture)) continue;
        pointerMove(s, std::get_if<PointDrag>(&s.gesture)->startPixel + glm::dvec2(r.uniform(-300, 300), r.uniform(-300, 300)), Modifiers{});
        pointerUp(s);
        expectSameCurvePick(s.pickIndex, s.doc.curves, r, 12, "drag " + std::to_string(k));
    }
    // Another knot vector of the same length (a curve edit): the index lays its chunks again.
    Curve moved = s.doc.curves[2];
    for (size_t i = 5; i < moved.knots.size(); ++i) moved.knots[i] = 0.5 * static_cast<double>(std::min(i, moved.knots.size() - 5));
    ASSERT_FALSE(curveProblem(moved).has_value()) << *curveProblem(moved);
    s.doc.curves[2] = moved;
    noteEdit(s, SceneEdit{SceneEdit::Kind::Curve, 2, 0, -1});
    expectSameCurvePick(s.pickIndex, s.doc.curves, r, 40, "new knots");
}

}  // namespace
}  // namespace splinelab
