// A curve's exact Bezier pieces for measuring, and each piece's point and derivatives in t.
#include "curves/pieced_curve.hpp"

#include <algorithm>
#include <memory>
#include <span>

#include <glm/vec4.hpp>

#include "curves/patches.hpp"

namespace splinelab {

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Pieces of a curve

PiecedCurve piecedCurve(std::vector<MeasurePiece> pieces, int dim, bool jointed, bool closed) {
    auto shared = std::make_shared<const std::vector<MeasurePiece>>(std::move(pieces));
    PiecedCurve pc;
    pc.dim = dim;
    pc.count = shared->size();
    pc.piece = [shared](size_t i, MeasurePiece& out) { out = (*shared)[i]; };
    pc.jointed = jointed;
    pc.closed = closed;
    return pc;
}

namespace {

// Kinds that are one polynomial: their pieces are cut only so that knots are flattening vertices, not joints.
bool isSinglePolynomial(CurveKind k) {
    return k == CurveKind::Bezier || k == CurveKind::Quadratic || k == CurveKind::Parabola ||
           k == CurveKind::Polynomial;
}

}  // namespace

PiecedCurve piecedCurve(const Curve& c) {
    PiecedCurve pc;
    pc.dim = c.dim;
    if (curveProblem(c)) return pc;
    // Patch by patch from the curve's one home of patches: a chain of a million knots needs no vector of pieces.
    auto patches = std::make_shared<const CurvePatches>(c);
    pc.count = patches->count();
    pc.piece = [patches](size_t i, MeasurePiece& out) {
        std::span<const Point> ctrl = patches->controls(i, out.ctrl);
        if (ctrl.data() != out.ctrl.data()) out.ctrl.assign(ctrl.begin(), ctrl.end());
        if (patches->curve().kind == CurveKind::BSpline && !patches->curve().weights.empty())
            out.weights = patches->patch(i).weights;  // a NURBS piece is rational
        else
            out.weights.clear();
        const Domain d = patches->interval(i);
        out.t0 = d.t0;
        out.t1 = d.t1;
    };
    pc.jointed = !isSinglePolynomial(c.kind);
    pc.closed = patches->closed();
    if (c.kind == CurveKind::Polynomial && c.points.size() > static_cast<size_t>(kMaxPolynomialBezierDegree) + 1)
    {  // the Bezier form has lost digits: points and speed from the barycentric form
        pc.evalOverride = [&c](double t) { return curveEval(c, t); };
        pc.derivOverride = [&c](double t) { return curveDeriv(c, t); };
    }
    return pc;
}

namespace {

// The last three levels of de Casteljau's triangle give the point and both derivatives.
template <class V>
void casteljauJet(V* h, size_t n1, double mu, V& H, V& H1, V& H2) {
    const double n = static_cast<double>(n1 - 1);
    H = h[0];
    H1 = H2 = V(0.0);
    if (n1 < 2) return;
    for (size_t level = n1 - 1; level > 2; --level)
        for (size_t i = 0; i < level; ++i) h[i] += mu * (h[i + 1] - h[i]);
    if (n1 >= 3) {
        H2 = n * (n - 1) * (h[0] - 2.0 * h[1] + h[2]);
        for (size_t i = 0; i < 2; ++i) h[i] += mu * (h[i + 1] - h[i]);
    }
    H1 = n * (h[1] - h[0]);
    H = h[0] + mu * (h[1] - h[0]);
}

}  // namespace

Jet pieceJet(const MeasurePiece& pc, double mu) {
    const size_t n1 = pc.ctrl.size();
    if (n1 == 0) return Jet{Point(0.0), Point(0.0), Point(0.0)};
    const double s = 1.0 / (pc.t1 - pc.t0);
    Jet j;
    if (pc.weights.size() != n1) {
        std::array<Point, 32> small;
        std::vector<Point> big;
        Point* h = small.data();
        if (n1 > small.size()) {
            big.assign(pc.ctrl.begin(), pc.ctrl.end());
            h = big.data();
        } else {
            std::copy(pc.ctrl.begin(), pc.ctrl.end(), h);
        }
        casteljauJet(h, n1, mu, j.p, j.d1, j.d2);
    } else {
        // Homogeneous (w P, w): P = H / w, P' = (H' - w' P) / w, P'' = (H'' - 2 w' P' - w'' P) / w.
        std::vector<glm::dvec4> h(n1);
        for (size_t i = 0; i < n1; ++i) h[i] = glm::dvec4(pc.ctrl[i] * pc.weights[i], pc.weights[i]);
        glm::dvec4 H, H1, H2;
        casteljauJet(h.data(), n1, mu, H, H1, H2);
        j.p = Point(H) / H.w;
        j.d1 = (Point(H1) - H1.w * j.p) / H.w;
        j.d2 = (Point(H2) - 2.0 * H1.w * j.d1 - H2.w * j.p) / H.w;
    }
    if (mu == 0.0) j.p = pc.ctrl.front();  // the ends exactly
    if (mu == 1.0) j.p = pc.ctrl.back();
    j.d1 *= s;
    j.d2 *= s * s;
    return j;
}


double muOf(const MeasurePiece& p, double t) { return std::clamp((t - p.t0) / (p.t1 - p.t0), 0.0, 1.0); }
double tOf(const MeasurePiece& p, double mu) { return mu == 1.0 ? p.t1 : p.t0 + (p.t1 - p.t0) * mu; }

size_t pieceHolding(const PiecedCurve& pc, double t) {
    size_t lo = 0, hi = pc.count - 1;
    MeasurePiece p;
    while (lo < hi) {
        const size_t mid = (lo + hi) / 2;
        pc.piece(mid, p);
        if (p.t1 < t) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}

Point curvePointAt(const PiecedCurve& pc, double t) {
    if (pc.count == 0) return Point(0.0);
    if (pc.evalOverride) return pc.evalOverride(t);
    MeasurePiece p;
    pc.piece(pieceHolding(pc, t), p);
    return pieceJet(p, muOf(p, t)).p;
}

}  // namespace splinelab
