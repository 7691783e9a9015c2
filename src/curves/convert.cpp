// Conversions between kinds: the same shape in another kind where an exact one exists (degree reduction and
// elevation, the Hermite and Bezier-chain forms, Bezier knots and knots of multiplicity 3, the natural and
// Catmull-Rom forms of a chain checked piece by piece), with the reason where none exists; or the same points
// read as another kind.
#include <algorithm>
#include <cmath>

#include <string>

#include "curves/bezier.hpp"
#include "curves/curve.hpp"
#include "curves/hermite.hpp"
#include "curves/interpolate.hpp"
#include "curves/joint_modes.hpp"
#include "curves/kind_facts.hpp"
#include "curves/measure.hpp"
#include "curves/natural_cubic.hpp"
#include "curves/patches.hpp"

namespace splinelab {

namespace {

double pointScale(std::span<const Point> P) {
    double s = 0.0;
    for (const Point& p : P) s = std::max({s, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    return std::max(s, 1e-300);
}

bool nearZero(const Point& v, double scale, double rel = 1e-10) {
    return std::abs(v.x) <= rel * scale && std::abs(v.y) <= rel * scale && std::abs(v.z) <= rel * scale;
}

// A value, or the reason a user is shown for not having it (one line, no trailing period).
template <class T>
struct OrWhy {
    std::optional<T> value;
    std::string why;
};
template <class T>
OrWhy<T> because(std::string why) {
    return {std::nullopt, std::move(why)};
}

std::string article(CurveKind k) { return k == CurveKind::Hermite ? "a hermite curve" : "a " + std::string(kindName(k)); }
std::string thisOne(const Curve& c) { return "this " + std::string(kindName(c.kind)); }

bool rational(const Curve& c) {
    return c.kind == CurveKind::BSpline && !c.weights.empty() &&
           std::any_of(c.weights.begin(), c.weights.end(), [&](double w) { return w != c.weights.front(); });
}

// The curve's polynomial Bezier pieces. Weights that are all equal cancel (sum N w P / sum N w = sum N P): such a
// bspline is the same curve without them. A truly rational one has none.
OrWhy<std::vector<BezierPiece>> polynomialPieces(const Curve& c) {
    if (rational(c))
        return because<std::vector<BezierPiece>>("a rational bspline (NURBS: weights that differ) is not a polynomial curve, "
                                                 "and the target's pieces are polynomials");
    if (c.kind == CurveKind::BSpline && !c.weights.empty()) {
        Curve plain = c;
        plain.weights.clear();
        return {curveBezierPieces(plain), {}};
    }
    return {curveBezierPieces(c), {}};
}

// The single Bezier that the whole curve is, where it is one polynomial.
// target names the kind wanted in the reason ("a quadratic is one polynomial piece, and this hermite has 4 pieces").
OrWhy<std::vector<Point>> asSingleBezier(const Curve& c, CurveKind target = CurveKind::Bezier) {
    switch (c.kind) {
        case CurveKind::Bezier: return {c.points, {}};
        case CurveKind::Quadratic: {
            const auto b = quadraticToBezier(c.points[0], c.points[1], c.points[2]);
            return {std::vector<Point>(b.begin(), b.end()), {}};
        }
        case CurveKind::Parabola: {
            const auto p = parabolaThrough(c.points[0], c.points[1], c.points[2]);
            const Domain d = curveDomain(c);
            const auto b = parabolaToBezier(*p, d.t0, d.t1);
            return {std::vector<Point>(b.begin(), b.end()), {}};
        }
        case CurveKind::Polynomial: return {polynomialToBezier(c.points), {}};
        case CurveKind::BezierSpline:
        case CurveKind::Hermite:
        case CurveKind::BSpline:
        case CurveKind::NaturalCubic:
        case CurveKind::CatmullRom: break;
    }
    const size_t count = patchCount(c);
    if (count != 1)
        return because<std::vector<Point>>(article(target) + " is one polynomial piece, and " + thisOne(c) + " has " +
                                           std::to_string(count) + " pieces");
    auto pieces = polynomialPieces(c);
    if (!pieces.value) return {std::nullopt, pieces.why};
    return {pieces.value->front().ctrl, {}};
}

// Lowers the degree while the top forward difference vanishes (the curve is then exactly of lower degree).
std::vector<Point> reduceDegreeWhileExact(std::vector<Point> P, size_t minPoints) {
    const double scale = pointScale(P);
    while (P.size() > minPoints && P.size() > 2) {
        const size_t n = P.size() - 1;
        // n-th forward difference: sum (-1)^(n-i) C(n,i) P_i.
        Point d(0.0);
        for (size_t i = 0; i <= n; ++i)
            d += (((n - i) % 2) ? -1.0 : 1.0) * binomial(static_cast<int>(n), static_cast<int>(i)) * P[i];
        if (!nearZero(d, scale * std::pow(2.0, static_cast<double>(n)))) break;
        // P_i = (i/n) Q_{i-1} + (1 - i/n) Q_i; solve from both ends and meet in the middle for stability.
        std::vector<Point> Q(n);
        const double nd = static_cast<double>(n);
        Q[0] = P[0];
        Q[n - 1] = P[n];
        const size_t half = n / 2;
        for (size_t i = 1; i < half; ++i) Q[i] = (P[i] - (i / nd) * Q[i - 1]) / (1.0 - i / nd);
        for (size_t i = n - 1; i-- > half;) Q[i] = (P[i + 1] - (1.0 - (i + 1) / nd) * Q[i + 1]) / ((i + 1) / nd);
        if (half >= 1 && half < n - 1) Q[half] = (P[half] - (half / nd) * Q[half - 1]) / (1.0 - half / nd);
        P = std::move(Q);
    }
    return P;
}

std::vector<Point> elevateTo(std::vector<Point> P, size_t points) {
    while (P.size() < points) P = bezierElevate(P);
    return P;
}

// A cubic piece from Bezier control points: exactly reduced while above cubic, elevated below (the ends are kept
// bit for bit by both, so consecutive pieces still share their joint).
OrWhy<std::vector<Point>> asCubic(std::vector<Point> P, const Curve& c) {
    if (P.size() > 4) P = reduceDegreeWhileExact(std::move(P), 4);
    if (P.size() > 4)
        return because<std::vector<Point>>(thisOne(c) + " has a piece of degree " + std::to_string(P.size() - 1) +
                                           ", which cubic patches cannot hold");
    return {elevateTo(std::move(P), 4), {}};
}

// The curve as a chain of cubic Bezier patches (3k + 1 points, patch j on its j-th piece).
OrWhy<std::vector<Point>> asCubicChain(const Curve& c) {
    switch (c.kind) {
        case CurveKind::BezierSpline: return {c.points, {}};
        case CurveKind::Hermite: return {hermiteToBezierChain(c.points, curveTangents(c), c.closed), {}};
        case CurveKind::Bezier:
        case CurveKind::Quadratic:
        case CurveKind::Parabola:
        case CurveKind::Polynomial: {
            auto single = asSingleBezier(c);
            return asCubic(reduceDegreeWhileExact(std::move(*single.value), 2), c);
        }
        case CurveKind::BSpline:
        case CurveKind::NaturalCubic:
        case CurveKind::CatmullRom: break;
    }
    auto pieces = polynomialPieces(c);
    if (!pieces.value) return {std::nullopt, pieces.why};
    std::vector<Point> chain;
    for (const BezierPiece& piece : *pieces.value) {
        auto cubic = asCubic(piece.ctrl, c);
        if (!cubic.value) return cubic;
        chain.insert(chain.end(), cubic.value->begin() + (chain.empty() ? 0 : 1), cubic.value->end());
    }
    return {std::move(chain), {}};
}

Curve withPoints(const Curve& c, CurveKind kind, std::vector<Point> pts) {
    Curve r;
    r.name = c.name;
    r.kind = kind;
    r.dim = c.dim;
    r.hidden = c.hidden;
    r.points = std::move(pts);
    if (r.dim == 2)
        for (Point& p : r.points) p.z = 0.0;
    return r;
}

// Explicit tangents only where they differ from the default ones, so documents stay clean.
void setHermiteTangents(Curve& h, const std::vector<Point>& tangents) {
    const std::vector<Point> def = centralDifferenceTangents(h.points, h.closed);
    const double scale = pointScale(h.points) + pointScale(tangents);
    h.tangents.assign(h.points.size(), std::nullopt);
    bool any = false;
    for (size_t i = 0; i < tangents.size(); ++i)
        if (!nearZero(tangents[i] - def[i], scale, 1e-13)) {
            h.tangents[i] = tangents[i];
            if (h.dim == 2) h.tangents[i]->z = 0.0;
            any = true;
        }
    if (!any) h.tangents.clear();
}

// The knots of a chain (its joints) and whether it closes on itself with at least minClosed patches.
struct ChainKnots {
    std::vector<Point> knots;
    bool closed = false;
};
ChainKnots chainKnots(const std::vector<Point>& chain, size_t minClosed) {
    const size_t k = (chain.size() - 1) / 3;
    ChainKnots r;
    r.closed = k >= minClosed && chain.front() == chain.back();
    for (size_t i = 0; i < (r.closed ? k : k + 1); ++i) r.knots.push_back(chain[3 * i]);
    return r;
}

// Whether a candidate curve's cubic pieces are the chain's patches, to rounding (1e-11 of the chain's size: a
// candidate rebuilt from the chain's knots, such as a natural cubic's solve, reproduces it only to rounding).
bool reproducesChain(const std::vector<BezierPiece>& pieces, const std::vector<Point>& chain) {
    if (pieces.size() * 3 + 1 != chain.size()) return false;
    const double scale = pointScale(chain);
    for (size_t j = 0; j < pieces.size(); ++j) {
        if (pieces[j].ctrl.size() != 4) return false;
        for (size_t i = 0; i < 4; ++i)
            if (!nearZero(pieces[j].ctrl[i] - chain[3 * j + i], scale, 1e-11)) return false;
    }
    return true;
}

// A bezier-spline made from a smoother kind keeps that smoothness when it is edited: each joint's handle mode comes
// from the chain's continuity there, as measure reports it (one home): C1 symmetric, G1 smooth, otherwise corner.
// The chain's t is the source's (patch j on [j, j + 1] is its piece j), so these are the source's classes; a closing
// joint (closed: the chain's last point is its first) gets its class at both ends. The ends of an open chain have one
// handle each and stay corners.
void setJointModesFromContinuity(Curve& chain, bool closed) {
    const size_t k = (chain.points.size() - 1) / 3;
    PiecedCurve pc = piecedCurve(chain);
    pc.closed = closed;  // its closing knot is then measured, first
    const std::vector<JointContinuity> joints = curveJointContinuity(pc);
    if (joints.size() != (closed ? 1 : 0) + (k > 0 ? k - 1 : 0)) return;
    auto modeOf = [](const JointContinuity& j) { return jointModeForContinuity(j.parametric, j.geometric); };
    std::vector<JointMode> modes(k + 1, JointMode::Corner);
    const size_t first = closed ? 1 : 0;
    if (closed) modes[0] = modes[k] = modeOf(joints[0]);
    for (size_t i = 1; i < k; ++i) modes[i] = modeOf(joints[first + i - 1]);
    if (std::any_of(modes.begin(), modes.end(), [](JointMode m) { return m != JointMode::Corner; }))
        chain.jointModes = std::move(modes);
}

OrWhy<Curve> toHermite(const Curve& c) {
    const CurveKind target = CurveKind::Hermite;
    if (c.kind == CurveKind::Quadratic || c.kind == CurveKind::Parabola) {
        // Keep all three knots: two patches on mu in [0, 1/2] and [1/2, 1]; per patch the gradient is half of
        // dP/dmu. Cubic Hermite reproduces a quadratic exactly.
        const std::vector<Point> B = *asSingleBezier(c).value;
        const Point m = bezierEval(B, 0.5);
        const std::vector<Point> d = bezierDerivative(B);
        Curve r = withPoints(c, target, {B[0], m, B[2]});
        setHermiteTangents(r, {0.5 * bezierEval(d, 0.0), 0.5 * bezierEval(d, 0.5), 0.5 * bezierEval(d, 1.0)});
        return {r, {}};
    }
    if (c.kind == CurveKind::NaturalCubic) {  // the same knots, the spline's derivatives as explicit gradients
        Curve r = withPoints(c, target, c.points);
        r.closed = c.closed;
        setHermiteTangents(r, naturalCubicDerivatives(c.points, c.endTangents, c.closed));
        return {r, {}};
    }
    if (c.kind == CurveKind::CatmullRom && c.alpha == 0.0) {  // uniform: hermite's central differences exactly
        Curve r = withPoints(c, target, c.points);
        r.closed = c.closed;
        return {r, {}};
    }
    auto chain = asCubicChain(c);
    if (!chain.value) return {std::nullopt, chain.why};
    auto h = bezierChainToHermite(*chain.value, c.kind == CurveKind::CatmullRom ? 1e-12 : 1e-9);
    if (!h) {
        if (c.kind == CurveKind::CatmullRom)
            return because<Curve>("a catmull-rom with alpha > 0 has a derivative in t that jumps at its knots, which one "
                                  "gradient per knot cannot hold (alpha 0 converts exactly)");
        return because<Curve>(thisOne(c) + "'s derivative jumps at a joint, which one gradient per knot cannot hold");
    }
    Curve r = withPoints(c, target, std::move(h->knots));
    r.closed = h->closed;
    setHermiteTangents(r, h->tangents);
    return {r, {}};
}

OrWhy<Curve> toBSpline(const Curve& c) {
    const CurveKind target = CurveKind::BSpline;
    // One polynomial: one segment with Bezier knots, on the curve's own domain so that t is kept too.
    const bool onePolynomial = c.kind == CurveKind::Bezier || c.kind == CurveKind::Quadratic ||
                               c.kind == CurveKind::Parabola || c.kind == CurveKind::Polynomial;
    if (onePolynomial || patchCount(c) == 1) {
        auto single = asSingleBezier(c, target);
        if (!single.value) return {std::nullopt, single.why};
        std::vector<Point> P = std::move(*single.value);
        if (P.size() > static_cast<size_t>(kMaxBSplineDegree) + 1) P = reduceDegreeWhileExact(std::move(P), kMaxBSplineDegree + 1);
        if (P.size() > static_cast<size_t>(kMaxBSplineDegree) + 1)
            return because<Curve>(thisOne(c) + " is of degree " + std::to_string(P.size() - 1) +
                                  ", above a bspline's highest (" + std::to_string(kMaxBSplineDegree) + ")");
        Curve r = withPoints(c, target, std::move(P));
        r.degree = static_cast<int>(r.points.size()) - 1;
        const Domain d = curveDomain(c);
        if (d.t0 != 0.0 || d.t1 != 1.0) {
            r.knots.assign(r.points.size(), d.t0);
            r.knots.resize(2 * r.points.size(), d.t1);
        }
        return {r, {}};
    }
    auto chain = asCubicChain(c);
    if (!chain.value) return {std::nullopt, chain.why};
    const size_t k = (chain.value->size() - 1) / 3;
    // A closed chain that is C2 with unit steps (a closed natural cubic, a periodic B-spline's own chain) is the
    // periodic uniform cubic B-spline: segment j's inner Bezier points are 1/3 and 2/3 along the leg P_(j+1) P_(j+2),
    // so P_(j+1) = 2 b1 - b2. Kept only when its pieces are the chain's.
    if (k >= 4 && chain.value->front() == chain.value->back()) {
        std::vector<Point> P(k);
        for (size_t j = 0; j < k; ++j) P[(j + 1) % k] = 2.0 * (*chain.value)[3 * j + 1] - (*chain.value)[3 * j + 2];
        Curve periodic = withPoints(c, target, std::move(P));
        periodic.closed = true;
        if (!curveProblem(periodic) && reproducesChain(curveBezierPieces(periodic), *chain.value)) return {periodic, {}};
    }
    // A chain of k cubics: degree 3, every joint a knot of multiplicity 3 (the curve is then only C0 there, as a
    // chain may be), so that each span's Bezier points are the chain's own.
    Curve r = withPoints(c, target, std::move(*chain.value));
    r.degree = 3;
    r.knots.assign(4, 0.0);
    for (size_t j = 1; j < k; ++j) r.knots.insert(r.knots.end(), 3, static_cast<double>(j));
    r.knots.insert(r.knots.end(), 4, static_cast<double>(k));
    return {r, {}};
}

OrWhy<Curve> toNaturalCubic(const Curve& c) {
    auto chain = asCubicChain(c);
    if (!chain.value) return {std::nullopt, chain.why};
    const std::vector<Point>& B = *chain.value;
    const ChainKnots ck = chainKnots(B, 3);
    Curve r = withPoints(c, CurveKind::NaturalCubic, ck.knots);
    r.closed = ck.closed;
    if (!ck.closed) {
        // Natural where the second derivative vanishes, else clamped to the chain's end derivative.
        const size_t e = B.size() - 1;
        const double scale = pointScale(B);
        if (!nearZero(B[0] - 2.0 * B[1] + B[2], scale, 1e-12)) r.endTangents[0] = 3.0 * (B[1] - B[0]);
        if (!nearZero(B[e] - 2.0 * B[e - 1] + B[e - 2], scale, 1e-12)) r.endTangents[1] = 3.0 * (B[e] - B[e - 1]);
    }
    if (!curveProblem(r) && reproducesChain(curveBezierPieces(r), B)) return {r, {}};
    return because<Curve>(thisOne(c) + " is not C2 at every joint with unit steps in t, as a natural-cubic is");
}

OrWhy<Curve> toCatmullRom(const Curve& c) {
    auto chain = asCubicChain(c);
    if (!chain.value) return {std::nullopt, chain.why};
    const ChainKnots ck = chainKnots(*chain.value, 3);
    for (const double alpha : {0.0, 0.5, 1.0}) {
        Curve r = withPoints(c, CurveKind::CatmullRom, ck.knots);
        r.closed = ck.closed;
        r.alpha = alpha;
        if (!curveProblem(r) && reproducesChain(curveBezierPieces(r), *chain.value)) return {r, {}};
    }
    return because<Curve>(thisOne(c) + "'s handles are not a uniform, centripetal or chordal Catmull-Rom's through its joints");
}

OrWhy<Curve> convert(const Curve& c, CurveKind target) {
    switch (target) {
        case CurveKind::Bezier: {
            auto single = asSingleBezier(c);
            if (!single.value) return {std::nullopt, single.why};
            return {withPoints(c, target, reduceDegreeWhileExact(std::move(*single.value), 2)), {}};
        }
        case CurveKind::Polynomial: {
            auto single = asSingleBezier(c, target);
            if (!single.value) return {std::nullopt, single.why};
            return {withPoints(c, target, bezierToPolynomialKnots(reduceDegreeWhileExact(std::move(*single.value), 2))), {}};
        }
        case CurveKind::Quadratic:
        case CurveKind::Parabola: {
            auto single = asSingleBezier(c, target);
            if (!single.value) return {std::nullopt, single.why};
            std::vector<Point> P = elevateTo(reduceDegreeWhileExact(std::move(*single.value), 3), 3);
            if (P.size() != 3)
                return because<Curve>(article(target) + " is of degree 2, and " + thisOne(c) + " is of degree " +
                                      std::to_string(P.size() - 1));
            if (target == CurveKind::Parabola) {
                // y must be a function of x: x linear in mu and not constant.
                const double scale = pointScale(P);
                if (c.dim != 2) return because<Curve>("a parabola y = f(x) is 2D, and " + thisOne(c) + " is 3D");
                if (std::abs(P[1].x - 0.5 * (P[0].x + P[2].x)) > 1e-12 * scale || P[0].x == P[2].x)
                    return because<Curve>("a parabola is y = f(x) with x moving evenly, and " + thisOne(c) + "'s x does not");
            }
            const auto q = bezierToQuadratic({P[0], P[1], P[2]});
            return {withPoints(c, target, {q[0], q[1], q[2]}), {}};
        }
        case CurveKind::BezierSpline: {
            auto chain = asCubicChain(c);
            if (!chain.value) return {std::nullopt, chain.why};
            Curve r = withPoints(c, target, std::move(*chain.value));
            setJointModesFromContinuity(r, c.closed && r.points.front() == r.points.back());
            return {r, {}};
        }
        case CurveKind::Hermite: return toHermite(c);
        case CurveKind::BSpline: return toBSpline(c);
        case CurveKind::NaturalCubic: return toNaturalCubic(c);
        case CurveKind::CatmullRom: return toCatmullRom(c);
    }
    return because<Curve>("unknown kind");
}

}  // namespace

ShapeConversion convertKeepingShape(const Curve& c, CurveKind target) {
    if (auto problem = curveProblem(c)) return {std::nullopt, "the curve is not valid: " + *problem};
    if (target == c.kind) return {c, {}};
    OrWhy<Curve> r = convert(c, target);
    if (!r.value) return {std::nullopt, "cannot keep the shape as " + article(target) + ": " + r.why};
    if (auto problem = curveProblem(*r.value))
        return {std::nullopt, "cannot keep the shape as " + article(target) + ": the result would not be valid (" + *problem + ")"};
    return {std::move(r.value), {}};
}

std::optional<Curve> convertKeepShape(const Curve& c, CurveKind target) { return convertKeepingShape(c, target).curve; }

KeptPoints reinterpretKeepingPoints(const Curve& c, CurveKind target) {
    std::vector<Point> pts = c.points;
    size_t added = 0;
    // A point short: the last leg's end moves halfway along it and the old end is appended again, so the k-th
    // point added lies at 1 - 2^-k of the last leg (1/2, 3/4, ...), the old last point stays last.
    auto midpointAppend = [&pts, &added]() {
        if (pts.empty()) pts.push_back(Point(0.0));
        if (pts.size() == 1) pts.push_back(pts[0] + Point(1.0, 0.0, 0.0));
        const Point a = pts[pts.size() - 2], b = pts.back();
        pts.back() = 0.5 * (a + b);
        pts.push_back(b);
        ++added;
    };
    // The target's count rule: points appended up to the first count it allows, or evenly kept down to its most
    // (the ends and, of three, the middle one).
    std::string dropped;
    const PointCount& count = kindFacts(target).count;
    const size_t least = target == CurveKind::BSpline ? 4 : count.min;  // a bspline's degree 3 needs 4
    while (pts.size() < least || (!count.allows(pts.size()) && (count.max == 0 || pts.size() < count.max)))
        midpointAppend();
    if (count.max >= 2 && pts.size() > count.max) {
        const size_t n = pts.size(), keep = count.max;
        std::vector<Point> kept;
        dropped = "kept";
        for (size_t i = 0; i < keep; ++i) {
            const size_t at = (2 * i * (n - 1) + keep - 1) / (2 * (keep - 1));
            kept.push_back(pts[at]);
            dropped += (i == 0 ? " P" : i + 1 == keep ? " and P" : ", P") + std::to_string(at);
        }
        dropped += " of the " + std::to_string(n) + " points (" + article(target) + " has " + std::to_string(keep) + ")";
        pts = std::move(kept);
    }
    KeptPoints r{withPoints(c, target, std::move(pts)), std::move(dropped)};
    if (target == CurveKind::Parabola) r.curve.dim = 2;
    if (target == CurveKind::Parabola)
        for (Point& p : r.curve.points) p.z = 0.0;
    const size_t n = c.points.size();
    if (added > 0 && n >= 2) {
        std::string at;
        for (size_t k = 1; k <= added; ++k) {
            at += k == 1 ? "" : (k == added ? " and " : ", ");
            at += std::to_string((size_t(1) << k) - 1) + "/" + std::to_string(size_t(1) << k);
        }
        const std::string from = 'P' + std::to_string(n - 2), to = 'P' + std::to_string(n - 1);
        r.change = "added " + std::to_string(added) + (added == 1 ? " point" : " points") + " on the last leg, " + from +
                   " to " + to + ", at " + at + " of the way (" + to + " is now P" + std::to_string(n - 1 + added) + ")";
    } else if (added > 0) {
        r.change = "added " + std::to_string(r.curve.points.size() - n) + " points to a curve of " + std::to_string(n);
    }
    return r;
}

Curve reinterpretKeepPoints(const Curve& c, CurveKind target) { return reinterpretKeepingPoints(c, target).curve; }

}  // namespace splinelab
