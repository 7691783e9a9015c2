// Measurements of a curve from its exact Bezier pieces: nothing here samples where an exact root can be found.
#include "curves/measure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "curves/bernstein_poly.hpp"
#include "curves/bezier.hpp"

namespace splinelab {

namespace {

double norm(const Point& v) { return std::sqrt(glm::dot(v, v)); }

// A scalar polynomial of a piece with a bound on its terms' magnitudes, so that "zero up to rounding" is decidable.
struct Tracked {
    BernsteinPoly v, m;
};
Tracked coordinate(const MeasurePiece& p, int axis, bool homogeneousW = false) {
    Tracked t;
    const bool rational = p.weights.size() == p.ctrl.size();
    for (size_t i = 0; i < p.ctrl.size(); ++i) {
        const double w = rational ? p.weights[i] : 1.0;
        // Relative to the first point (derivatives do not change), so that rounding is judged against the curve's
        // size, not its distance from the origin.
        const double x = homogeneousW ? w : (p.ctrl[i][axis] - p.ctrl[0][axis]) * w;
        t.v.push_back(x);
        t.m.push_back(std::abs(x));
    }
    return t;
}
Tracked deriv(const Tracked& a) {
    Tracked d{bernsteinDerivative(a.v), {}};
    const double n = static_cast<double>(a.m.size()) - 1;
    d.m.assign(d.v.size(), 0.0);
    for (size_t i = 0; i + 1 < a.m.size(); ++i) d.m[i] = n * (a.m[i] + a.m[i + 1]);
    return d;
}
Tracked mul(const Tracked& a, const Tracked& b) { return {bernsteinProduct(a.v, b.v), bernsteinProduct(a.m, b.m)}; }
Tracked sub(const Tracked& a, const Tracked& b) {
    Tracked r{bernsteinDifference(a.v, b.v), bernsteinElevateTo(a.m, std::max(a.m.size(), b.m.size()) - 1)};
    const BernsteinPoly bm = bernsteinElevateTo(b.m, r.m.size() - 1);
    for (size_t i = 0; i < r.m.size(); ++i) r.m[i] += bm[i];
    return r;
}
Tracked add(const Tracked& a, const Tracked& b) {
    Tracked nb = b;
    for (double& x : nb.v) x = -x;
    return sub(a, nb);
}
bool isZero(const Tracked& t, double rel) {
    double v = 0, m = 0;
    for (double x : t.v) v = std::max(v, std::abs(x));
    for (double x : t.m) m = std::max(m, x);
    return v <= rel * m;
}

// The numerator of d(coordinate)/dmu: X' for a polynomial piece, X' W - X W' for a rational one (W > 0, so the
// sign is the derivative's).
Tracked coordinateSlope(const MeasurePiece& p, int axis) {
    const Tracked x = coordinate(p, axis);
    if (p.weights.size() != p.ctrl.size()) return deriv(x);
    const Tracked w = coordinate(p, 0, true);
    return sub(mul(deriv(x), w), mul(x, deriv(w)));
}

// The sign of the signed curvature of a 2D piece: x'y'' - y'x'' (polynomial), det(H, H', H'') (rational).
Tracked curvatureSign(const MeasurePiece& p) {
    const size_t n1 = p.ctrl.size();
    if (p.weights.size() != n1) {
        // Directly: the product of the derivative's and the second derivative's Bernstein forms, crossed.
        if (n1 < 3) return {{0.0}, {0.0}};
        const int n = static_cast<int>(n1) - 1;
        // d2's terms' sizes, bm, are those of the differences before they cancel: a straight piece with evenly
        // spaced points has d2 = 0 up to rounding, and its C' x C'' must be judged against d1 x (that rounding's
        // scale), not against the rounding itself.
        std::vector<Point> d1(n1 - 1), d2(n1 - 2), bm(n1 - 2);
        for (size_t i = 0; i + 1 < n1; ++i) d1[i] = double(n) * (p.ctrl[i + 1] - p.ctrl[i]);
        for (size_t i = 0; i + 1 < d1.size(); ++i) {
            d2[i] = double(n - 1) * (d1[i + 1] - d1[i]);
            bm[i] = double(n - 1) * (glm::abs(d1[i + 1]) + glm::abs(d1[i]));
        }
        Tracked t{BernsteinPoly(static_cast<size_t>(2 * n - 2), 0.0), BernsteinPoly(static_cast<size_t>(2 * n - 2), 0.0)};
        for (int i = 0; i <= n - 1; ++i)
            for (int j = 0; j <= n - 2; ++j) {
                const Point& a = d1[static_cast<size_t>(i)];
                const Point& b = d2[static_cast<size_t>(j)];
                const Point& bs = bm[static_cast<size_t>(j)];
                const double c = binomial(n - 1, i) * binomial(n - 2, j);
                t.v[static_cast<size_t>(i + j)] += c * (a.x * b.y - a.y * b.x);
                t.m[static_cast<size_t>(i + j)] += c * (std::abs(a.x) * bs.y + std::abs(a.y) * bs.x);
            }
        for (int k = 0; k <= 2 * n - 3; ++k) {
            t.v[static_cast<size_t>(k)] /= binomial(2 * n - 3, k);
            t.m[static_cast<size_t>(k)] /= binomial(2 * n - 3, k);
        }
        return t;
    }
    const Tracked x = coordinate(p, 0), y = coordinate(p, 1);
    const Tracked x1 = deriv(x), y1 = deriv(y), x2 = deriv(x1), y2 = deriv(y1);
    const Tracked planar = sub(mul(x1, y2), mul(y1, x2));
    if (p.weights.size() != p.ctrl.size()) return planar;
    const Tracked w = coordinate(p, 0, true), w1 = deriv(w), w2 = deriv(w1);
    const Tracked a = mul(x, sub(mul(y1, w2), mul(w1, y2)));
    const Tracked b = mul(y, sub(mul(x1, w2), mul(w1, x2)));
    return add(sub(a, b), mul(w, planar));
}

// Parameters strictly inside the domain where the piece-wise scalar f changes sign: at a root inside a piece, or at
// a boundary between pieces whose one-sided signs differ. Pieces where f is zero up to rounding break the chain.
struct SignChange {
    double t;
    bool fromPositive;  // + to - (a maximum of the integral), or - to +
};
template <class F>
std::vector<SignChange> signChanges(const PiecedCurve& pc, F f, double zeroRel) {
    std::vector<SignChange> out;
    MeasurePiece p;
    int prev = 0;
    for (size_t i = 0; i < pc.count; ++i) {
        pc.piece(i, p);
        const Tracked g = f(p);
        if (isZero(g, zeroRel)) {
            prev = 0;
            continue;
        }
        std::vector<double> roots;
        for (double r : bernsteinRoots(g.v))
            if (r > 0.0 && r < 1.0) roots.push_back(r);
        std::vector<int> signs;
        for (size_t k = 0; k <= roots.size(); ++k) {
            const double a = k == 0 ? 0.0 : roots[k - 1], b = k == roots.size() ? 1.0 : roots[k];
            const double v = bernsteinValue(g.v, 0.5 * (a + b));
            signs.push_back(v > 0 ? 1 : (v < 0 ? -1 : 0));
        }
        if (i > 0 && prev * signs.front() < 0) out.push_back({p.t0, prev > 0});
        for (size_t k = 0; k < roots.size(); ++k)
            if (signs[k] * signs[k + 1] < 0) out.push_back({tOf(p, roots[k]), signs[k] > 0});
        prev = signs.back();
    }
    return out;
}

Point pointAt(const PiecedCurve& pc, const MeasurePiece& p, double mu) {
    return pc.evalOverride ? pc.evalOverride(tOf(p, mu)) : pieceJet(p, mu).p;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Bounds, extrema, inflections

namespace {

// A coordinate derivative whose terms cancel to this fraction of their size is zero (the coordinate is constant).
constexpr double kSlopeZeroRel = 1e-13;
// C' x C'' cancels more (products of differences): below this fraction of its terms the piece is straight.
constexpr double kTurnZeroRel = 1e-10;

}  // namespace

Bounds3 curveBounds(const PiecedCurve& pc) {
    Bounds3 b;
    if (pc.count == 0) return b;
    b.min = Point(INFINITY);
    b.max = Point(-INFINITY);
    auto take = [&](const Point& p) {
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    };
    MeasurePiece p;
    for (size_t i = 0; i < pc.count; ++i) {
        pc.piece(i, p);
        take(p.ctrl.front());
        take(p.ctrl.back());
        for (int axis = 0; axis < pc.dim; ++axis) {
            const Tracked s = coordinateSlope(p, axis);
            if (isZero(s, kSlopeZeroRel)) continue;
            for (double r : bernsteinRoots(s.v)) take(pointAt(pc, p, r));
        }
    }
    if (pc.dim == 2) b.min.z = b.max.z = 0.0;
    return b;
}

std::vector<Extremum> curveExtrema(const PiecedCurve& pc) {
    std::vector<Extremum> out;
    MeasurePiece p;
    for (int axis = 0; axis < pc.dim; ++axis)
        for (const SignChange& s : signChanges(pc, [axis](const MeasurePiece& q) { return coordinateSlope(q, axis); }, kSlopeZeroRel))
            out.push_back({s.t, axis, s.fromPositive, Point(0.0)});
    for (Extremum& e : out) e.point = curvePointAt(pc, e.t);
    std::sort(out.begin(), out.end(), [](const Extremum& a, const Extremum& b) {
        return a.t != b.t ? a.t < b.t : a.axis < b.axis;
    });
    return out;
}

std::vector<Inflection> curveInflections(const PiecedCurve& pc) {
    std::vector<Inflection> out;
    if (pc.dim != 2) return out;
    // The curve as runs of one sign of C' x C'' in t, with gaps where it has none: a straight piece (zero up to
    // rounding), or a sliver between a piece's end where C' x C'' is zero up to rounding (a natural cubic's end)
    // and a root beside it, whose sign is the rounding's. An inflection is where a run follows a run of the other
    // sign: at the root or joint between them, or inside the gap between them (at its joint when it is only the
    // slivers beside one joint; otherwise at its middle). Nothing before the first run or after the last: never
    // at the domain's ends.
    int sign = 0;          // of the last run, 0 before the first
    double runEnd = 0;     // where the last run ended
    bool gapStraight = false;
    double gapJoint = NAN;  // the joint a gap starts at, NaN when none
    MeasurePiece p;
    for (size_t i = 0; i < pc.count; ++i) {
        pc.piece(i, p);
        if (i > 0 && sign != 0 && std::isnan(gapJoint)) gapJoint = p.t0;  // a gap that starts here has this joint
        const Tracked g = curvatureSign(p);
        if (isZero(g, kTurnZeroRel)) {
            gapStraight = true;
            continue;
        }
        double m = 0;
        for (double x : g.m) m = std::max(m, x);
        const double endZero = kTurnZeroRel * m;
        std::vector<double> cuts{0.0};
        for (double r : bernsteinRoots(g.v))
            if (r > 0.0 && r < 1.0) cuts.push_back(r);
        cuts.push_back(1.0);
        for (size_t k = 0; k + 1 < cuts.size(); ++k) {
            const double a = cuts[k], b = cuts[k + 1];
            const double v = bernsteinValue(g.v, 0.5 * (a + b));
            const bool sliver = (k == 0 && std::abs(g.v.front()) <= endZero && std::abs(v) <= endZero) ||
                                (k + 2 == cuts.size() && std::abs(g.v.back()) <= endZero && std::abs(v) <= endZero);
            if (v == 0.0 || sliver) continue;
            const int s = v > 0 ? 1 : -1;
            const double ta = tOf(p, a);
            if (sign != 0 && s != sign) {
                const double t = runEnd >= ta ? ta : (!std::isnan(gapJoint) && !gapStraight ? gapJoint : 0.5 * (runEnd + ta));
                out.push_back({t, curvePointAt(pc, t)});
            }
            sign = s;
            runEnd = tOf(p, b);
            gapStraight = false;
            gapJoint = NAN;
        }
    }
    return out;
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Joints

namespace {

// The one-sided unit tangent at an end of a piece: the direction of travel, from the first control point that
// differs from the end (the leading term of C(mu) - C(end) is along it, also for rational pieces).
Point endTangent(const MeasurePiece& p, bool atStart, double tiny) {
    const size_t n = p.ctrl.size();
    for (size_t k = 1; k < n; ++k) {
        const Point d = atStart ? p.ctrl[k] - p.ctrl[0] : p.ctrl[n - 1] - p.ctrl[n - 1 - k];
        const double l = norm(d);
        if (l > tiny) return d / l;
    }
    return Point(0.0);
}

Point curvatureVector(const Jet& j) {
    const double v2 = glm::dot(j.d1, j.d1);
    if (v2 == 0.0) return Point(NAN);
    return (j.d2 - (glm::dot(j.d2, j.d1) / v2) * j.d1) / v2;
}

// The derivatives d^k C / dt^k, k = 0 .. order, at one end of a piece, each with a bound on the size of its terms
// (so that "equal up to rounding" is decidable at every order): the k-th differences of the control points,
// times n! / (n - k)! / h^k; a rational piece through its homogeneous form H = (w P, w) and Leibniz's rule,
// C^(k) = (H^(k) - sum_{i=1..k} C(k, i) w^(i) C^(k-i)) / w. Orders above the degree are zero.
struct EndDerivatives {
    std::vector<Point> d;
    std::vector<double> bound;
};
EndDerivatives endDerivatives(const MeasurePiece& p, bool atStart, int order) {
    const size_t n1 = p.ctrl.size();
    const bool rational = p.weights.size() == n1;
    const double h = p.t1 - p.t0;
    const Point ref = atStart ? p.ctrl.front() : p.ctrl.back();
    std::vector<glm::dvec4> q(n1);
    double radius = 0;
    for (size_t i = 0; i < n1; ++i) {
        const double w = rational ? p.weights[i] : 1.0;
        q[i] = glm::dvec4((p.ctrl[i] - ref) * w, w);  // relative to the end: rounding judged against the piece's size
        radius = std::max(radius, norm(p.ctrl[i] - ref));
    }
    std::vector<glm::dvec4> hom{atStart ? q.front() : q.back()};
    std::vector<double> bound{radius};
    for (int k = 1; k <= order; ++k) {
        const double f = static_cast<double>(static_cast<int>(n1) - k) / h;  // (n - k + 1) / h
        for (size_t i = 0; i + 1 < q.size(); ++i) q[i] = f * (q[i + 1] - q[i]);
        if (!q.empty()) q.pop_back();
        hom.push_back(q.empty() ? glm::dvec4(0.0) : (atStart ? q.front() : q.back()));
        bound.push_back(2.0 * std::abs(f) * bound.back());
    }
    EndDerivatives e;
    for (int k = 0; k <= order; ++k) {
        Point c = Point(hom[static_cast<size_t>(k)]);
        for (int i = 1; i <= k; ++i) c -= binomial(k, i) * hom[static_cast<size_t>(i)].w * e.d[static_cast<size_t>(k - i)];
        e.d.push_back(c / hom[0].w);
        e.bound.push_back(std::max(bound[static_cast<size_t>(k)], norm(e.d.back())));
    }
    e.d[0] += ref;
    return e;
}

// Above C2: the highest order k up to the pieces' degree at which the one-sided derivatives still agree, each to
// kJointRelTol of the larger bound on its terms (derivatives of order k scale as 1 / h^k: one absolute tolerance
// cannot serve every order).
int parametricOrderAboveTwo(const MeasurePiece& left, const MeasurePiece& right) {
    const int degree = static_cast<int>(std::max(left.ctrl.size(), right.ctrl.size())) - 1;
    if (degree <= 2) return 2;
    const EndDerivatives l = endDerivatives(left, false, degree), r = endDerivatives(right, true, degree);
    int k = 2;
    while (k < degree) {
        const size_t next = static_cast<size_t>(k + 1);
        if (!(norm(l.d[next] - r.d[next]) <= kJointRelTol * std::max(l.bound[next], r.bound[next]))) break;
        ++k;
    }
    return k;
}

JointContinuity classify(const MeasurePiece& left, const MeasurePiece& right, double t, double diag) {
    const Jet l = pieceJet(left, 1.0), r = pieceJet(right, 0.0);
    const double tol = kJointRelTol * diag;
    JointContinuity j{t, r.p, -1, -1};
    if (norm(l.p - r.p) > tol) return j;
    j.parametric = 0;
    if (norm(l.d1 - r.d1) <= tol) {
        j.parametric = 1;
        if (norm(l.d2 - r.d2) <= tol) j.parametric = parametricOrderAboveTwo(left, right);
    }
    j.geometric = 0;
    const Point tl = endTangent(left, false, 1e-14 * diag), tr = endTangent(right, true, 1e-14 * diag);
    if (norm(tl) > 0 && norm(tr) > 0 && norm(tl - tr) <= kJointRelTol) {
        j.geometric = 1;
        const Point kl = curvatureVector(l), kr = curvatureVector(r);
        const double size = std::max(norm(kl), norm(kr));
        // A curvature of 1e-12 of the curve's size's reciprocal is none: straight pieces agree at G2.
        if (norm(kl - kr) <= std::max(kJointRelTol * size, 1e-12 / std::max(diag, 1e-300))) j.geometric = 2;
    }
    // Ck at a point of non-zero speed is Gk (the arc-length parametrisation is as smooth); G2 says the speed is
    // not zero there, so above 2 the geometric class is the parametric one.
    if (j.geometric == 2 && j.parametric > 2) j.geometric = j.parametric;
    return j;
}

double diagonal(const Bounds3& b) { return norm(b.max - b.min); }

}  // namespace

std::string continuityName(int parametric) { return parametric >= 0 ? 'C' + std::to_string(parametric) : "none"; }
std::string geometricName(int geometric) { return geometric >= 0 ? 'G' + std::to_string(geometric) : "none"; }

std::vector<JointContinuity> curveJointContinuity(const PiecedCurve& pc) {
    std::vector<JointContinuity> out;
    if (pc.count == 0) return out;
    const double diag = std::max(diagonal(curveBounds(pc)), 1e-300);
    MeasurePiece first, prev, cur;
    pc.piece(0, first);
    if (pc.closed) {
        pc.piece(pc.count - 1, prev);
        out.push_back(classify(prev, first, first.t0, diag));
    }
    if (!pc.jointed) return out;
    prev = first;
    for (size_t i = 1; i < pc.count; ++i) {
        pc.piece(i, cur);
        out.push_back(classify(prev, cur, cur.t0, diag));
        std::swap(prev, cur);
    }
    return out;
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Curvature

namespace {

double curvatureOf(const Jet& j) {
    const double v = norm(j.d1);
    return norm(glm::cross(j.d1, j.d2)) / (v * v * v);
}

}  // namespace

std::optional<CurvatureMax> curveMaxCurvature(const PiecedCurve& pc) {
    if (pc.count == 0) return std::nullopt;
    const double diag = std::max(diagonal(curveBounds(pc)), 1e-300);
    struct Candidate {
        double value;
        size_t piece;
        double lo, mid, hi;  // in mu
    };
    std::vector<Candidate> cands;
    MeasurePiece p;
    for (size_t i = 0; i < pc.count; ++i) {
        pc.piece(i, p);
        const int kSamples = std::max(16, 4 * static_cast<int>(p.ctrl.size() - 1));
        // Zero speed (to 1e-9 of the size per piece): a cusp, or a degenerate end where a handle sits on its knot.
        const double zeroSpeed = 1e-9 * diag / (p.t1 - p.t0);
        std::vector<double> mus;
        for (int k = 0; k <= kSamples; ++k) mus.push_back(static_cast<double>(k) / kSamples);
        // Where the speed is stationary (C'.C'' = 0): the minima of the speed, near which a sharp turn peaks.
        if (p.weights.empty()) {
            Tracked dot;
            for (int a = 0; a < pc.dim; ++a) {
                const Tracked d1 = deriv(coordinate(p, a)), term = mul(d1, deriv(d1));
                dot = a == 0 ? term : add(dot, term);
            }
            if (!isZero(dot, kTurnZeroRel))
                for (double r : bernsteinRoots(dot.v)) mus.push_back(r);
        }
        std::sort(mus.begin(), mus.end());
        std::vector<double> kappa;
        for (double mu : mus) {
            const Jet j = pieceJet(p, mu);
            if (norm(j.d1) <= zeroSpeed) return std::nullopt;
            kappa.push_back(curvatureOf(j));
        }
        for (size_t k = 0; k < mus.size(); ++k) {
            const bool leftOk = k == 0 || kappa[k] >= kappa[k - 1];
            const bool rightOk = k + 1 == mus.size() || kappa[k] >= kappa[k + 1];
            if (leftOk && rightOk)
                cands.push_back({kappa[k], i, k == 0 ? mus[k] : mus[k - 1], mus[k],
                                 k + 1 == mus.size() ? mus[k] : mus[k + 1]});
        }
    }
    // Refine the largest candidates only: the maximum is among them, and a million-patch chain has a million.
    constexpr size_t kRefined = 64;
    if (cands.size() > kRefined) {
        std::nth_element(cands.begin(), cands.begin() + kRefined, cands.end(),
                         [](const Candidate& a, const Candidate& b) { return a.value > b.value; });
        cands.resize(kRefined);
    }
    CurvatureMax best{-1.0, 0.0};
    for (const Candidate& c : cands) {
        pc.piece(c.piece, p);
        auto k = [&](double mu) { return curvatureOf(pieceJet(p, mu)); };
        double lo = c.lo, hi = c.hi, bestMu = c.mid, bestK = c.value;
        if (hi > lo) {
            // Golden section on [lo, hi]; the sample itself stays a candidate.
            const double g = 0.5 * (std::sqrt(5.0) - 1.0);
            double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = k(x1), f2 = k(x2);
            for (int it = 0; it < 80 && hi - lo > 1e-15; ++it) {
                if (f1 > f2) {
                    hi = x2;
                    x2 = x1;
                    f2 = f1;
                    x1 = hi - g * (hi - lo);
                    f1 = k(x1);
                } else {
                    lo = x1;
                    x1 = x2;
                    f1 = f2;
                    x2 = lo + g * (hi - lo);
                    f2 = k(x2);
                }
            }
            const double mu = 0.5 * (lo + hi), f = k(mu);
            if (f > bestK) {
                bestK = f;
                bestMu = mu;
            }
        }
        const double t = tOf(p, bestMu);
        if (bestK > best.curvature || (bestK == best.curvature && t < best.t)) best = {bestK, t};
    }
    return best;
}

double signedPlanarCurvature(const Jet& j) {
    const double v2 = j.d1.x * j.d1.x + j.d1.y * j.d1.y;
    if (v2 == 0.0) return NAN;
    return (j.d1.x * j.d2.y - j.d1.y * j.d2.x) / (v2 * std::sqrt(v2));
}

std::vector<CurvatureSample> curvatureCombSamples(const PiecedCurve& pc, int perPiece, size_t maxSamples) {
    std::vector<CurvatureSample> out;
    if (pc.count == 0 || perPiece < 1 || maxSamples < 2) return out;
    MeasurePiece p;
    auto add = [&](double mu, size_t run) {
        const Jet j = pieceJet(p, mu);
        const double k = signedPlanarCurvature(j);
        if (!std::isfinite(k)) return;
        const double v = std::hypot(j.d1.x, j.d1.y);
        out.push_back({tOf(p, mu), pc.evalOverride ? pc.evalOverride(tOf(p, mu)) : j.p, Point(-j.d1.y / v, j.d1.x / v, 0.0), k,
                       run});
    };
    const size_t per = static_cast<size_t>(perPiece);
    if (pc.count <= maxSamples / (per + 1)) {
        for (size_t i = 0; i < pc.count; ++i) {
            pc.piece(i, p);
            for (size_t k = 0; k <= per; ++k) add(static_cast<double>(k) / static_cast<double>(per), i);
        }
        return out;
    }
    MeasurePiece first, last;
    pc.piece(0, first);
    pc.piece(pc.count - 1, last);
    const double t0 = first.t0, t1 = last.t1;
    for (size_t k = 0; k < maxSamples; ++k) {
        const double t = k + 1 == maxSamples ? t1 : t0 + (t1 - t0) * static_cast<double>(k) / static_cast<double>(maxSamples - 1);
        pc.piece(pieceHolding(pc, t), p);
        add(muOf(p, t), 0);
    }
    return out;
}

CurvePointFacts curveFactsAt(const PiecedCurve& pc, const ArcLength& length, double t) {
    CurvePointFacts f;
    if (pc.count == 0) return f;
    MeasurePiece first, last;
    pc.piece(0, first);
    pc.piece(pc.count - 1, last);
    t = std::clamp(t, first.t0, last.t1);
    // The piece that starts at t (pieceHolding gives the one that ends there): the readout of a joint looks ahead.
    size_t i = pieceHolding(pc, t);
    MeasurePiece p;
    pc.piece(i, p);
    if (t >= p.t1 && i + 1 < pc.count) pc.piece(++i, p);
    const Jet j = pieceJet(p, muOf(p, t));  // derivatives in t
    const Point d1 = pc.derivOverride ? pc.derivOverride(t) : j.d1, d2 = j.d2;
    f.t = t;
    f.point = pc.evalOverride ? pc.evalOverride(t) : j.p;
    const double speed = norm(d1);
    if (speed > 0) {
        f.tangent = d1 / speed;
        f.curvature = pc.dim == 2 ? signedPlanarCurvature(Jet{f.point, d1, d2}) : curvatureOf(Jet{f.point, d1, d2});
    } else {
        f.curvature = std::numeric_limits<double>::quiet_NaN();
    }
    f.arcLength = length.at(t);
    return f;
}

CurveMeasurements measureCurve(const Curve& c) {
    CurveMeasurements m;
    m.domain = curveDomain(c);
    const PiecedCurve pc = piecedCurve(c);
    if (pc.count == 0) return m;
    m.length = ArcLength(pc).total();
    m.bounds = curveBounds(pc);
    m.extrema = curveExtrema(pc);
    m.inflections = curveInflections(pc);
    m.joints = curveJointContinuity(pc);
    m.curvature = curveMaxCurvature(pc);
    return m;
}

}  // namespace splinelab
