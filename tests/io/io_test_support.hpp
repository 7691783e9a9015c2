// Helpers for document and export tests: files in a scratch folder, running the executable, and the curves'
// closed forms written here from the lecture's formulas, independently of src/curves.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "curves/curve.hpp"

namespace splinelab::iotest {

inline std::string readText(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

inline void writeText(const std::filesystem::path& p, const std::string& text) {
    std::ofstream f(p, std::ios::binary);
    f << text;
}

// A fresh folder per test, removed afterwards.
class ScratchDir {
public:
    ScratchDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = std::string(info->test_suite_name()) + "." + info->name();
        std::replace(name.begin(), name.end(), '/', '_');
        path_ = std::filesystem::temp_directory_path() / ("splinelab-io-" + std::to_string(::getpid()) + "-" + name);
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::permissions(path_, std::filesystem::perms::owner_all, std::filesystem::perm_options::add, ec);
        std::filesystem::remove_all(path_, ec);
    }
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& e : std::filesystem::directory_iterator(path_)) names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

private:
    std::filesystem::path path_;
};

inline double dist(const Point& a, const Point& b) {
    const Point d = a - b;
    return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

inline double scaleOf(const Curve& c) {
    double s = 1;
    for (const Point& p : c.points) s = std::max({s, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    return s;
}

// ---- Closed forms, from the lecture, in long double ----

struct PointLD {
    long double x = 0, y = 0, z = 0;
    Point toPoint() const { return Point(double(x), double(y), double(z)); }
};
inline PointLD operator*(long double w, const Point& p) { return {w * p.x, w * p.y, w * p.z}; }
inline PointLD& operator+=(PointLD& a, const PointLD& b) {
    a.x += b.x;
    a.y += b.y;
    a.z += b.z;
    return a;
}

// sum_i P_i C(n,i) mu^i (1-mu)^(n-i)
inline Point bernsteinSum(const std::vector<Point>& P, long double mu) {
    const int n = int(P.size()) - 1;
    PointLD s;
    for (int i = 0; i <= n; ++i) {
        long double c = 1;
        for (int k = 1; k <= i; ++k) c = c * (n - i + k) / k;
        s += (c * std::pow(mu, (long double)i) * std::pow(1 - mu, (long double)(n - i))) * P[size_t(i)];
    }
    return s.toPoint();
}

// Lagrange interpolation through (nodes[i], P[i]).
inline Point lagrange(const std::vector<long double>& nodes, const std::vector<Point>& P, long double u) {
    PointLD s;
    for (size_t i = 0; i < P.size(); ++i) {
        long double w = 1;
        for (size_t k = 0; k < P.size(); ++k)
            if (k != i) w *= (u - nodes[k]) / (nodes[i] - nodes[k]);
        s += w * P[i];
    }
    return s.toPoint();
}

// The Hermite basis: P(mu) = (2mu^3 - 3mu^2 + 1) P0 + (mu^3 - 2mu^2 + mu) T0 + (-2mu^3 + 3mu^2) P1 + (mu^3 - mu^2) T1.
inline Point hermiteBasis(const Point& p0, const Point& t0, const Point& p1, const Point& t1, long double mu) {
    const long double m2 = mu * mu, m3 = m2 * mu;
    PointLD s;
    s += (2 * m3 - 3 * m2 + 1) * p0;
    s += (m3 - 2 * m2 + mu) * t0;
    s += (-2 * m3 + 3 * m2) * p1;
    s += (m3 - m2) * t1;
    return s.toPoint();
}

// Default gradients of the issue: (P[i+1] - P[i-1]) / 2 inside, one-sided at open ends, wrapped when closed.
inline std::vector<Point> hermiteGradients(const Curve& c) {
    const size_t n = c.points.size();
    std::vector<Point> g(n);
    for (size_t i = 0; i < n; ++i) {
        if (i < c.tangents.size() && c.tangents[i]) {
            g[i] = *c.tangents[i];
        } else if (c.closed) {
            g[i] = (c.points[(i + 1) % n] - c.points[(i + n - 1) % n]) / 2.0;
        } else if (i == 0) {
            g[i] = c.points[1] - c.points[0];
        } else if (i == n - 1) {
            g[i] = c.points[n - 1] - c.points[n - 2];
        } else {
            g[i] = (c.points[i + 1] - c.points[i - 1]) / 2.0;
        }
    }
    return g;
}

// The domain the issue fixes for each kind.
inline std::pair<double, double> specDomain(const Curve& c) {
    const size_t n = c.points.size();
    switch (c.kind) {
        case CurveKind::BezierSpline: return {0.0, double((n - 1) / 3)};
        case CurveKind::Hermite: return {0.0, double(c.closed ? n : n - 1)};
        case CurveKind::Parabola: {
            const double lo = std::min({c.points[0].x, c.points[1].x, c.points[2].x});
            const double hi = std::max({c.points[0].x, c.points[1].x, c.points[2].x});
            return {lo, hi};
        }
        case CurveKind::Bezier:
        case CurveKind::Quadratic:
        case CurveKind::Polynomial: return {0.0, 1.0};
        case CurveKind::BSpline:
        case CurveKind::NaturalCubic:
        case CurveKind::CatmullRom: break;  // the families' tests carry their own
    }
    return {0.0, 1.0};
}

// The curve at t by its closed form.
inline Point closedForm(const Curve& c, double t) {
    const size_t n = c.points.size();
    switch (c.kind) {
        case CurveKind::Bezier: return bernsteinSum(c.points, t);
        case CurveKind::BezierSpline: {
            const size_t k = (n - 1) / 3;
            const size_t j = std::min(k - 1, size_t(std::max(0.0, std::floor(t))));
            return bernsteinSum({c.points.begin() + long(3 * j), c.points.begin() + long(3 * j + 4)}, (long double)t - j);
        }
        case CurveKind::Hermite: {
            const size_t count = c.closed ? n : n - 1;
            const size_t j = std::min(count - 1, size_t(std::max(0.0, std::floor(t))));
            const auto g = hermiteGradients(c);
            return hermiteBasis(c.points[j], g[j], c.points[(j + 1) % n], g[(j + 1) % n], (long double)t - j);
        }
        case CurveKind::Quadratic: return lagrange({0.0L, 0.5L, 1.0L}, c.points, t);
        case CurveKind::Parabola: {
            const std::vector<long double> xs = {c.points[0].x, c.points[1].x, c.points[2].x};
            long double y = 0;
            for (size_t i = 0; i < 3; ++i) {
                long double w = 1;
                for (size_t k = 0; k < 3; ++k)
                    if (k != i) w *= ((long double)t - xs[k]) / (xs[i] - xs[k]);
                y += w * c.points[i].y;
            }
            return Point(t, double(y), 0);
        }
        case CurveKind::Polynomial: {
            std::vector<long double> nodes;
            for (size_t i = 0; i < n; ++i) nodes.push_back((long double)i / (n - 1));
            return lagrange(nodes, c.points, t);
        }
        case CurveKind::BSpline:
        case CurveKind::NaturalCubic:
        case CurveKind::CatmullRom: break;  // the families' tests carry their own independent forms
    }
    return Point(0);
}

// ---- Running the executable ----

struct RunResult {
    int status = -1;  // exit status, or -1 if it did not exit normally
    std::string out, err;
};

inline std::string shellQuote(const std::string& s) {
    std::string r = "'";
    for (char ch : s) r += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return r + "'";
}

// Runs a shell command line, capturing its standard output and error through files in dir.
inline RunResult runShell(const std::string& commandLine, const std::filesystem::path& dir) {
    const auto outPath = dir / ".stdout", errPath = dir / ".stderr";
    const std::string cmd = commandLine + " >" + shellQuote(outPath.string()) + " 2>" + shellQuote(errPath.string());
    const int raw = std::system(cmd.c_str());
    RunResult r;
    r.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
    r.out = readText(outPath);
    r.err = readText(errPath);
    std::filesystem::remove(outPath);
    std::filesystem::remove(errPath);
    return r;
}

// A command's refusal of bad input: exit status 2, nothing on stdout, and exactly one line on stderr that starts
// with "splinelab: " and contains what.
inline void expectBadInput(const RunResult& r, const std::string& what) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err.rfind("splinelab: ", 0), 0u) << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.back(), '\n');
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

// A test of a command on doc.json, a document (text) in a scratch folder: run(args) runs the executable exe with
// args in that folder; doc() is doc.json's path, quoted for the shell.
class CommandOnDocument : public ::testing::Test {
protected:
    CommandOnDocument(std::string exe, const std::string& text) : exe_(std::move(exe)), docPath_((dir_ / "doc.json").string()) {
        writeText(docPath_, text);
    }
    RunResult run(const std::string& args) { return runShell(shellQuote(exe_) + " " + args, dir_.path()); }
    std::string doc() const { return shellQuote(docPath_); }

    ScratchDir dir_;
    std::string exe_;
    std::string docPath_;
};

inline bool onPath(const std::string& tool) {
    return std::system(("command -v " + tool + " >/dev/null 2>&1").c_str()) == 0;
}

}  // namespace splinelab::iotest
