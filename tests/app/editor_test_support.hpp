// Helpers for editor tests: small documents with known pixel positions, a temporary folder, and an environment
// variable set for one scope.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <random>
#include <string>
#include <utility>

#include "editor/files/document_files.hpp"
#include "editor/model/editor_state.hpp"

namespace splinelab::test {

// A 800 x 600 window on the view [0, 800] x [0, 600]: one world unit per pixel, world (x, y) at pixel
// (x, 600 - y) by the render mapping column = (x - x0) / (x1 - x0) * W, row = (y1 - y) / (y1 - y0) * H.
inline constexpr int kW = 800, kH = 600;
inline glm::dvec2 px(double x, double y) { return {x, kH - y}; }

inline Curve makeCurve(CurveKind kind, std::vector<Point> pts, std::string name = "") {
    Curve c;
    c.kind = kind;
    c.points = std::move(pts);
    c.name = std::move(name);
    return c;
}

inline EditorState stateWith(std::vector<Curve> curves) {
    Document doc;
    doc.view = Box2{{0, 0}, {kW, kH}};
    doc.curves = std::move(curves);
    return makeEditorState(std::move(doc), "", {kW, kH});
}

// The distance from q to the curve's points with t in [t0, t1]: the nearest of 1000 samples, then golden section
// on the squared distance between its neighbours (which resolves distances far below 1e-9 of a curve's size).
inline double distanceToCurve(const Curve& c, const Point& q, double t0, double t1) {
    auto d2 = [&](double t) {
        const Point d = curveEval(c, t) - q;
        return d.x * d.x + d.y * d.y + d.z * d.z;
    };
    constexpr int kSamples = 1000;
    int best = 0;
    for (int i = 1; i <= kSamples; ++i)
        if (d2(t0 + (t1 - t0) * i / kSamples) < d2(t0 + (t1 - t0) * best / kSamples)) best = i;
    double a = t0 + (t1 - t0) * std::max(best - 1, 0) / kSamples, b = t0 + (t1 - t0) * std::min(best + 1, kSamples) / kSamples;
    const double g = (std::sqrt(5.0) - 1) / 2;
    for (int it = 0; it < 200 && b - a > 0; ++it) {
        const double x1 = b - g * (b - a), x2 = a + g * (b - a);
        if (d2(x1) <= d2(x2)) b = x2;
        else a = x1;
    }
    return std::sqrt(std::min({d2(a), d2(b), d2((a + b) / 2)}));
}

// The larger one-sided distance between two curves over parameter ranges, from n + 1 samples of each.
inline double curveDeviation(const Curve& a, Domain da, const Curve& b, Domain db, int n = 200) {
    double worst = 0;
    for (int i = 0; i <= n; ++i) {
        worst = std::max(worst, distanceToCurve(b, curveEval(a, da.t0 + (da.t1 - da.t0) * i / n), db.t0, db.t1));
        worst = std::max(worst, distanceToCurve(a, curveEval(b, db.t0 + (db.t1 - db.t0) * i / n), da.t0, da.t1));
    }
    return worst;
}

inline std::filesystem::path tempDir(const std::string& name) {
    std::random_device rd;
    auto dir = std::filesystem::temp_directory_path() / ("splinelab-" + name + "-" + std::to_string(rd()));
    std::filesystem::create_directories(dir);
    return dir;
}

// Sets (or, with nullptr, unsets) an environment variable for one scope, and gives it back its old value (or
// unsets it again) when the scope ends.
class ScopedEnv {
public:
    ScopedEnv(std::string name, const char* value) : name_(std::move(name)) {
        if (const char* old = std::getenv(name_.c_str())) old_ = old;
        if (value) ::setenv(name_.c_str(), value, 1);
        else ::unsetenv(name_.c_str());
    }
    ~ScopedEnv() {
        if (old_) ::setenv(name_.c_str(), old_->c_str(), 1);
        else ::unsetenv(name_.c_str());
    }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    std::string name_;
    std::optional<std::string> old_;
};

}  // namespace splinelab::test
