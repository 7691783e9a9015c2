// Arc length by adaptive Gauss-Legendre per piece, and its inverse by Newton's method with a bisection bracket.
#include "curves/arc_length.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

namespace splinelab {

namespace {

double norm(const Point& v) { return std::sqrt(glm::dot(v, v)); }

struct GaussLegendre16 {
    std::array<double, 16> x{}, w{};  // on [-1, 1]
    GaussLegendre16() {
        // Newton on P_16 in long double from Chebyshev guesses: the nodes to full double precision.
        constexpr int n = 16;
        for (int i = 0; i < n; ++i) {
            long double z = std::cos(3.14159265358979323846264338327950288L * (i + 0.75L) / (n + 0.5L)), dp = 0;
            for (int it = 0; it < 100; ++it) {
                long double p0 = 1, p1 = z;
                for (int k = 2; k <= n; ++k) {
                    const long double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n * (z * p1 - p0) / (z * z - 1);
                const long double dz = p1 / dp;
                z -= dz;
                if (std::abs(dz) < 1e-30L) break;
            }
            x[static_cast<size_t>(i)] = static_cast<double>(z);
            w[static_cast<size_t>(i)] = static_cast<double>(2 / ((1 - z * z) * dp * dp));
        }
    }
};
const GaussLegendre16& gauss16() {
    static const GaussLegendre16 g;
    return g;
}


}  // namespace

double ArcLength::speed(size_t piece, double t) const {
    (void)piece;
    if (pc_.derivOverride) return norm(pc_.derivOverride(t));
    if (!cur_.weights.empty()) return norm(pieceJet(cur_, muOf(cur_, t)).d1);
    // The derivative's control points, prepared when the piece was selected.
    const double mu = muOf(cur_, t);
    const size_t n = d1_.size();
    if (n <= 16) {
        Point h[16];
        std::copy(d1_.begin(), d1_.end(), h);
        for (size_t level = n - 1; level > 0; --level)
            for (size_t i = 0; i < level; ++i) h[i] += mu * (h[i + 1] - h[i]);
        return norm(h[0]);
    }
    std::vector<Point> h(d1_);
    for (size_t level = n - 1; level > 0; --level)
        for (size_t i = 0; i < level; ++i) h[i] += mu * (h[i + 1] - h[i]);
    return norm(h[0]);
}

ArcLength::ArcLength(const PiecedCurve& pc) : pc_(pc) {
    if (pc_.count == 0) return;
    // A lower bound on the length: the chords through every piece's ends and midpoint.
    double lower = 0.0;
    cum_.reserve(pc_.count);
    for (size_t i = 0; i < pc_.count; ++i) {
        pc_.piece(i, cur_);
        if (i == 0) t0_ = cur_.t0;
        t1_ = cur_.t1;
        const Point m = pieceJet(cur_, 0.5).p;
        lower += norm(m - cur_.ctrl.front()) + norm(cur_.ctrl.back() - m);
    }
    curIndex_ = static_cast<size_t>(-1);
    rate_ = kArcLengthRelTol * lower / std::max(t1_ - t0_, 1e-300);
    len_.reserve(pc_.count);
    double sum = 0.0;
    for (size_t i = 0; i < pc_.count; ++i) {
        select(i);
        len_.push_back(integrate(cur_.t0, cur_.t1));
        sum += len_.back();
        cum_.push_back(sum);
    }
}

void ArcLength::refreshPieces(std::span<const std::pair<size_t, size_t>> ranges) {
    curIndex_ = static_cast<size_t>(-1);  // the selected piece's control points may have moved
    size_t first = len_.size();
    for (const auto& [from, end] : ranges)
        for (size_t i = from; i < std::min(end, len_.size()); ++i) {
            select(i);
            len_[i] = integrate(cur_.t0, cur_.t1);
            first = std::min(first, i);
        }
    curIndex_ = static_cast<size_t>(-1);
    double sum = first > 0 && first < len_.size() ? cum_[first - 1] : 0.0;
    for (size_t i = first; i < len_.size(); ++i) cum_[i] = sum += len_[i];
}

double ArcLength::gauss(double a, double b) const {
    const GaussLegendre16& g = gauss16();
    const double h = 0.5 * (b - a), c = 0.5 * (a + b);
    double s = 0.0;
    for (size_t k = 0; k < 16; ++k) s += g.w[k] * speed(curIndex_, c + h * g.x[k]);
    return s * h;
}

double ArcLength::integrate(double a, double b) const {
    if (!(b > a)) return 0.0;
    struct Panel {
        double a, b, whole;
        int depth;
    };
    std::array<Panel, 128> stack;
    size_t top = 0;
    stack[top++] = {a, b, gauss(a, b), 0};
    double sum = 0.0;
    const double minWidth = (cur_.t1 - cur_.t0) * 0x1p-40;
    while (top > 0) {
        const Panel p = stack[--top];
        const double m = 0.5 * (p.a + p.b);
        const double l = gauss(p.a, m), r = gauss(m, p.b);
        const double fine = l + r;
        if (std::abs(fine - p.whole) <= std::max(kArcLengthRelTol * fine, rate_ * (p.b - p.a)) ||
            p.b - p.a < minWidth || top + 2 > stack.size()) {
            sum += fine;
            continue;
        }
        stack[top++] = {m, p.b, r, p.depth + 1};
        stack[top++] = {p.a, m, l, p.depth + 1};
    }
    return sum;
}

size_t ArcLength::locate(double t) const { return pieceHolding(pc_, t); }

void ArcLength::select(size_t i) const {
    if (curIndex_ == i) return;
    pc_.piece(i, cur_);
    curIndex_ = i;
    d1_.clear();
    const double n = static_cast<double>(cur_.ctrl.size()) - 1, s = n / (cur_.t1 - cur_.t0);
    for (size_t k = 0; k + 1 < cur_.ctrl.size(); ++k) d1_.push_back(s * (cur_.ctrl[k + 1] - cur_.ctrl[k]));
    if (d1_.empty()) d1_.push_back(Point(0.0));
}

double ArcLength::at(double t) const {
    if (pc_.count == 0) return 0.0;
    t = std::clamp(t, t0_, t1_);
    const size_t i = locate(t);
    select(i);
    return (i > 0 ? cum_[i - 1] : 0.0) + integrate(cur_.t0, t);
}

double ArcLength::paramAt(double s) const {
    if (pc_.count == 0) return t0_;
    if (s <= 0.0) return t0_;
    if (s >= total()) return t1_;
    const size_t i = static_cast<size_t>(std::upper_bound(cum_.begin(), cum_.end(), s) - cum_.begin());
    select(std::min(i, pc_.count - 1));
    const double base = i > 0 ? cum_[i - 1] : 0.0, want = s - base, len = cum_[curIndex_] - base;
    double lo = cur_.t0, hi = cur_.t1;
    // Newton from the linear guess, the length carried from iterate to iterate; bisection when a step leaves the
    // bracket or the speed vanishes.
    double t = lo + (hi - lo) * (len > 0 ? want / len : 0.5), f = integrate(lo, t) - want;
    const double tol = 1e-13 * std::max(total(), 1e-300);
    for (int it = 0; it < 100 && std::abs(f) > tol; ++it) {
        if (f > 0) hi = t;
        else lo = t;
        const double v = speed(curIndex_, t);
        double next = v > 0 ? t - f / v : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        f += next > t ? integrate(t, next) : -integrate(next, t);
        t = next;
        if (hi - lo <= 4e-16 * std::max(1.0, std::abs(t))) break;
    }
    return t;
}

double curveLength(const Curve& c) { return ArcLength(c).total(); }

}  // namespace splinelab
