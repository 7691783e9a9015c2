// Near-optimal flattening with a guaranteed tolerance: vertices placed by the integral of sqrt(|curvature|), every
// segment then proven by a bound from the sub-curve's control points, and split only where the proof fails.
//
// Index of this file:
// [SECTION] Vector helpers (2D and 3D alike)
// [SECTION] The rigorous segment bound
// [SECTION] Limits and the vertex density
// [SECTION] Cubic flattener (degree 2 is elevated to it)
// [SECTION] Any degree: the fallback
// [SECTION] Public functions
//
// Why it keeps the tolerance: the density only proposes vertices. Each segment [ta, tb] is accepted only when the
// sub-curve on [ta, tb], whose control points Q0..Qd bound it (convex hull), provably stays within tol of the chord
// Q0 Qd; otherwise it is split into k pieces with k ~ sqrt(bound / tol) (the deviation falls with the square of the
// length) and each piece is proven again. For a cubic, Q1 = B(ta) + (tb - ta) B'(ta) / 3 and
// Q2 = B(tb) - (tb - ta) B'(tb) / 3 (the blossom), so a proof costs two points and two derivatives.
//
// Why it is near-optimal: a segment of length L where the curvature is kappa strays kappa L^2 / 8 from its chord, so
// the fewest segments within tol number the integral of sqrt(|kappa| / (8 tol)) ds, which in the parameter is the
// integral of sqrt(|B' x B''| / |B'|) dt / sqrt(8 tol) (Levien, "Flattening quadratic Beziers", 2019, places
// vertices by the same integral, in closed form on approximating parabolas). For a cubic we sample this exact
// density at a few dozen nodes and cut its integral into equal parts, aiming 12% below the tolerance; on random
// cubics that lands at 1.15x the optimum, with 15% of the curves needing one split.
//
// Why it is fast (planar cubics, the common case: about 3x the time of uniform flattening with Wang's count, at
// half its segments): the density in single precision, four nodes at a time, on the curve scaled to unit size; the
// vertices placed panel by panel, two candidates each, with no search; then points, derivatives and the quick proof
// of every segment in columns, in loops that vectorise (restrict parameters, 64-bit lanes throughout); the
// vertices written in one go. Only a segment that fails takes the careful path.
#include "curves/flatten.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <bit>
#include <cstdint>
#include <iterator>
#include <cmath>
#include <limits>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "curves/bezier.hpp"
#include "curves/flatten_detail.hpp"

namespace splinelab {
namespace {

using namespace flatten_detail;

// =========================================================================================================
// [SECTION] Vector helpers (2D and 3D alike)
// =========================================================================================================

inline double crossSq(const V2& a, const V2& b) {
    const double c = a.x * b.y - a.y * b.x;
    return c * c;
}
inline double crossSq(const V3& a, const V3& b) {
    const V3 c = glm::cross(a, b);
    return glm::dot(c, c);
}
inline double crossNorm(const V2& a, const V2& b) { return std::abs(a.x * b.y - a.y * b.x); }
inline double crossNorm(const V3& a, const V3& b) { return glm::length(glm::cross(a, b)); }

// =========================================================================================================
// [SECTION] The rigorous segment bound
// =========================================================================================================

// The largest of g(t) = 3 t (1-t) ((1-t) a + t b) on [0,1], a, b >= 0: the bound on the distance of a cubic from
// its chord line when its inner control points are a and b away from it (the triangle inequality on the Bernstein
// blend of the perpendicular offsets). Exact for a 2D arc without inflection. The maximiser is the root of
// g' = 3 (3 (a-b) t^2 - (4a - 2b) t + a) in [0,1], written in the form that does not cancel.
double cubicChordBound(double a, double b) {
    const double s = std::sqrt(a * a - a * b + b * b);
    double t;
    if (a >= b) {
        const double den = (2.0 * a - b) + s;
        t = den > 0.0 ? a / den : 0.5;
    } else {
        t = 1.0 - b / ((2.0 * b - a) + s);
    }
    const double u = 1.0 - t;
    return 3.0 * t * u * (u * a + t * b);
}

// cubicChordBound(a, b) / max(a, b) is a maximum of functions linear in r = min / max, so convex in r: below its
// chord from 4/9 (r = 0) to 3/4 (r = 1). Hence cubicChordBound(a, b) <= 4/9 max + 11/36 min (rounded up), exact at
// both ends and up to 14% tighter than 3/8 (a + b) + |a - b| / (4 sqrt 3) (the triangle inequality) in between.
constexpr double kChordBoundAtZero = 0.44444445, kChordBoundSlope = 0.30555556;

// For a Bezier of degree d: the sum of its inner Bernstein weights, 1 - t^d - (1-t)^d, peaks at 1 - 2^(1-d).
double innerWeightPeak(int d) { return d < 60 ? 1.0 - 1.0 / static_cast<double>(std::uint64_t{1} << (d - 1)) : 1.0; }

// A proven bound on the distance of a Bezier (control points Q0..Qd, Q0 = a, Qd = b) from the segment ab, squared,
// or a cheap "yes, within" (returns a value <= tol2) when the quick test passes. When the projections of all control
// points on ab fall inside the segment, so does the whole curve (convex hull), and its distance to the segment is
// the distance to the line: a Bernstein blend of the control points' perpendicular offsets. Otherwise the distance
// to the segment is a convex function, so its largest value over the hull is at a control point.
template <class V>
double segmentBoundSq(const V& a, const V& b, const V* inner, int nInner, int degree, double tol2) {
    const V c = b - a;
    const double L2 = glm::dot(c, c);
    bool inside = L2 > 0.0;
    double worstCross = 0.0;  // (perpendicular offset * |c|)^2
    for (int i = 0; i < nInner && inside; ++i) {
        const V q = inner[i] - a;
        const double u = glm::dot(q, c);
        inside = u >= 0.0 && u <= L2;  // NaN fails
        worstCross = std::max(worstCross, crossSq(q, c));
    }
    if (inside) {
        const double peak = innerWeightPeak(degree);
        if (peak * peak * worstCross <= tol2 * L2) return peak * peak * worstCross / L2;
        if (degree == 3 && nInner == 2) {
            const double d1 = std::sqrt(crossSq(inner[0] - a, c) / L2);
            const double d2 = std::sqrt(crossSq(inner[1] - a, c) / L2);
            const double g = cubicChordBound(d1, d2);
            return g * g;
        }
        return peak * peak * worstCross / L2;
    }
    double worst = 0.0;
    for (int i = 0; i < nInner; ++i) {
        const double d2 = distSqToSegment(inner[i], a, b);
        if (!(d2 <= worst)) worst = d2;  // NaN propagates as "too far"
    }
    return worst;
}

// =========================================================================================================
// [SECTION] Limits and the vertex density
// =========================================================================================================

constexpr int kMaxSegments = 1 << 20;  // per Bezier piece: beyond it the tolerance is given up, never memory
constexpr int kMaxRefineDepth = 60;    // parameter intervals shrink by >= 2 per level; 2^-60 is below any double gap

// Placement targets a deviation 12% below tol: on random planar cubics 1.145x the optimum, with 15% of the curves
// needing one split (1.03 gave 1.067x, but twice as many splits, which cost more than the segments saved).
constexpr double kDensityMargin = 1.12;
constexpr int kCubicNodes = 32;  // density nodes on a 3D cubic (the planar path has its own count)
constexpr int kPlanarNodes = 24;  // the same for the planar fast path, where a cheaper placement admits fewer

// A cut at parameter `at` (as the caller sees it) that double precision can tell from its neighbours. A cut that does
// not resolve is skipped (its segment merges with the next), so that parameters strictly increase.
inline bool cutResolves(double before, double at, double after) { return at > before && at < after; }

// A segment whose proven bound is bound2 (squared) becomes k pieces of about bound / k^2 each (the deviation shrinks
// with the square of the length), k from 2 to 8.
inline double splitPieces(double bound2, double tol2) {
    const double k = std::ceil(std::sqrt(std::sqrt(bound2 / tol2)) * 1.02);
    return std::clamp(std::isfinite(k) ? k : 8.0, 2.0, 8.0);
}

// [ta, tb] cut into k equal pieces, each cut that resolves (flattener.mapT) kept: f(sa, sb, last) for each piece.
template <class Flattener, class F>
void forEachSplit(double ta, double tb, double k, const Flattener& flattener, F&& f) {
    const int ki = static_cast<int>(k);
    double sa = ta;
    for (int j = 1; j <= ki; ++j) {
        const double sb = j == ki ? tb : ta + (tb - ta) * j / k;
        if (j != ki && !cutResolves(flattener.mapT(sa), flattener.mapT(sb), flattener.mapT(tb))) continue;
        f(sa, sb, j == ki);
        sa = sb;
    }
}

// =========================================================================================================
// [SECTION] Cubic flattener (degree 2 is elevated to it)
// =========================================================================================================

// The quick proof of one cubic segment from pa to pb (derivatives da, db, h3 = (tb - ta) / 3): the inner control
// points Q1 = pa + h3 da and Q2 = pb - h3 db project inside the chord and are at most tol / (3/4) from its line.
// No square root, no division: this is the test almost every segment passes.
template <class V>
inline bool quickCubicProof(const V& pa, const V& da, const V& pb, const V& db, double h3, double tol2) {
    const V c = pb - pa;
    const double L2 = glm::dot(c, c);
    const V w1 = h3 * da;
    const V w2 = c - h3 * db;
    const double u1 = glm::dot(w1, c), u2 = glm::dot(w2, c);
    if (!(L2 > 0.0 && u1 >= 0.0 && u2 >= 0.0 && u1 <= L2 && u2 <= L2)) return false;
    const double A2 = crossSq(w1, c), B2 = crossSq(w2, c);  // (offset * |c|)^2
    const double limit = tol2 * L2;
    if (0.5625 * std::max(A2, B2) <= limit) return true;
    const double g = cubicChordBound(crossNorm(w1, c), crossNorm(w2, c));  // scaled by |c| like the offsets
    return g * g <= limit;
}

template <class V>
struct CubicFlattener {
    const Cubic<V>& B;
    double tol2;
    double t0, t1;  // the caller's parameter range
    std::vector<FlatVertex>& out;
    int segments = 0;

    double mapT(double mu) const { return mu >= 1.0 ? t1 : t0 + (t1 - t0) * mu; }

    // Emits the vertices after a, up to and including b, proving or splitting [ta, tb].
    [[gnu::noinline]] void segment(double ta, const V& pa, const V& da, double tb, const V& pb, const V& db, int depth) {
        const double h = (tb - ta) * (1.0 / 3.0);
        // The quick proof first (most pieces of a split pass it); the bound that also covers control points
        // beyond the chord's ends, and sizes the split, only when it fails.
        if (quickCubicProof(pa, da, pb, db, h, tol2) || depth >= kMaxRefineDepth || segments >= kMaxSegments) {
            emit(tb, pb);
            return;
        }
        const V inner[2] = {pa + h * da, pb - h * db};
        const double bound2 = segmentBoundSq(pa, pb, inner, 2, 3, tol2);
        if (bound2 <= tol2) {
            emit(tb, pb);
            return;
        }
        // Two pieces up to 14.8 tol^2 (about (2 / 1.02)^4), with no square roots.
        const double k = bound2 <= 14.8 * tol2 ? 2.0 : splitPieces(bound2, tol2);
        V qa = pa, ea = da;
        forEachSplit(ta, tb, k, *this, [&](double sa, double sb, bool last) {
            const V qb = last ? pb : B.eval(sb);
            const V eb = last ? db : B.deriv(sb);
            segment(sa, qa, ea, sb, qb, eb, depth + 1);
            qa = qb;
            ea = eb;
        });
    }

    // [ta, tb] is known to fail: its two halves, each proven or split again.
    void halve(double ta, const V& pa, const V& da, double tb, const V& pb, const V& db) {
        const double tm = 0.5 * (ta + tb);
        if (segments >= kMaxSegments || !cutResolves(mapT(ta), mapT(tm), mapT(tb))) {
            emit(tb, pb);  // over the cap, or a split the caller's parameter cannot resolve: as segment() would
            return;
        }
        const V pm = B.eval(tm), dm = B.deriv(tm);
        segment(ta, pa, da, tm, pm, dm, 1);
        segment(tm, pm, dm, tb, pb, db, 1);
    }

    void emit(double tb, const V& pb) {
        out.push_back({toPoint(pb), mapT(tb)});
        ++segments;
    }
};


// x^(1/4) to about 1e-3 relative, with multiplications only (so that the density loop vectorises): the exponent
// trick for x^(-1/4) refined by two Newton steps z <- z (5 - x z^4) / 4, then x z^3. 0 for 0, NaN or infinity.
// Only vertex placement uses it; the proofs use exact arithmetic.
inline double fourthRootApprox(double x) {
    const auto bits = std::bit_cast<std::uint64_t>(x);
    double z = std::bit_cast<double>(std::uint64_t{0x4FEC000000000000} - (bits >> 2));
    for (int i = 0; i < 2; ++i) {
        const double z2 = z * z;
        z = z * (1.25 - 0.25 * x * z2 * z2);
    }
    const double r = x * z * z * z;
    return r >= 0.0 && r < std::numeric_limits<double>::infinity() ? r : 0.0;
}

// 1/x for x > 0 to about 1e-7 relative, with multiplications only: the exponent trick refined by three Newton steps
// y <- y (2 - x y). Divisions and square roots cost ~10 cycles each here and would dominate vertex placement.
inline double reciprocalApprox(double x) {
    double y = std::bit_cast<double>(std::uint64_t{0x7FDE623822FC16E6} - std::bit_cast<std::uint64_t>(x));
    for (int i = 0; i < 3; ++i) y = y * (2.0 - x * y);
    return y;
}

// Where the vertices go: kCubicNodes panels of the exact density, and the parameters of n vertices that cut its
// integral into equal parts.
struct CubicDensity {
    std::array<double, kCubicNodes + 1> f;    // sqrt(|B' x B''| / |B'|) at the nodes k / kCubicNodes
    std::array<double, kCubicNodes + 1> cum;  // segments before node k (real-valued)
    std::array<double, kCubicNodes> dtdn;     // parameter per segment in panel k
    int n = 1;                                 // segments to place

    template <class V>
    CubicDensity(const Cubic<V>& B, double tol) {
        // f^4 = |B' x B''|^2 / |B'|^2. Where B' = 0 (a cusp) the density is 0/0; its limit there is 0.
        for (int k = 0; k <= kCubicNodes; ++k) {
            const double t = double(k) / kCubicNodes;
            const V v = B.deriv(t);
            f[k] = fourthRootApprox(crossSq(v, B.second(t)) * reciprocalApprox(glm::dot(v, v)));
        }
        const double scale = kDensityMargin / std::sqrt(8.0 * tol);
        cum[0] = 0.0;
        const double w = 0.5 * scale / kCubicNodes;
        for (int k = 0; k < kCubicNodes; ++k) cum[k + 1] = cum[k] + w * (f[k] + f[k + 1]);
        for (int k = 0; k < kCubicNodes; ++k) {
            const double c = cum[k + 1] - cum[k];
            dtdn[k] = c > 0.0 ? reciprocalApprox(c) * (1.0 / kCubicNodes) : 0.0;
        }
        const double nReal = std::ceil(cum[kCubicNodes]);
        n = nReal >= 1.0 ? static_cast<int>(std::min(nReal, double(kMaxSegments))) : 1;
    }

    // params[i] for 0 < i < n: where the cumulative count reaches i * total / n, linear within a panel.
    void place(double* params) const {
        constexpr double h = 1.0 / kCubicNodes;
        const double step = cum[kCubicNodes] / n;
        for (int i = 1; i < n; ++i) {
            const double target = step * i;
            int k = 0;  // the last node with cum <= target, by a search without branches
            for (int half = kCubicNodes / 2; half >= 1; half /= 2) k += half * static_cast<int>(cum[k + half] <= target);
            k = std::min(k, kCubicNodes - 1);
            params[i] = std::clamp(k * h + (target - cum[k]) * dtdn[k], k * h, (k + 1) * h);
        }
        params[0] = 0.0;
        params[n] = 1.0;
    }
};

static_assert((kCubicNodes & (kCubicNodes - 1)) == 0, "the branchless search halves a power of two");

// Scratch for one call: on the stack for the usual counts, on the heap beyond.
template <int kColumns>
// Each column starts on a cache line (the vector loops read two neighbours at a time: misaligned, they would
// straddle lines and run up to a third slower, as the alignment of the caller's stack happened to fall).
struct ScratchColumns {
    static constexpr int kSmall = 128;
    static constexpr size_t kLine = 8;  // doubles per cache line
    static constexpr size_t stride(int n) { return (static_cast<size_t>(n) + 1 + kLine - 1) / kLine * kLine; }
    alignas(64) std::array<double, kColumns * stride(kSmall)> small;
    std::vector<double> large;
    double* col[kColumns];
    explicit ScratchColumns(int n) {
        double* base = small.data();
        size_t step = stride(kSmall);
        if (n > kSmall) {
            step = stride(n);
            large.resize(kColumns * step + kLine);
            base = large.data();
            while (reinterpret_cast<std::uintptr_t>(base) % 64 != 0) ++base;
        }
        for (int c = 0; c < kColumns; ++c) col[c] = base + static_cast<size_t>(c) * step;
    }
};

// Emits the vertices of [params[0], params[n]] one by one, proving each segment and splitting the ones that fail:
// the general path (3D, or a 2D curve once a quick proof has failed).
template <class V>
void emitProvenSequential(const Cubic<V>& B, const V& p3, const V& d3, const double* params, int n, int from,
                          CubicFlattener<V>& slow) {
    double ta = params[from], Ta = slow.mapT(ta);
    V pa = from == 0 ? B.c0 : B.eval(ta), da = B.deriv(ta);
    for (int i = from + 1; i <= n; ++i) {
        double tb = 1.0, Tb = slow.t1;
        V pb = p3, db = d3;
        if (i < n) {
            tb = params[i];
            Tb = slow.mapT(tb);
            if (!(tb > ta) || !cutResolves(Ta, Tb, slow.t1)) continue;  // unresolvable in double: merge with the next
            pb = B.eval(tb);
            db = B.deriv(tb);
        }
        if (quickCubicProof(pa, da, pb, db, (tb - ta) * (1.0 / 3.0), slow.tol2))
            slow.out.push_back({toPoint(pb), Tb});
        else
            slow.segment(ta, pa, da, tb, pb, db, 0);
        ta = tb;
        Ta = Tb;
        pa = pb;
        da = db;
    }
}

// Where the vertices of a planar cubic go, in single precision with SIMD square roots (the density only proposes
// vertices: every segment is proven in double afterwards). The curve is scaled by 1/S first, S its largest power
// basis coefficient, so that neither huge nor tiny curves leave the range of a float; the density scales by sqrt(S).
// In 2D, B' x B'' = 2 c1 x c2 + 6 (c1 x c3) t + 6 (c2 x c3) t^2 and |B'|^2 come from two small polynomials, and
// f = sqrt(|B' x B''| / |B'|) = sqrt(|q| / sqrt(s)).
struct PlanarDensity {
    static constexpr int kLanes = 4;
    static constexpr int kPadded = (kPlanarNodes + 1 + kLanes - 1) / kLanes * kLanes;
    std::array<double, kPlanarNodes + 1> cum;  // segments before node k (real-valued)
    std::array<double, kPlanarNodes> base, slope;
    double perCount = 0.0;                    // vertices per unit of the count
    int n = 1;

    explicit PlanarDensity(const Cubic<V2>& B, double tol) {
        const double S = std::max({std::abs(B.c1.x), std::abs(B.c1.y), std::abs(B.c2.x), std::abs(B.c2.y),
                                   std::abs(B.c3.x), std::abs(B.c3.y)});
        if (!(S > 0.0) || !(S < std::numeric_limits<double>::infinity())) {  // a point, or beyond doubles
            cum.fill(0.0);
            base.fill(0.0);
            slope.fill(0.0);
            return;
        }
        const double r = 1.0 / S;
        const V2 a1 = B.c1 * r, a2 = B.c2 * r, a3 = B.c3 * r;
        auto cross = [](const V2& u, const V2& v) { return u.x * v.y - u.y * v.x; };
        const float q0 = static_cast<float>(2.0 * cross(a1, a2)), q1 = static_cast<float>(6.0 * cross(a1, a3)),
                    q2 = static_cast<float>(6.0 * cross(a2, a3));
        const float bx0 = static_cast<float>(a1.x), bx1 = static_cast<float>(2.0 * a2.x),
                    bx2 = static_cast<float>(3.0 * a3.x);
        const float by0 = static_cast<float>(a1.y), by1 = static_cast<float>(2.0 * a2.y),
                    by2 = static_cast<float>(3.0 * a3.y);
        alignas(16) std::array<float, kPadded> f;
        alignas(16) std::array<float, kPlanarNodes> g;
        static_assert(kPlanarNodes % kLanes == 0 && kPadded > kPlanarNodes, "g reads f[k + 1] four at a time");
        // Below 1e-30 (in units of S) the density is nil: it keeps 0/0 at a cusp at 0, its limit there.
        constexpr float kTiny = 1e-30f;
#if defined(__SSE2__)
        const __m128 tiny = _mm_set1_ps(kTiny);
        const __m128 absMask = _mm_castsi128_ps(_mm_set1_epi32(0x7FFFFFFF));
        const __m128 dt4 = _mm_set1_ps(float(kLanes) / kPlanarNodes);
        __m128 t = _mm_mul_ps(_mm_set_ps(3.0f, 2.0f, 1.0f, 0.0f), _mm_set1_ps(1.0f / kPlanarNodes));
        for (int k = 0; k < kPadded; k += kLanes, t = _mm_add_ps(t, dt4)) {
            const __m128 bx = _mm_add_ps(_mm_mul_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(bx2), t), _mm_set1_ps(bx1)), t),
                                         _mm_set1_ps(bx0));
            const __m128 by = _mm_add_ps(_mm_mul_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(by2), t), _mm_set1_ps(by1)), t),
                                         _mm_set1_ps(by0));
            const __m128 q = _mm_and_ps(
                _mm_add_ps(_mm_mul_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(q2), t), _mm_set1_ps(q1)), t), _mm_set1_ps(q0)),
                absMask);
            const __m128 s = _mm_max_ps(_mm_add_ps(_mm_mul_ps(bx, bx), _mm_mul_ps(by, by)), tiny);
            _mm_store_ps(f.data() + k, _mm_sqrt_ps(_mm_div_ps(q, _mm_sqrt_ps(s))));
        }
        // 1 / (f[k] + f[k+1]), four at a time: it sets the parameter per vertex in panel k.
        const __m128 one = _mm_set1_ps(1.0f);
        for (int k = 0; k < kPlanarNodes; k += kLanes)
            _mm_store_ps(g.data() + k,
                         _mm_div_ps(one, _mm_add_ps(_mm_add_ps(_mm_load_ps(f.data() + k), _mm_loadu_ps(f.data() + k + 1)),
                                                    tiny)));
#else
        for (int k = 0; k < kPadded; ++k) {
            const float t = float(k) * (1.0f / kPlanarNodes);
            const float bx = (bx2 * t + bx1) * t + bx0, by = (by2 * t + by1) * t + by0;
            const float q = std::abs((q2 * t + q1) * t + q0);
            f[k] = std::sqrt(q / std::sqrt(std::max(bx * bx + by * by, kTiny)));
        }
        for (int k = 0; k < kPlanarNodes; ++k) g[k] = 1.0f / (f[k] + f[k + 1] + kTiny);
#endif
        const double scale = kDensityMargin * std::sqrt(S / (8.0 * tol));
        const double w = 0.5 * scale / kPlanarNodes;
        // The panels' counts, then their running sum in four independent chains (a single chain of 32 dependent
        // additions would be the longest wait here).
        std::array<double, kPlanarNodes> c;
        for (int k = 0; k < kPlanarNodes; ++k) c[k] = w * (double(f[k]) + double(f[k + 1]));
        constexpr int kChain = kPlanarNodes / 4;
        double acc[4] = {0.0, 0.0, 0.0, 0.0};
        cum[0] = 0.0;
        for (int m = 0; m < kChain; ++m)
            for (int j = 0; j < 4; ++j) cum[j * kChain + m + 1] = acc[j] += c[j * kChain + m];
        const double off1 = acc[0], off2 = off1 + acc[1], off3 = off2 + acc[2];
        for (int m = 1; m <= kChain; ++m) {
            cum[kChain + m] += off1;
            cum[2 * kChain + m] += off2;
            cum[3 * kChain + m] += off3;
        }
        // n = ceil(total), by a conversion (std::ceil is a library call on the baseline x86-64). Up to one segment,
        // or beyond 1e300 (a tolerance near the smallest double), one segment is proposed and the proof splits it.
        const double total = cum[kPlanarNodes];
        if (!(total > 1.0 && total < 1e300)) {
            n = 1;
            return;
        }
        if (total >= double(kMaxSegments)) {
            n = kMaxSegments;
        } else {
            n = static_cast<int>(total);
            n += double(n) < total;
        }
        // Within panel k the count grows linearly, so vertex i sits at base[k] + i slope[k]. An empty panel gets no
        // vertex; its rate is only kept finite.
        constexpr double h = 1.0 / kPlanarNodes;
        const double step = cum[kPlanarNodes] / n;
        perCount = n / cum[kPlanarNodes];
        const double hw = h / w;
        for (int k = 0; k < kPlanarNodes; ++k) {
            const double rate = hw * double(g[k]);  // h / c[k], finite for an empty panel
            slope[k] = step * rate;
            base[k] = k * h - cum[k] * rate;
        }
    }

    // params[i] for 0 <= i <= n, params sized n + 2 at least: panel by panel, each writes two candidates at once
    // and the next panel overwrites the ones it did not own (a panel with more than two takes a loop). The panel's
    // bounds are carried from one to the next, so that they meet exactly.
    void place(double* __restrict params) const {
        constexpr double h = 1.0 / kPlanarNodes;
        params[0] = 0.0;
        params[1] = 1.0;
        if (n == 1) return;
        // Panel k owns the vertices E[k] <= i < E[k+1]: E[0] = 1, then where the count passes each node (the
        // conversion floors, the value being >= 1). It is at most n + 1 (the extra candidate then lands on
        // params[n], set last), which params has room for.
        alignas(16) std::array<double, kPlanarNodes + 1> E;
        E[0] = 1.0;
        for (int k = 0; k < kPlanarNodes; ++k) E[k + 1] = double(static_cast<int>(cum[k + 1] * perCount + 1.0));
        E[kPlanarNodes] = n;
        // Each panel's first two candidates, all panels at once (they depend on E only), clamped into the panel:
        // lo and hi are the same products k h on both sides of a node, so the parameters never decrease.
        alignas(16) std::array<double, kPlanarNodes> first, second;
        for (int k = 0; k < kPlanarNodes; ++k) {
            const double lo = k * h, hi = (k + 1) * h, p = base[k] + E[k] * slope[k];
            first[k] = std::clamp(p, lo, hi);
            second[k] = std::clamp(p + slope[k], lo, hi);
        }
        // Then in order, so that a panel overwrites the candidates its predecessor did not own.
        for (int k = 0; k < kPlanarNodes; ++k) {
            const int i = static_cast<int>(E[k]), end = static_cast<int>(E[k + 1]);
            params[i] = first[k];
            params[i + 1] = second[k];
            if (end - i > 2) [[unlikely]]
                for (int j = i + 2; j < end; ++j) params[j] = std::clamp(base[k] + j * slope[k], k * h, (k + 1) * h);
        }
        params[0] = 0.0;
        params[n] = 1.0;
    }
};

// Points and derivatives at T[1..n-1], in columns. Restrict parameters (and the coefficients as locals) let the
// compiler see that the columns do not overlap, so that the loop vectorises.
void evaluateColumns(const Cubic<V2>& B, const double* __restrict T, int n, double t0, double span,
                     double* __restrict X, double* __restrict Y, double* __restrict DX, double* __restrict DY,
                     double* __restrict Tm) {
    const double ax = B.c0.x, bx = B.c1.x, cx = B.c2.x, dx = B.c3.x, cx2 = 2.0 * cx, dx3 = 3.0 * dx;
    const double ay = B.c0.y, by = B.c1.y, cy = B.c2.y, dy = B.c3.y, cy2 = 2.0 * cy, dy3 = 3.0 * dy;
    for (int i = 1; i < n; ++i) {
        const double t = T[i];
        X[i] = ((dx * t + cx) * t + bx) * t + ax;
        Y[i] = ((dy * t + cy) * t + by) * t + ay;
        DX[i] = (dx3 * t + cx2) * t + bx;
        DY[i] = (dy3 * t + cy2) * t + by;
        Tm[i] = t0 + span * t;
    }
}

// The quick proof of quickCubicProof for every segment [T[i], T[i+1]], with Q1 - pa = h3 da and Q2 - pa = c - h3 db
// folded in, and max over t of 3t(1-t)((1-t)a + tb) <= 4/9 max(a, b) + 11/36 min(a, b) in place of its exact
// maximum. The caller's parameters Tm must increase strictly (so then do T: the mapping is monotone). ok[i] = 1
// where it passes; returns how many fail. (The count is a second loop: with it inside, the first would not
// vectorise.)
int quickProofColumns(const double* __restrict T, const double* __restrict X, const double* __restrict Y,
                      const double* __restrict DX, const double* __restrict DY, const double* __restrict Tm, int n,
                      double tol2, double* __restrict ok) {
    for (int i = 0; i < n; ++i) {
        const double dxa = DX[i], dya = DY[i], dxb = DX[i + 1], dyb = DY[i + 1];
        const double h3 = (T[i + 1] - T[i]) * (1.0 / 3.0);
        const double cx = X[i + 1] - X[i], cy = Y[i + 1] - Y[i];
        const double L2 = cx * cx + cy * cy;
        const double e1 = h3 * (dxa * cx + dya * cy), e2 = h3 * (dxb * cx + dyb * cy);
        const double x1 = h3 * (dxa * cy - dya * cx), x2 = h3 * (dxb * cy - dyb * cx);
        const double a = std::abs(x1), b = std::abs(x2);
        const double bound = kChordBoundAtZero * std::max(a, b) + kChordBoundSlope * std::min(a, b);
        // The strict < also refuses a chord of length 0 (bound^2 >= 0).
        const bool pass = (Tm[i + 1] > Tm[i]) & (e1 >= 0.0) & (e1 <= L2) & (e2 >= 0.0) & (e2 <= L2) &
                          (bound * bound < tol2 * L2);
        ok[i] = pass ? 1.0 : 0.0;
    }
    // Four partial sums: the additions of one do not wait for the others.
    double s[4] = {0.0, 0.0, 0.0, 0.0};
    int i = 0;
    for (; i + 4 <= n; i += 4)
        for (int j = 0; j < 4; ++j) s[j] += ok[i + j];
    for (; i < n; ++i) s[0] += ok[i];
    return n - static_cast<int>((s[0] + s[1]) + (s[2] + s[3]));
}

// Vertex i of the columns X, Y, Tm as a FlatVertex: an iterator, so that a vector builds its vertices in place.
struct ColumnVertices {
    using iterator_category = std::random_access_iterator_tag;
    using value_type = FlatVertex;
    using difference_type = std::ptrdiff_t;
    using pointer = const FlatVertex*;
    using reference = FlatVertex;
    const double *X, *Y, *Tm;
    difference_type i;
    FlatVertex operator*() const { return {Point(X[i], Y[i], 0.0), Tm[i]}; }
    FlatVertex operator[](difference_type k) const { return *(*this + k); }
    ColumnVertices& operator++() { return ++i, *this; }
    ColumnVertices operator++(int) { ColumnVertices c = *this; ++i; return c; }
    ColumnVertices& operator--() { return --i, *this; }
    ColumnVertices operator--(int) { ColumnVertices c = *this; --i; return c; }
    ColumnVertices& operator+=(difference_type k) { return i += k, *this; }
    ColumnVertices& operator-=(difference_type k) { return i -= k, *this; }
    // The whole random-access iterator interface, as std::random_access_iterator asks, even where unused.
    [[maybe_unused]] friend ColumnVertices operator+(ColumnVertices c, difference_type k) { return c += k; }
    [[maybe_unused]] friend ColumnVertices operator+(difference_type k, ColumnVertices c) { return c += k; }
    [[maybe_unused]] friend ColumnVertices operator-(ColumnVertices c, difference_type k) { return c -= k; }
    friend difference_type operator-(const ColumnVertices& a, const ColumnVertices& b) { return a.i - b.i; }
    friend bool operator==(const ColumnVertices& a, const ColumnVertices& b) { return a.i == b.i; }
    [[maybe_unused]] friend auto operator<=>(const ColumnVertices& a, const ColumnVertices& b) { return a.i <=> b.i; }
};

// The planar cubic: parameters, then points and derivatives, then the quick proof of every segment, in columns so
// that the loops vectorise; only when all pass are the vertices written out in one go.
void flattenPlanarCubic(std::span<const Point> P, const Cubic<V2>& B, double tol, double t0, double t1,
                        std::vector<FlatVertex>& out) {
    const V2 p0 = B.c0, p3(P[3].x, P[3].y), d3 = 3.0 * V2(P[3].x - P[2].x, P[3].y - P[2].y);
    const PlanarDensity density(B, tol);
    const int n = density.n;
    const double tol2 = tol * tol;
    out.reserve(out.size() + static_cast<size_t>(n) + 4);
    CubicFlattener<V2> slow{B, tol2, t0, t1, out, n};
    const size_t start = out.size();

    ScratchColumns<7> sc(n + 4);
    double *T = sc.col[0], *X = sc.col[1], *Y = sc.col[2], *DX = sc.col[3], *DY = sc.col[4], *Tm = sc.col[5];
    double* ok = sc.col[6];  // 1 where a proof passed
    density.place(T);
    const double span = t1 - t0;
    evaluateColumns(B, T, n, t0, span, X, Y, DX, DY, Tm);
    X[0] = p0.x, Y[0] = p0.y, DX[0] = B.c1.x, DY[0] = B.c1.y, Tm[0] = t0;
    X[n] = p3.x, Y[n] = p3.y, DX[n] = d3.x, DY[n] = d3.y, Tm[n] = t1;
    int failed = quickProofColumns(T, X, Y, DX, DY, Tm, n, tol2, ok);
    // Vertices first..last (inclusive) in one go, ends of proven segments: built in place from the columns (a
    // resize would first fill them with zeros).
    auto writeRun = [&](int first, int last) {
        if (last >= first) out.insert(out.end(), ColumnVertices{X, Y, Tm, first}, ColumnVertices{X, Y, Tm, last + 1});
    };
    if (failed == 0) [[likely]] {
        writeRun(1, n);
        out.back().p = P[3];
        return;
    }
    // Runs of proven segments are written whole. A segment the quick bound could not pass gets the exact one;
    // failing that too, it is halved in between (and its halves proven, and split again if need be).
    int next = 1;  // the first vertex not yet written
    bool merged = false;
    for (int i = 0; i < n; ++i) {
        if (ok[i] != 0.0) continue;
        if (!(Tm[i + 1] > Tm[i])) {
            merged = true;  // vertices that the parameter cannot tell apart (rare): the sequential path merges them
            break;
        }
        const V2 pa(X[i], Y[i]), da(DX[i], DY[i]), pb(X[i + 1], Y[i + 1]), db(DX[i + 1], DY[i + 1]);
        if (quickCubicProof(pa, da, pb, db, (T[i + 1] - T[i]) * (1.0 / 3.0), tol2)) continue;
        writeRun(next, i);
        slow.halve(T[i], pa, da, T[i + 1], pb, db);
        next = i + 2;
    }
    if (!merged) {
        writeRun(next, n);
        out.back().p = P[3];
        return;
    }
    out.resize(start);
    emitProvenSequential(B, p3, d3, T, n, 0, slow);
    out.back().p = P[3];
}

template <class V>
void flattenCubic(std::span<const Point> P, double tol, double t0, double t1, std::vector<FlatVertex>& out) {
    const Cubic<V> B = Cubic<V>::fromBezier(P);
    if constexpr (std::is_same_v<V, V2>) {
        flattenPlanarCubic(P, B, tol, t0, t1, out);
    } else {
        const V p2 = fromPoint<V>(P[2]), p3 = fromPoint<V>(P[3]);
        const V d3 = 3.0 * (p3 - p2);
        const CubicDensity density(B, tol);
        const int n = density.n;
        out.reserve(out.size() + static_cast<size_t>(n) + 4);
        CubicFlattener<V> slow{B, tol * tol, t0, t1, out, n};
        ScratchColumns<1> sc(n);
        density.place(sc.col[0]);
        emitProvenSequential(B, p3, d3, sc.col[0], n, 0, slow);
        out.back().p = P[3];  // the end exactly, not its power-basis rounding
    }
}

// =========================================================================================================
// [SECTION] Any degree: the fallback
// =========================================================================================================
//
// The same scheme with de Casteljau (stable at high degree): a density sampled on panels, vertices evaluated on the
// curve, and the proof on the sub-curve's control points (two exact splits).

}  // namespace

double flatten_detail::densityAt(std::span<const Point> d1, std::span<const Point> d2, double mu) {
    const Point v = bezierEval(d1, mu);
    const Point a = d2.empty() ? Point(0.0) : bezierEval(d2, mu);
    const double speed = glm::length(v);
    if (!(speed > 0.0)) return 0.0;
    const double r = glm::length(glm::cross(v, a)) / speed;
    return std::isfinite(r) ? std::sqrt(r) : 0.0;
}

namespace {

struct GeneralFlattener {
    std::span<const Point> P;
    double tol2;
    double t0, t1;
    std::vector<FlatVertex>& out;
    int segments = 0;
    std::vector<Point> scratch;

    double mapT(double mu) const { return mu >= 1.0 ? t1 : t0 + (t1 - t0) * mu; }

    void segment(double ta, const Point& pa, double tb, const Point& pb, int depth) {
        const int d = static_cast<int>(P.size()) - 1;
        scratch = bezierSubsegment(P, ta, tb);
        const double bound2 = segmentBoundSq<V3>(pa, pb, scratch.data() + 1, d - 1, d, tol2);
        if (bound2 <= tol2 || depth >= kMaxRefineDepth || segments >= kMaxSegments) {
            out.push_back({pb, mapT(tb)});
            ++segments;
            return;
        }
        Point qa = pa;
        forEachSplit(ta, tb, splitPieces(bound2, tol2), *this, [&](double sa, double sb, bool last) {
            const Point qb = last ? pb : bezierEval(P, sb);
            segment(sa, qa, sb, qb, depth + 1);
            qa = qb;
        });
    }
};

void flattenGeneral(std::span<const Point> P, double tol, double t0, double t1, std::vector<FlatVertex>& out) {
    const int d = static_cast<int>(P.size()) - 1;
    const std::vector<Point> d1 = bezierDerivative(P);
    const std::vector<Point> d2 = d >= 2 ? bezierDerivative(d1) : std::vector<Point>{};
    // Midpoint rule on panels: a panel's count is its density times its width.
    const int panels = std::clamp(8 * d, 8, 256);
    std::vector<double> cum(static_cast<size_t>(panels) + 1, 0.0);
    for (int k = 0; k < panels; ++k)
        cum[static_cast<size_t>(k) + 1] = cum[static_cast<size_t>(k)] + densityAt(d1, d2, (k + 0.5) / panels) / panels;
    const double total = cum.back() / std::sqrt(8.0 * tol) * kDensityMargin;
    double nReal = std::ceil(total);
    if (!(nReal >= 1.0)) nReal = 1.0;
    const int n = static_cast<int>(std::min(nReal, double(kMaxSegments)));
    GeneralFlattener f{P, tol * tol, t0, t1, out, 0, {}};
    double ta = 0.0;
    Point pa = P.front();
    size_t k = 0;
    for (int i = 1; i <= n; ++i) {
        double tb = 1.0;
        Point pb = P.back();
        if (i < n) {
            const double target = cum.back() * i / n;
            while (k + 1 < static_cast<size_t>(panels) && target >= cum[k + 1]) ++k;
            const double w = cum[k + 1] - cum[k];
            tb = (static_cast<double>(k) + (w > 0.0 ? (target - cum[k]) / w : 1.0)) / panels;
            if (!(tb > ta) || !cutResolves(f.mapT(ta), f.mapT(tb), t1)) continue;
            pb = bezierEval(P, tb);
        }
        f.segment(ta, pa, tb, pb, 0);
        ta = tb;
        pa = pb;
    }
}

}  // namespace

// =========================================================================================================
// [SECTION] Public functions
// =========================================================================================================

void flattenBezier(std::span<const Point> ctrl, double tol, double t0, double t1, std::vector<FlatVertex>& out,
                   bool appendFirst) {
    if (ctrl.empty()) return;
    if (appendFirst) out.push_back({ctrl.front(), t0});
    if (ctrl.size() == 1) return;
    // Not a positive tolerance: the segment cap decides. Not a finite curve: no proof can hold; the chord.
    if (!(tol > 0.0)) tol = std::numeric_limits<double>::min();
    if (ctrl.size() == 2 || !allFinite(ctrl) || !(t1 > t0)) {
        out.push_back({ctrl.back(), t1});
        return;
    }
    if (ctrl.size() == 4) {
        // The common case, with no copy of the points.
        if (allPlanar(ctrl))
            flattenCubic<V2>(ctrl, tol, t0, t1, out);
        else
            flattenCubic<V3>(ctrl, tol, t0, t1, out);
        out.back().p = ctrl.back();
        return;
    }
    if (ctrl.size() == 3) {
        // A quadratic is the cubic with the elevated control points, exactly.
        const std::array<Point, 4> cubic{ctrl[0], ctrl[0] + (2.0 / 3.0) * (ctrl[1] - ctrl[0]),
                                         ctrl[2] + (2.0 / 3.0) * (ctrl[1] - ctrl[2]), ctrl[2]};
        if (allPlanar(ctrl))
            flattenCubic<V2>(cubic, tol, t0, t1, out);
        else
            flattenCubic<V3>(cubic, tol, t0, t1, out);
        out.back().p = ctrl.back();
        return;
    }
    flattenGeneral(ctrl, tol, t0, t1, out);
    out.back().p = ctrl.back();
}

}  // namespace splinelab
