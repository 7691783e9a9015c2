// Every kind as a sequence of Bezier patches, the patch at a parameter, the joints, and the patch-by-patch flattening
// that flattenCurve, export, the stroke cache and picking all go through.
#include "curves/patches.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "curves/bezier.hpp"
#include "curves/bspline.hpp"
#include "curves/catmull_rom.hpp"
#include "curves/hermite.hpp"
#include "curves/interpolate.hpp"
#include "curves/kind_facts.hpp"
#include "curves/natural_cubic.hpp"
#include "curves/rational.hpp"

namespace splinelab {

namespace {

bool isChain(const Curve& c) { return c.kind == CurveKind::BezierSpline || c.kind == CurveKind::Hermite; }

}  // namespace

bool hasLocalPatches(const Curve& c) { return kindFacts(c.kind).localControl; }

namespace {

bool uniformBSpline(const Curve& c) { return c.kind == CurveKind::BSpline && (c.closed || c.knots.empty()); }
// Patch j on [j, j + 1], its control points derived from a few points: the chains, catmull-rom.
bool isUnitLocal(const Curve& c) { return isChain(c) || c.kind == CurveKind::CatmullRom; }
// Patch j on [j, j + 1]: these, the natural cubic and the bsplines of uniform knots (default or closed).
bool isUnit(const Curve& c) { return isUnitLocal(c) || c.kind == CurveKind::NaturalCubic || uniformBSpline(c); }

// The pieces of the kinds that are one polynomial (or two quadratics) cut at their knots.
std::vector<BezierPiece> globalFormPieces(const Curve& c) {
    std::vector<BezierPiece> pieces;
    const size_t n = c.points.size();
    switch (c.kind) {
        case CurveKind::Quadratic: {
            // Split at mu = 1/2 so that the middle knot is a joint (and a flattening vertex).
            const auto b = quadraticToBezier(c.points[0], c.points[1], c.points[2]);
            const BezierHalves h = bezierSplit(std::span<const Point>(b.data(), 3), 0.5);
            pieces.push_back({h.left, 0.0, 0.5});
            pieces.push_back({h.right, 0.5, 1.0});
            pieces[0].ctrl.back() = pieces[1].ctrl.front() = c.points[1];
            break;
        }
        case CurveKind::Parabola: {
            const auto p = parabolaThrough(c.points[0], c.points[1], c.points[2]);
            std::array<size_t, 3> idx{0, 1, 2};
            std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return c.points[a].x < c.points[b].x; });
            for (int s = 0; s < 2; ++s) {
                const Point& A = c.points[idx[static_cast<size_t>(s)]];
                const Point& B = c.points[idx[static_cast<size_t>(s) + 1]];
                auto b = parabolaToBezier(*p, A.x, B.x);
                b[0] = A;  // the knots themselves, exactly
                b[2] = B;
                pieces.push_back({{b.begin(), b.end()}, A.x, B.x});
            }
            break;
        }
        case CurveKind::Polynomial: {
            // One piece per knot interval, so that every knot is a joint.
            const std::vector<Point> B = polynomialToBezier(c.points);
            const size_t m = n - 1;
            for (size_t i = 0; i < m; ++i) {
                const double a = static_cast<double>(i) / m, b = static_cast<double>(i + 1) / m;
                BezierPiece piece{bezierSubsegment(B, a, b), a, b};
                piece.ctrl.front() = c.points[i];
                piece.ctrl.back() = c.points[i + 1];
                pieces.push_back(std::move(piece));
            }
            break;
        }
        case CurveKind::BSpline: break;  // local: a piece at a time (bsplineSpanPiece)
        case CurveKind::NaturalCubic: return naturalCubicBezierPieces(c);  // one solve of the tridiagonal system
        case CurveKind::CatmullRom: return catmullRomBezierPieces(c);
        case CurveKind::Bezier:
        case CurveKind::BezierSpline:
        case CurveKind::Hermite: break;  // stored in the curve, or derived a patch at a time
    }
    return pieces;
}

}  // namespace

size_t patchCount(const Curve& c) {
    const size_t n = c.points.size();
    switch (c.kind) {
        case CurveKind::Bezier: return n >= 2 ? 1 : 0;
        case CurveKind::BezierSpline: return n >= 4 ? (n - 1) / 3 : 0;
        case CurveKind::Hermite: return static_cast<size_t>(hermitePatchCount(static_cast<int>(n), c.closed));
        case CurveKind::Quadratic:
        case CurveKind::Parabola: return n == 3 ? 2 : 0;
        case CurveKind::Polynomial: return n >= 2 ? n - 1 : 0;
        case CurveKind::BSpline: {
            const auto p = static_cast<size_t>(c.degree);
            const bool sized = c.degree >= 1 && c.degree <= kMaxBSplineDegree && n >= p + 1 &&
                               (c.knots.empty() || (!c.closed && c.knots.size() == n + p + 1)) &&
                               (c.weights.empty() || c.weights.size() == n);
            return sized ? bsplinePieceCount(c) : 0;
        }
        case CurveKind::NaturalCubic: return naturalCubicPieceCount(c);
        case CurveKind::CatmullRom: return catmullRomPieceCount(c);
    }
    return 0;
}

namespace {

std::vector<PatchRange> touchedBy(const Curve& c, const BSplineSpans* spans, size_t first, size_t last) {
    const auto count = static_cast<long long>(spans ? spans->count() : patchCount(c));
    if (count == 0 || first > last) return {};
    if (c.kind == CurveKind::BSpline && !c.closed) {  // knot spans first .. last + p, those that are non-empty
        const BSplineSpans own = spans ? BSplineSpans() : BSplineSpans(c);
        const BSplineSpans& S = spans ? *spans : own;
        const size_t a = S.pieceAtOrAfter(first), b = S.pieceAtOrAfter(last + static_cast<size_t>(c.degree) + 1);
        if (a >= b) return {};
        return {{a, b}};
    }
    long long lo = 0, hi = count - 1;  // inclusive, possibly beyond [0, count) on a closed curve
    const auto f = static_cast<long long>(first), l = static_cast<long long>(last);
    // Unit-local kinds whose patch j uses points j - a .. j + b (mod n when closed): point i reaches i - b .. i + a.
    bool local = true;
    if (c.kind == CurveKind::Hermite || c.kind == CurveKind::CatmullRom) {  // knots j - 1 .. j + 2
        lo = f - 2;
        hi = l + 1;
    } else if (c.kind == CurveKind::BezierSpline) {
        lo = f == 0 ? 0 : (f - 1) / 3;  // point 3j belongs to patches j - 1 and j
        hi = l / 3;
    } else if (c.kind == CurveKind::BSpline) {  // closed, periodic uniform: segment j uses points j .. j + p
        lo = f - c.degree;
        hi = l;
    } else if (c.kind == CurveKind::NaturalCubic) {  // patch j uses D_j, D_(j+1): those solved again, and beyond
        const auto w = static_cast<long long>(kNaturalCubicWindow);
        lo = f - 1 - w;
        hi = l + w;
    } else {
        local = false;
    }
    if (local && c.closed && c.kind != CurveKind::BezierSpline) {
        if (hi - lo + 1 >= count) return {{0, static_cast<size_t>(count)}};  // round the whole loop
        const long long a = ((lo % count) + count) % count, b = ((hi % count) + count) % count;
        if (a <= b) return {{static_cast<size_t>(a), static_cast<size_t>(b) + 1}};
        return {{0, static_cast<size_t>(b) + 1}, {static_cast<size_t>(a), static_cast<size_t>(count)}};
    }
    lo = std::max(lo, 0LL);
    hi = std::min(hi, count - 1);
    if (lo > hi) return {};
    return {{static_cast<size_t>(lo), static_cast<size_t>(hi) + 1}};
}

}  // namespace

std::vector<PatchRange> patchesTouchedBy(const Curve& c, size_t first, size_t last) {
    return touchedBy(c, nullptr, first, last);
}

std::vector<PatchRange> patchesTouchedBy(const CurvePatches& patches, size_t first, size_t last) {
    const Curve& c = patches.curve();
    if (c.kind != CurveKind::BSpline) return touchedBy(c, nullptr, first, last);
    if (patches.count() == 0) return {};
    return touchedBy(c, patches.spans().get(), first, last);
}

namespace {

// Unit patches (indices beyond [0, count) wrap round a closed curve and are cut off an open one) as ranges of t,
// ascending, merged where they touch.
std::vector<Domain> unitPatchRanges(std::vector<long long> js, long long count, bool closed) {
    for (long long& j : js) j = closed ? ((j % count) + count) % count : j;
    std::erase_if(js, [&](long long j) { return j < 0 || j >= count; });
    std::sort(js.begin(), js.end());
    js.erase(std::unique(js.begin(), js.end()), js.end());
    std::vector<Domain> out;
    for (const long long j : js) {
        const auto t = static_cast<double>(j);
        if (!out.empty() && out.back().t1 == t) out.back().t1 = t + 1.0;
        else out.push_back({t, t + 1.0});
    }
    return out;
}

// Knot k of a hermite curve has the default gradient (a difference of its neighbours); false where there is no knot k.
bool defaultGradient(const Curve& c, long long k) {
    const auto n = static_cast<long long>(c.points.size());
    if (c.closed) k = ((k % n) + n) % n;
    if (k < 0 || k >= n) return false;
    const auto u = static_cast<size_t>(k);
    return u >= c.tangents.size() || !c.tangents[u].has_value();
}

}  // namespace

std::vector<Domain> curvePointSupport(const Curve& c, size_t i) {
    const auto count = static_cast<long long>(patchCount(c));
    const auto k = static_cast<long long>(i);
    switch (c.kind) {
        case CurveKind::BSpline: return bsplinePointSupport(c, i);
        case CurveKind::BezierSpline: return unitPatchRanges({k % 3 == 0 ? k / 3 - 1 : k / 3, k / 3}, count, false);
        case CurveKind::Hermite: {
            // Patch j joins knots j and j + 1 with their gradients; of those, g_(i-1) and g_(i+1) use P_i.
            std::vector<long long> js{k - 1, k};
            if (defaultGradient(c, k - 1)) js.push_back(k - 2);
            if (defaultGradient(c, k + 1)) js.push_back(k + 1);
            return unitPatchRanges(std::move(js), count, c.closed);
        }
        case CurveKind::CatmullRom: return unitPatchRanges({k - 2, k - 1, k, k + 1}, count, c.closed);
        // The global kinds: every point moves the whole curve.
        case CurveKind::Bezier:
        case CurveKind::Quadratic:
        case CurveKind::Parabola:
        case CurveKind::Polynomial:
        case CurveKind::NaturalCubic: return {curveDomain(c)};
    }
    return {curveDomain(c)};
}

std::vector<PatchRange> patchesWithin(const CurvePatches& patches, std::span<const Domain> ranges) {
    std::vector<PatchRange> out;
    if (patches.count() == 0) return out;
    auto middle = [&](size_t j) {
        const Domain d = patches.interval(j);
        return 0.5 * (d.t0 + d.t1);
    };
    for (const Domain& r : ranges) {
        size_t j = patches.at(r.t0).index;
        while (j < patches.count() && middle(j) < r.t0) ++j;
        const size_t first = j;
        while (j < patches.count() && middle(j) <= r.t1) ++j;
        if (j > first) out.push_back({first, j});
    }
    return out;
}

PatchAt unitPatchAt(double t, size_t count) {
    const double end = static_cast<double>(count);
    t = t >= 0.0 ? std::min(t, end) : 0.0;  // NaN fails t >= 0
    const double j = std::min(std::floor(t), end - 1.0);
    return {static_cast<size_t>(j), t - j};
}

CurvePatches::CurvePatches(const Curve& c) : CurvePatches(c, std::shared_ptr<const BSplineSpans>()) {}

CurvePatches::CurvePatches(const Curve& c, std::shared_ptr<const BSplineSpans> spans) : c_(&c) {
    if (c.kind == CurveKind::BSpline) {
        if (spans) {
            spans_ = std::move(spans);
            count_ = spans_->count();
            return;
        }
        // Uniform non-rational ones are checked by their caller, like the chains; the others here, as before.
        if ((uniformBSpline(c) && c.weights.empty()) ? patchCount(c) == 0 : curveProblem(c).has_value()) return;
        spans_ = std::make_shared<const BSplineSpans>(c);
        count_ = spans_->count();
        return;
    }
    // The chains are checked by their caller (a check here would cost O(n) per patch asked for); the few-point
    // kinds are checked before their global form is computed.
    if (isUnitLocal(c)) {
        count_ = patchCount(c);
        return;
    }
    if (curveProblem(c)) return;
    count_ = patchCount(c);
    if (c.kind == CurveKind::NaturalCubic) derivatives_ = naturalCubicDerivatives(c.points, c.endTangents, c.closed);
    else pieces_ = globalFormPieces(c);
}

CurvePatches::CurvePatches(const Curve& c, const std::vector<Point>* derivatives) : c_(&c), kept_(derivatives) {
    count_ = patchCount(c);
}

Domain CurvePatches::interval(size_t j) const {
    if (isUnit(*c_)) return {static_cast<double>(j), static_cast<double>(j + 1)};
    if (c_->kind == CurveKind::Bezier) return {0.0, 1.0};
    if (c_->kind == CurveKind::BSpline) {
        const size_t s = spans_->span(j);
        return {c_->knots[s], c_->knots[s + 1]};
    }
    return {pieces_[j].t0, pieces_[j].t1};
}

int CurvePatches::degree(size_t j) const {
    if (isChain(*c_) || c_->kind == CurveKind::CatmullRom || c_->kind == CurveKind::NaturalCubic) return 3;
    if (c_->kind == CurveKind::BSpline) return c_->degree;
    if (c_->kind == CurveKind::Bezier) return static_cast<int>(c_->points.size()) - 1;
    return static_cast<int>(pieces_[j].ctrl.size()) - 1;
}

std::span<const Point> CurvePatches::controls(size_t j, std::vector<Point>& scratch, std::vector<double>* weights) const {
    const std::span<const Point> P(c_->points);
    if (weights) weights->clear();
    switch (c_->kind) {
        case CurveKind::Bezier: return P;
        case CurveKind::BezierSpline: return P.subspan(3 * j, 4);
        case CurveKind::Hermite: {
            const size_t a = j, b = (j + 1) % P.size();
            const std::array<Point, 4> Q = hermitePatchControls(P[a], curveTangentAt(*c_, a), P[b], curveTangentAt(*c_, b));
            scratch.assign(Q.begin(), Q.end());
            return scratch;
        }
        case CurveKind::NaturalCubic: {
            const std::array<Point, 4> Q = naturalCubicPieceFrom(*c_, kept_ ? *kept_ : derivatives_, j);
            scratch.assign(Q.begin(), Q.end());
            return scratch;
        }
        case CurveKind::CatmullRom: {
            const std::array<Point, 4> Q = catmullRomPiece(*c_, j);
            scratch.assign(Q.begin(), Q.end());
            return scratch;
        }
        case CurveKind::BSpline:
            bsplineSpanPiece(*c_, spans_->span(j), scratch, weights);
            return scratch;
        // The kinds whose pieces come from one global form, made once by the constructor.
        case CurveKind::Quadratic:
        case CurveKind::Parabola:
        case CurveKind::Polynomial: return pieces_[j].ctrl;
    }
    return pieces_[j].ctrl;
}

BezierPiece CurvePatches::patch(size_t j) const {
    std::vector<Point> scratch;
    std::vector<double> weights;
    const std::span<const Point> P = controls(j, scratch, &weights);
    const Domain d = interval(j);
    return BezierPiece{std::vector<Point>(P.begin(), P.end()), d.t0, d.t1, std::move(weights)};
}

PatchAt CurvePatches::at(double t) const {
    if (isUnit(*c_)) return unitPatchAt(t, count_);
    const double lo = interval(0).t0, hi = interval(count_ - 1).t1;
    t = t >= lo ? std::min(t, hi) : lo;
    size_t j = 0;
    if (c_->kind == CurveKind::BSpline) j = std::min(spans_->pieceAtOrAfter(bsplineSpan(*c_, t)), count_ - 1);  // O(log m)
    else
        while (j + 1 < count_ && interval(j + 1).t0 <= t) ++j;
    const Domain d = interval(j);
    return {j, std::clamp((t - d.t0) / (d.t1 - d.t0), 0.0, 1.0)};
}

PatchAt CurvePatches::atConstructionMu(double mu) const {
    mu = mu >= 0.0 ? std::min(mu, 1.0) : 0.0;
    return unitPatchAt(mu * static_cast<double>(count_), count_);
}

double CurvePatches::jointParameter(size_t i) const { return i < count_ ? interval(i).t0 : interval(count_ - 1).t1; }

Point CurvePatches::jointPoint(size_t i) const {
    std::vector<Point> scratch;
    if (i < count_) return controls(i, scratch).front();
    return controls(count_ - 1, scratch).back();
}

bool CurvePatches::closed() const { return c_->kind == CurveKind::Hermite && c_->closed && count_ > 0; }

Point knotHandle(const Curve& c, size_t knot) { return hermiteHandle(c.points[knot], curveTangentAt(c, knot)); }

std::vector<Point> knotHandles(const Curve& c) {
    std::vector<Point> handles;
    if (c.kind != CurveKind::Hermite) return handles;
    handles.reserve(c.points.size());
    for (size_t i = 0; i < c.points.size(); ++i) handles.push_back(knotHandle(c, i));
    return handles;
}

// ---------------------------------------------------------------------------------------------------------
// Flattening

bool allBeyondOneSide(std::span<const Point> pts, const Box2& box) {
    bool left = true, right = true, below = true, above = true;
    for (const Point& p : pts) {
        left = left && p.x < box.min.x;
        right = right && p.x > box.max.x;
        below = below && p.y < box.min.y;
        above = above && p.y > box.max.y;
    }
    return left || right || below || above;
}

PatchFlattener::PatchFlattener(const CurvePatches& patches, const PatchFlattening& how) : patches_(patches), how_(how) {
    const Curve& c = patches.curve();
    sampled_ = c.kind == CurveKind::Polynomial && c.points.size() > static_cast<size_t>(kMaxPolynomialBezierDegree) + 1;
}

FlatPatch PatchFlattener::flatten(size_t j) {
    out_.clear();
    bool clipped = false;
    const Curve& c = patches_.curve();
    if (sampled_) {
        flattenSampled(j);
    } else {
        const std::span<const Point> P = patches_.controls(j, ctrl_, &weights_);
        mapped_.clear();
        for (const Point& p : P) mapped_.push_back(how_.map.apply(p));
        const Domain d = patches_.interval(j);
        clipped = how_.clip && allBeyondOneSide(mapped_, *how_.clip);
        if (clipped) {
            // Off screen: a chord (its ends are on the curve) is all that is needed to keep joints and parameters.
            out_.push_back({mapped_.front(), d.t0});
            out_.push_back({mapped_.back(), d.t1});
        } else if (!weights_.empty()) {
            // A rational piece (NURBS): the hull bound of flattenRationalBezier (the map is affine, so mapping the
            // projected points with their weights maps the curve).
            flattenRationalBezier(mapped_, weights_, how_.tol, d.t0, d.t1, out_, true);
        } else {
            flattenBezier(mapped_, how_.tol, d.t0, d.t1, out_, true);
        }
        if (c.kind == CurveKind::Polynomial)  // vertices on the barycentric form, not on its rounded Bezier form
            for (FlatVertex& v : out_) v.p = how_.map.apply(polynomialEval(c.points, v.t));
    }
    concatenated_ += concatenated_ == 0 ? out_.size() : out_.size() - 1;
    return {j, out_, clipped};
}

namespace {

double segDistance(const Point& p, const Point& a, const Point& b) {
    const Point ab = b - a;
    const double l2 = glm::dot(ab, ab);
    double s = l2 > 0 ? glm::dot(p - a, ab) / l2 : 0.0;
    s = std::clamp(s, 0.0, 1.0);
    const Point d = p - (a + s * ab);
    return std::sqrt(glm::dot(d, d));
}

}  // namespace

// Knot interval j of a polynomial too high in degree for its Bezier form: halved until 15 interior samples of each
// segment are within tol of its chord (or beyond one side of the clip box), to depth 40.
void PatchFlattener::flattenSampled(size_t j) {
    const Curve& c = patches_.curve();
    const AxisMap& map = how_.map;
    const size_t m = c.points.size() - 1;
    auto at = [&](double t) { return map.apply(polynomialEval(c.points, t)); };
    struct Span {
        double a, b;
        Point pa, pb;
        int depth;
    };
    const double a = static_cast<double>(j) / m, b = static_cast<double>(j + 1) / m;
    out_.push_back({map.apply(c.points[j]), a});
    const size_t before = concatenated_ == 0 ? 0 : concatenated_ - 1;  // vertices of the earlier patches, as joined
    std::vector<Span> stack{{a, b, map.apply(c.points[j]), map.apply(c.points[j + 1]), 0}};
    while (!stack.empty()) {
        const Span s = stack.back();
        stack.pop_back();
        bool ok = s.depth >= 40 || before + out_.size() >= kMaxSampledFlattenVertices;
        if (!ok) {
            Point samples[17];
            samples[0] = s.pa;
            samples[16] = s.pb;
            for (int k = 1; k < 16; ++k) samples[k] = at(s.a + (s.b - s.a) * k / 16.0);
            ok = how_.clip && allBeyondOneSide(samples, *how_.clip);
            for (int k = 1; k < 16 && !ok; ++k)
                if (segDistance(samples[k], s.pa, s.pb) > how_.tol) break;
                else if (k == 15) ok = true;
        }
        if (ok) {
            out_.push_back({s.pb, s.b});
            continue;
        }
        const double mid = 0.5 * (s.a + s.b);
        const Point pm = at(mid);
        stack.push_back({mid, s.b, pm, s.pb, s.depth + 1});
        stack.push_back({s.a, mid, s.pa, pm, s.depth + 1});
    }
}

// ---------------------------------------------------------------------------------------------------------
// The whole curve (curve.hpp's functions)

std::vector<BezierPiece> curveBezierPieces(const Curve& c) {
    std::vector<BezierPiece> pieces;
    if (curveProblem(c)) return pieces;
    const CurvePatches patches(c);
    for (size_t j = 0; j < patches.count(); ++j) pieces.push_back(patches.patch(j));
    return pieces;
}

std::vector<double> curveJoints(const Curve& c) {
    const CurvePatches patches(c);
    std::vector<double> joints;
    for (size_t i = 0; i < patches.jointCount(); ++i) joints.push_back(patches.jointParameter(i));
    return joints;
}

std::vector<FlatVertex> flattenCurveMapped(const Curve& c, double tol, const AxisMap& map,
                                           const std::optional<Box2>& clip) {
    std::vector<FlatVertex> out;
    if (curveProblem(c)) return out;
    flattenPatches(CurvePatches(c), PatchFlattening{tol, map, clip}, [&](const FlatPatch& p) {
        out.insert(out.end(), p.vertices.begin() + (p.index == 0 ? 0 : 1), p.vertices.end());  // joints once
    });
    return out;
}

std::vector<FlatVertex> flattenCurve(const Curve& c, double tol) { return flattenCurveMapped(c, tol, AxisMap{}); }

}  // namespace splinelab
