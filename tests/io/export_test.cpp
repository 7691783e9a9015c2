// The exporters, read back: CSV and JSON rows are the curve at their t (to the bit, and against the closed
// forms of the lecture), t follows the domain rule of every kind, SVG is XML whose path commands reproduce
// the curve, OBJ's line elements index its vertices.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "io/document.hpp"
#include "io/export.hpp"
#include "curves/test_support.hpp"
#include "io_test_support.hpp"

using namespace splinelab;
using namespace splinelab::iotest;

namespace {

// One curve of every kind in 2D, and 3D ones, with a view (so that the SVG's flip is known here).
const char* kEveryKind = R"({"splinelab": 1, "view": {"min": [-100, -200], "max": [600, 400]},
  "curves": [
    {"name": "bezier5", "kind": "bezier", "points": [[0, 0], [100, 200], [300, 250], [400, 0], [500, 90]]},
    {"name": "bezier4", "kind": "bezier", "points": [[0, 0], [100, 200], [300, 250], [400, 0]]},
    {"name": "bezier3", "kind": "bezier", "points": [[0, 0], [100, 200], [300, 250]]},
    {"name": "bezier2", "kind": "bezier", "points": [[0, 0], [300, 250]]},
    {"name": "spline", "kind": "bezier-spline", "points": [[0, 0], [50, 100], [100, 100], [150, 0], [200, -100], [250, -100], [300, 0]]},
    {"name": "hermite", "kind": "hermite", "points": [[0, 0], [100, 150], [250, 100], [300, 0]]},
    {"name": "hermite-tangents", "kind": "hermite", "points": [[0, 0], [100, 150], [250, 100]], "tangents": [[0, 300], null, [100, -50]]},
    {"name": "hermite-closed", "kind": "hermite", "points": [[0, 0], [200, 0], [200, 200], [0, 200]], "closed": true},
    {"name": "quadratic", "kind": "quadratic", "points": [[0, 0], [150, 200], [300, 50]]},
    {"name": "parabola", "kind": "parabola", "points": [[40, 10], [-20, 80], [100, -30]]},
    {"name": "polynomial", "kind": "polynomial", "points": [[0, 0], [80, 120], [160, -40], [240, 90], [320, 0]]},
    {"name": "cubic-polynomial", "kind": "polynomial", "points": [[0, 0], [80, 120], [160, -40], [240, 90]]}
  ]})";

const char* k3D = R"({"splinelab": 1, "curves": [
    {"kind": "bezier", "points": [[0, 0, 0], [1, 2, 3], [2, 0, 1], [3, 3, 3], [4, 0, 0]]},
    {"kind": "bezier-spline", "points": [[0, 0, 0], [1, 1, 1], [2, 1, 2], [3, 0, 3]]},
    {"kind": "hermite", "points": [[0, 0, 5], [10, 15, 5], [25, 10, -5]], "tangents": [null, [1, 2, 3], null]},
    {"kind": "hermite", "points": [[0, 0, 0], [1, 0, 1], [1, 1, 2]], "closed": true},
    {"kind": "quadratic", "points": [[0, 0, 5], [150, 200, -20], [300, 50, 30]]},
    {"kind": "polynomial", "points": [[0, 0, 0], [1, 1, 1], [2, 0, 4], [3, 1, 9], [4, 0, 16], [5, 1, 25]]},
    {"kind": "parabola", "points": [[0, 0], [1, 1], [2, 4]]}
  ]})";

Document load(const char* text) {
    const LoadResult r = parseDocument(text, "test.json");
    EXPECT_TRUE(r.document) << r.error;
    return r.document.value_or(Document{});
}

double number(std::string_view s) {
    double v = std::numeric_limits<double>::quiet_NaN();
    const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
    EXPECT_TRUE(res.ec == std::errc() && res.ptr == s.data() + s.size()) << "not a number: '" << s << "'";
    return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> parts;
    std::string cur;
    for (char ch : s) {
        if (ch == sep) {
            parts.push_back(cur);
            cur.clear();
        } else {
            cur += ch;
        }
    }
    parts.push_back(cur);
    return parts;
}

struct Row {
    double t;
    Point p;
};

// Parses the CSV export: header, then rows grouped by curve index (which must ascend).
std::vector<std::vector<Row>> parseCsv(const std::string& text, bool expect3D, std::size_t curves) {
    std::vector<std::vector<Row>> rows(curves);
    const auto lines = split(text, '\n');
    EXPECT_EQ(lines.front(), expect3D ? "curve,t,x,y,z" : "curve,t,x,y");
    EXPECT_EQ(lines.back(), "") << "ends with a newline";
    int last = -1;
    for (std::size_t i = 1; i + 1 < lines.size(); ++i) {
        const auto f = split(lines[i], ',');
        EXPECT_EQ(f.size(), expect3D ? 5u : 4u) << lines[i];
        if (f.size() < 4) continue;
        const int c = std::stoi(f[0]);
        EXPECT_GE(c, last) << "curves in order";
        last = c;
        EXPECT_LT(static_cast<std::size_t>(c), curves);
        rows[static_cast<std::size_t>(c)].push_back({number(f[1]), Point(number(f[2]), number(f[3]), expect3D && f.size() == 5 ? number(f[4]) : 0.0)});
    }
    return rows;
}

void expectOnCurve(const Curve& c, const Row& r) {
    const Point exact = curveEval(c, r.t);
    EXPECT_EQ(r.p.x, exact.x) << "t = " << r.t;
    EXPECT_EQ(r.p.y, exact.y) << "t = " << r.t;
    EXPECT_EQ(r.p.z, c.dim == 3 ? exact.z : 0.0) << "t = " << r.t;
    EXPECT_LE(dist(r.p, closedForm(c, r.t)), 1e-9 * scaleOf(c)) << "closed form at t = " << r.t;
}

void expectSamples(const Document& doc, const std::string& csv, bool expect3D, int n) {
    const auto rows = parseCsv(csv, expect3D, doc.curves.size());
    for (std::size_t i = 0; i < doc.curves.size(); ++i) {
        const Curve& c = doc.curves[i];
        SCOPED_TRACE("curve " + std::to_string(i) + " (" + std::string(kindName(c.kind)) + " " + c.name + ")");
        const auto [t0, t1] = specDomain(c);
        ASSERT_EQ(rows[i].size(), static_cast<std::size_t>(n));
        EXPECT_EQ(rows[i].front().t, t0) << "the domain starts where the kind's rule says";
        EXPECT_EQ(rows[i].back().t, t1) << "and ends there";
        for (int k = 0; k < n; ++k) {
            const double expected = t0 + (t1 - t0) * k / (n - 1);
            EXPECT_NEAR(rows[i][static_cast<std::size_t>(k)].t, expected, 1e-15 * std::max({1.0, std::abs(t0), std::abs(t1)}))
                << "evenly spaced, k = " << k;
            expectOnCurve(c, rows[i][static_cast<std::size_t>(k)]);
        }
    }
}

TEST(ExportCsv, SamplesOfEveryKindIn2D) {
    const Document doc = load(kEveryKind);
    for (int n : {2, 3, 17, 200}) {
        SCOPED_TRACE("samples " + std::to_string(n));
        expectSamples(doc, exportDocument(doc, ExportFormat::Csv, ExportSampling{n, 0}), false, n);
    }
}

TEST(ExportCsv, SamplesOfEveryKindIn3D) {
    const Document doc = load(k3D);
    expectSamples(doc, exportDocument(doc, ExportFormat::Csv, ExportSampling{33, 0}), true, 33);
}

TEST(ExportCsv, KnotsOfInterpolatingKindsAreAtTheirParameters) {
    // With samples at the knots' parameters, the rows are the knots (a closed form needs no library here).
    const Document doc = load(R"({"splinelab": 1, "curves": [
        {"kind": "polynomial", "points": [[0, 0], [80, 120], [160, -40], [240, 90], [320, 0]]},
        {"kind": "quadratic", "points": [[0, 0], [150, 200], [300, 50]]},
        {"kind": "hermite", "points": [[0, 0], [100, 150], [250, 100], [300, 0]]},
        {"kind": "parabola", "points": [[0, 10], [50, 80], [100, -30]]}]})");
    const auto rowsOf = [&](int n) { return parseCsv(exportDocument(doc, ExportFormat::Csv, ExportSampling{n, 0}), false, 4); };
    const auto five = rowsOf(5), three = rowsOf(3), four = rowsOf(4);
    for (std::size_t k = 0; k < 5; ++k) EXPECT_LE(dist(five[0][k].p, doc.curves[0].points[k]), 1e-9 * 320);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_LE(dist(three[1][k].p, doc.curves[1].points[k]), 1e-9 * 300);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_LE(dist(four[2][k].p, doc.curves[2].points[k]), 1e-9 * 300);
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(three[3][k].t, doc.curves[3].points[k].x) << "a parabola's t is its x";
        EXPECT_LE(dist(three[3][k].p, doc.curves[3].points[k]), 1e-9 * 100);
    }
}

TEST(ExportCsv, BezierIsTheBernsteinSum) {
    // B(1/2) of (0,0), (1,2), (3,2), (4,0) is (0 + 3 + 9 + 4) / 8, (0 + 6 + 6 + 0) / 8 = (2, 1.5): exact in binary.
    const Document doc = load(R"({"splinelab": 1, "curves": [{"kind": "bezier", "points": [[0, 0], [1, 2], [3, 2], [4, 0]]}]})");
    const auto rows = parseCsv(exportDocument(doc, ExportFormat::Csv, ExportSampling{3, 0}), false, 1);
    ASSERT_EQ(rows[0].size(), 3u);
    EXPECT_EQ(rows[0][1].t, 0.5);
    EXPECT_EQ(rows[0][1].p, Point(2, 1.5, 0));
    EXPECT_EQ(rows[0][2].p, Point(4, 0, 0));
}

TEST(ExportCsv, TwoDimensionalCurvesGetZeroZInA3DDocument) {
    const Document doc = load(R"({"splinelab": 1, "curves": [
        {"kind": "bezier", "points": [[0, 0], [1, 1]]}, {"kind": "bezier", "points": [[0, 0, 1], [1, 1, 2]]}]})");
    const std::string csv = exportDocument(doc, ExportFormat::Csv, ExportSampling{2, 0});
    EXPECT_EQ(csv, "curve,t,x,y,z\n0,0,0,0,0\n0,1,1,1,0\n1,0,0,0,1\n1,1,1,1,2\n");
}

TEST(ExportCsv, NumbersRoundTripExactly) {
    // (0.1, 1/3) to (0.7, 2/3): the line at t = 1 is the end point itself, written so that it reads back exactly.
    const Document doc = load(R"({"splinelab": 1, "curves": [{"kind": "bezier", "points": [[0.1, 0.3333333333333333], [0.7, 0.6666666666666666]]}]})");
    const std::string csv = exportDocument(doc, ExportFormat::Csv, ExportSampling{2, 0});
    EXPECT_EQ(csv, "curve,t,x,y\n0,0,0.1,0.3333333333333333\n0,1,0.7,0.6666666666666666\n");
}

// With a tolerance: vertices on the curve at their t, ascending, ends and joints included, and every point of
// the curve within the tolerance of its segment.
void expectFlattening(const Document& doc, const std::string& csv, bool expect3D, double tol) {
    const auto rows = parseCsv(csv, expect3D, doc.curves.size());
    for (std::size_t i = 0; i < doc.curves.size(); ++i) {
        const Curve& c = doc.curves[i];
        SCOPED_TRACE("curve " + std::to_string(i) + " (" + std::string(kindName(c.kind)) + " " + c.name + ")");
        const auto& r = rows[i];
        ASSERT_GE(r.size(), 2u);
        const auto [t0, t1] = specDomain(c);
        EXPECT_EQ(r.front().t, t0);
        EXPECT_EQ(r.back().t, t1);
        for (std::size_t k = 0; k < r.size(); ++k) {
            expectOnCurve(c, r[k]);
            if (k) {
                EXPECT_LT(r[k - 1].t, r[k].t);
            }
        }
        // Joints: integer t of chains and Hermite curves.
        if (c.kind == CurveKind::BezierSpline || c.kind == CurveKind::Hermite) {
            for (double j = t0; j <= t1; j += 1)
                EXPECT_TRUE(std::any_of(r.begin(), r.end(), [&](const Row& v) { return v.t == j; })) << "joint t = " << j;
        }
        for (std::size_t k = 0; k + 1 < r.size(); ++k) {
            const Point a = closedForm(c, r[k].t), b = closedForm(c, r[k + 1].t);
            for (int s = 1; s < 16; ++s) {
                const double t = r[k].t + (r[k + 1].t - r[k].t) * s / 16;
                const Point p = closedForm(c, t), ab = b - a;
                const double l2 = ab.x * ab.x + ab.y * ab.y + ab.z * ab.z;
                double u = l2 > 0 ? ((p - a).x * ab.x + (p - a).y * ab.y + (p - a).z * ab.z) / l2 : 0;
                u = std::clamp(u, 0.0, 1.0);
                EXPECT_LE(dist(p, a + u * ab), tol * (1 + 1e-9) + 1e-12 * scaleOf(c)) << "t = " << t;
            }
        }
    }
}

TEST(ExportCsv, ToleranceOfEveryKind) {
    const Document doc = load(kEveryKind);
    for (double tol : {5.0, 0.25, 1e-3})
        expectFlattening(doc, exportDocument(doc, ExportFormat::Csv, ExportSampling{0, tol}), false, tol);
    const Document doc3 = load(k3D);
    expectFlattening(doc3, exportDocument(doc3, ExportFormat::Csv, ExportSampling{0, 0.01}), true, 0.01);
}

TEST(ExportCsv, DefaultToleranceIsTheViewDiagonalOver6000) {
    const Document doc = load(kEveryKind);  // view 700 x 600
    const double tol = std::hypot(700.0, 600.0) / 6000;
    EXPECT_DOUBLE_EQ(defaultExportTolerance(effectiveView(doc)), tol);
    expectFlattening(doc, exportDocument(doc, ExportFormat::Csv, ExportSampling{}), false, tol);
}

TEST(ExportJson, ParsesAndCarriesNameKindTAndPoints) {
    for (const char* text : {kEveryKind, k3D}) {
        const Document doc = load(text);
        const std::string out = exportDocument(doc, ExportFormat::Json, ExportSampling{9, 0});
        nlohmann::json j;
        ASSERT_NO_THROW(j = nlohmann::json::parse(out)) << out;
        ASSERT_EQ(j["curves"].size(), doc.curves.size());
        for (std::size_t i = 0; i < doc.curves.size(); ++i) {
            const Curve& c = doc.curves[i];
            const auto& jc = j["curves"][i];
            EXPECT_EQ(jc["index"], i);
            EXPECT_EQ(jc["name"], c.name);
            EXPECT_EQ(jc["kind"], std::string(kindName(c.kind)));
            ASSERT_EQ(jc["t"].size(), 9u);
            ASSERT_EQ(jc["points"].size(), 9u);
            for (std::size_t k = 0; k < 9; ++k) {
                const double t = jc["t"][k].get<double>();
                const auto& jp = jc["points"][k];
                ASSERT_EQ(jp.size(), static_cast<std::size_t>(c.dim));
                Row r{t, Point(jp[0].get<double>(), jp[1].get<double>(), c.dim == 3 ? jp[2].get<double>() : 0.0)};
                expectOnCurve(c, r);
            }
            EXPECT_EQ(jc["t"][0].get<double>(), specDomain(c).first);
            EXPECT_EQ(jc["t"][8].get<double>(), specDomain(c).second);
        }
    }
}

TEST(ExportJson, NamesAreEscaped) {
    Document doc;
    Curve c;
    c.kind = CurveKind::Bezier;
    c.points = {Point(0, 0, 0), Point(1, 1, 0)};
    c.name = "a \"quoted\" \\ name\nwith \xE2\x82\xAC";
    doc.curves.push_back(c);
    const auto j = nlohmann::json::parse(exportDocument(doc, ExportFormat::Json, ExportSampling{2, 0}));
    EXPECT_EQ(j["curves"][0]["name"], c.name);
}

TEST(ExportObj, VerticesAndOneLineElementPerCurve) {
    const Document doc = load(k3D);
    const std::string out = exportDocument(doc, ExportFormat::Obj, ExportSampling{5, 0});
    std::vector<Point> v;
    std::vector<std::vector<long>> lines;
    for (const std::string& line : split(out, '\n')) {
        const auto f = split(line, ' ');
        if (f[0] == "v") {
            ASSERT_EQ(f.size(), 4u) << line;
            v.emplace_back(number(f[1]), number(f[2]), number(f[3]));
        } else if (f[0] == "l") {
            lines.emplace_back();
            for (std::size_t k = 1; k < f.size(); ++k) lines.back().push_back(std::stol(f[k]));
        } else {
            EXPECT_TRUE(f[0].empty() || f[0] == "#" || f[0] == "o") << "unexpected OBJ line: " << line;
        }
    }
    ASSERT_EQ(lines.size(), doc.curves.size());
    ASSERT_EQ(v.size(), 5 * doc.curves.size());
    for (std::size_t i = 0; i < lines.size(); ++i) {
        ASSERT_EQ(lines[i].size(), 5u);
        const Curve& c = doc.curves[i];
        const auto [t0, t1] = specDomain(c);
        for (std::size_t k = 0; k < 5; ++k) {
            EXPECT_EQ(lines[i][k], static_cast<long>(5 * i + k + 1)) << "1-based, in order";
            const double t = k == 4 ? t1 : t0 + (t1 - t0) * static_cast<double>(k) / 4;
            EXPECT_LE(dist(v[static_cast<std::size_t>(lines[i][k] - 1)], closedForm(c, t)), 1e-9 * scaleOf(c));
        }
    }
}

// ---- SVG ----

struct SvgPath {
    std::string id;
    std::vector<std::vector<Point>> pieces;  // world coordinates; 2 points: L, 3: Q, 4: C
    bool closed = false;
};

// Reads the d attributes of <path> elements: M, L (one or more points), Q, C, Z with "x,y" pairs.
std::vector<SvgPath> parseSvgPaths(const std::string& svg, double flipY) {
    std::vector<SvgPath> paths;
    std::size_t pos = 0;
    while ((pos = svg.find("<path ", pos)) != std::string::npos) {
        SvgPath path;
        const auto idAt = svg.find("id=\"", pos);
        path.id = svg.substr(idAt + 4, svg.find('"', idAt + 4) - idAt - 4);
        const auto dAt = svg.find(" d=\"", pos);
        const std::string d = svg.substr(dAt + 4, svg.find('"', dAt + 4) - dAt - 4);
        pos = dAt;
        char command = 0;
        Point current(0);
        std::vector<Point> args;
        auto flush = [&]() {
            const std::size_t need = command == 'Q' ? 2 : command == 'C' ? 3 : 1;
            if (command == 'M' && args.size() == 1) {
                current = args[0];
                args.clear();
            }
            while (command != 'M' && args.size() >= need) {
                std::vector<Point> piece{current};
                piece.insert(piece.end(), args.begin(), args.begin() + static_cast<long>(need));
                args.erase(args.begin(), args.begin() + static_cast<long>(need));
                current = piece.back();
                path.pieces.push_back(piece);
            }
        };
        for (const std::string& token : split(d, ' ')) {
            if (token.empty()) continue;
            if (std::isalpha(static_cast<unsigned char>(token[0]))) {
                flush();
                command = token[0];
                if (command == 'Z') path.closed = true;
                const std::string rest = token.substr(1);
                if (rest.empty()) continue;
                const auto xy = split(rest, ',');
                args.emplace_back(number(xy[0]), flipY - number(xy[1]), 0);
            } else {
                const auto xy = split(token, ',');
                EXPECT_EQ(xy.size(), 2u) << token;
                args.emplace_back(number(xy[0]), flipY - number(xy[1]), 0);
            }
            flush();
        }
        paths.push_back(path);
    }
    return paths;
}

// The parameter of the curve's point nearest to p (a scan, then golden-section refinement).
double nearestT(const Curve& c, const Point& p) {
    const auto [t0, t1] = specDomain(c);
    auto d2 = [&](double t) {
        const Point q = closedForm(c, t) - p;
        return q.x * q.x + q.y * q.y;
    };
    const int n = 4000;
    int best = 0;
    for (int k = 1; k <= n; ++k)
        if (d2(t0 + (t1 - t0) * k / n) < d2(t0 + (t1 - t0) * best / n)) best = k;
    double a = t0 + (t1 - t0) * std::max(0, best - 1) / n, b = t0 + (t1 - t0) * std::min(n, best + 1) / n;
    const double g = (std::sqrt(5.0) - 1) / 2;
    for (int it = 0; it < 200 && b - a > 0; ++it) {
        const double x1 = b - g * (b - a), x2 = a + g * (b - a);
        if (d2(x1) < d2(x2)) b = x2;
        else a = x1;
    }
    return (a + b) / 2;
}

Point bezierAt(const std::vector<Point>& P, double mu) { return bernsteinSum(P, mu); }

TEST(ExportSvg, PathCommandsReproduceTheCurve) {
    const Document doc = load(kEveryKind);
    const double tol = 0.5;
    const std::string svg = exportDocument(doc, ExportFormat::Svg, ExportSampling{0, tol});
    EXPECT_NE(svg.find("viewBox=\"-100 0 700 600\""), std::string::npos) << "viewBox min.x 0 width height";
    const auto paths = parseSvgPaths(svg, 400);  // svg_y = view.max.y - y
    ASSERT_EQ(paths.size(), doc.curves.size());
    // The commands that the exact forms fix: a Bezier of 2, 3, 4 points is one L, Q, C; a chain of k patches and
    // a Hermite curve of k patches are k C's; the quadratic and the parabola are quadratic pieces.
    const std::map<std::string, std::pair<std::size_t, std::size_t>> expectedPieces = {
        {"bezier4", {1, 4}}, {"bezier3", {1, 3}}, {"bezier2", {1, 2}},  {"spline", {2, 4}},
        {"hermite", {3, 4}}, {"hermite-tangents", {2, 4}}, {"hermite-closed", {4, 4}}};
    for (std::size_t i = 0; i < doc.curves.size(); ++i) {
        const Curve& c = doc.curves[i];
        SCOPED_TRACE(c.name);
        const SvgPath& path = paths[i];
        EXPECT_EQ(path.id, "curve-" + std::to_string(i));
        ASSERT_FALSE(path.pieces.empty());
        EXPECT_EQ(path.closed, c.closed);
        const double scale = scaleOf(c);
        if (const auto it = expectedPieces.find(c.name); it != expectedPieces.end()) {
            EXPECT_EQ(path.pieces.size(), it->second.first);
            for (const auto& piece : path.pieces) EXPECT_EQ(piece.size(), it->second.second);
        }
        if (c.kind == CurveKind::Quadratic || c.kind == CurveKind::Parabola) {
            for (const auto& piece : path.pieces) EXPECT_EQ(piece.size(), 3u) << "quadratic pieces (Q)";
        }
        if (c.name == "cubic-polynomial") {  // one cubic, possibly split at its knots
            for (const auto& piece : path.pieces) EXPECT_EQ(piece.size(), 4u) << "cubic pieces (C)";
        }
        if (c.name == "bezier5" || c.name == "polynomial") {
            for (const auto& piece : path.pieces) EXPECT_EQ(piece.size(), 2u) << "degree 4 and up: a polyline";
        }

        // Where the spec fixes the parametrisation (patch j on [j, j+1]; one Bezier on [0, 1]), compare at
        // every mu; elsewhere find each piece's ends on the curve and compare the piece with the curve between.
        const bool unitPatches = c.kind == CurveKind::BezierSpline || c.kind == CurveKind::Hermite ||
                                 (c.kind == CurveKind::Bezier && c.points.size() <= 4);
        for (std::size_t j = 0; j < path.pieces.size(); ++j) {
            const auto& piece = path.pieces[j];
            if (piece.size() == 2) {  // a polyline segment: ends on the curve, the curve within tol of it
                const double ta = nearestT(c, piece[0]), tb = nearestT(c, piece[1]);
                EXPECT_LE(dist(closedForm(c, ta), piece[0]), 1e-9 * scale);
                EXPECT_LE(dist(closedForm(c, tb), piece[1]), 1e-9 * scale);
                if (unitPatches) continue;
                for (int s = 1; s < 8; ++s) {
                    const Point p = closedForm(c, ta + (tb - ta) * s / 8), ab = piece[1] - piece[0];
                    const double u = std::clamp(((p - piece[0]).x * ab.x + (p - piece[0]).y * ab.y) / (ab.x * ab.x + ab.y * ab.y), 0.0, 1.0);
                    EXPECT_LE(dist(p, piece[0] + u * ab), tol * (1 + 1e-6));
                }
                continue;
            }
            double ta = static_cast<double>(j), tb = static_cast<double>(j + 1);
            if (!unitPatches) {
                ta = nearestT(c, piece.front());
                tb = nearestT(c, piece.back());
            }
            for (double mu : {0.0, 0.125, 0.25, 0.5, 0.75, 0.875, 1.0})
                EXPECT_LE(dist(bezierAt(piece, mu), closedForm(c, ta + (tb - ta) * mu)), 1e-9 * scale)
                    << "piece " << j << " at mu = " << mu;
        }
        // The pieces chain from one end of the curve to the other.
        const auto [t0, t1] = specDomain(c);
        EXPECT_LE(dist(path.pieces.front().front(), closedForm(c, t0)), 1e-9 * scale);
        EXPECT_LE(dist(path.pieces.back().back(), closedForm(c, t1)), 1e-9 * scale);
    }
}

TEST(ExportSvg, ThreeDimensionalCurvesAreProjectedOnXY) {
    const Document doc = load(k3D);
    const Box2 view = effectiveView(doc);
    const auto paths = parseSvgPaths(exportDocument(doc, ExportFormat::Svg, ExportSampling{}), view.max.y);
    ASSERT_EQ(paths.size(), doc.curves.size());
    const Curve& spline = doc.curves[1];
    ASSERT_EQ(paths[1].pieces.size(), 1u);
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_DOUBLE_EQ(paths[1].pieces[0][k].x, spline.points[k].x);
        EXPECT_NEAR(paths[1].pieces[0][k].y, spline.points[k].y, 1e-12 * 4);
    }
}

TEST(ExportSvg, IsWellFormedXmlAndRenders) {
    ScratchDir dir;
    Document doc = load(kEveryKind);
    doc.curves[0].name = "<odd> & \"name\" 'with' \x01 control";
    doc.curves[1].hidden = true;
    const auto svgPath = dir / "out.svg";
    writeText(svgPath, exportDocument(doc, ExportFormat::Svg, ExportSampling{}));
    if (onPath("xmllint")) {
        const RunResult r = runShell("xmllint --noout " + shellQuote(svgPath.string()), dir.path());
        EXPECT_EQ(r.status, 0) << r.err;
    }
    if (!onPath("rsvg-convert")) GTEST_SKIP() << "rsvg-convert (librsvg2-bin) is not installed";
    const RunResult r = runShell("rsvg-convert -o " + shellQuote((dir / "out.png").string()) + " " + shellQuote(svgPath.string()), dir.path());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "out.png"));
    EXPECT_GT(std::filesystem::file_size(dir / "out.png"), 100u);
}

TEST(ExportSvg, AnEmptyDocumentIsAnEmptyPicture) {
    const std::string svg = exportDocument(Document{}, ExportFormat::Svg, ExportSampling{});
    EXPECT_NE(svg.find("viewBox=\"-1 0 2 2\""), std::string::npos) << svg;
    EXPECT_EQ(svg.find("<path"), std::string::npos);
}

TEST(ExportFormats, Names) {
    EXPECT_EQ(exportFormatFromName("csv"), ExportFormat::Csv);
    EXPECT_EQ(exportFormatFromName("json"), ExportFormat::Json);
    EXPECT_EQ(exportFormatFromName("svg"), ExportFormat::Svg);
    EXPECT_EQ(exportFormatFromName("obj"), ExportFormat::Obj);
    EXPECT_FALSE(exportFormatFromName("png"));
    EXPECT_FALSE(exportFormatFromName("CSV"));
}

}  // namespace

// ---- The spline families (issue 12) in every format ----

namespace {

const char* kFamilies = R"({"splinelab": 1, "view": {"min": [-100, -200], "max": [600, 400]},
  "curves": [
    {"name": "cubic", "kind": "bspline", "points": [[0, 0], [50, 120], [150, 130], [200, 0], [260, -60], [320, 40]],
     "knots": [0, 0, 0, 0, 1, 1.5, 3, 3, 3, 3]},
    {"name": "quadratic", "kind": "bspline", "degree": 2, "points": [[0, 0], [50, 120], [150, 130], [200, 0], [260, -60]]},
    {"name": "polygon", "kind": "bspline", "degree": 1, "points": [[0, 0], [50, 120], [150, 130], [200, 0]]},
    {"name": "periodic", "kind": "bspline", "closed": true, "points": [[0, 0], [200, 0], [200, 200], [0, 200], [-50, 100]]},
    {"name": "circle", "kind": "bspline", "degree": 2,
     "points": [[300, 0], [300, 100], [200, 100], [100, 100], [100, 0], [100, -100], [200, -100], [300, -100], [300, 0]],
     "knots": [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4],
     "weights": [1, 0.7071067811865476, 1, 0.7071067811865476, 1, 0.7071067811865476, 1, 0.7071067811865476, 1]},
    {"name": "quintic", "kind": "bspline", "degree": 5, "points": [[0, 0], [50, 120], [150, 130], [200, 0], [260, -60], [320, 40]]},
    {"name": "natural", "kind": "natural-cubic", "points": [[0, 0], [100, 150], [250, 100], [300, 0]], "end_tangents": [null, [0, -50]]},
    {"name": "natural-closed", "kind": "natural-cubic", "closed": true, "points": [[0, 0], [200, 0], [200, 200], [0, 200]]},
    {"name": "centripetal", "kind": "catmull-rom", "points": [[0, 0], [100, 150], [110, 150], [300, 0]]},
    {"name": "uniform-closed", "kind": "catmull-rom", "alpha": 0, "closed": true, "points": [[0, 0], [200, 0], [200, 200], [0, 200]]}
  ]})";

// C(t) of a non-rational bspline by the Cox-de Boor sum over its knot vector (in long double, from the definition).
Point bsplineBySum(const Curve& c, double t) {
    const size_t m = c.points.size();
    const int p = c.degree;
    std::vector<double> u = c.knots;
    size_t count = m;
    if (c.closed) {  // periodic uniform: u_i = i - p, P_(i mod m), i = 0 .. m + p - 1
        count = m + static_cast<size_t>(p);
        u.clear();
        for (size_t i = 0; i < count + static_cast<size_t>(p) + 1; ++i) u.push_back(static_cast<double>(i) - p);
    } else if (u.empty()) {
        for (size_t i = 0; i < m + static_cast<size_t>(p) + 1; ++i) u.push_back(std::clamp(static_cast<double>(i) - p, 0.0, double(m) - p));
    }
    t = std::min(t, std::nextafter(u[count], -1e300));  // the end: the limit from inside
    const std::vector<long double> N = test::basisTableLD(u, p, t);
    long double x = 0, y = 0;
    for (size_t i = 0; i < count; ++i) {
        x += N[i] * c.points[i % m].x;
        y += N[i] * c.points[i % m].y;
    }
    return Point(double(x), double(y), 0);
}

TEST(ExportSvg, TheFamiliesAreExactCubicsOrFlattenedWithinTheTolerance) {
    const Document doc = load(kFamilies);
    const double tol = 0.5;
    const auto paths = parseSvgPaths(exportDocument(doc, ExportFormat::Svg, ExportSampling{0, tol}), 400);
    ASSERT_EQ(paths.size(), doc.curves.size());
    for (std::size_t i = 0; i < doc.curves.size(); ++i) {
        const Curve& c = doc.curves[i];
        SCOPED_TRACE(c.name);
        const SvgPath& path = paths[i];
        EXPECT_EQ(path.closed, c.closed) << "a closed curve's path ends with Z";
        const double scale = scaleOf(c);
        const bool flattened = c.name == "circle" || c.name == "quintic";
        if (flattened) {
            // A polyline: every vertex on the curve, and the curve between two vertices within tol of their chord.
            for (const auto& piece : path.pieces) ASSERT_EQ(piece.size(), 2u) << "rational and degree 5: a polyline";
            if (c.name == "circle") {
                for (const auto& piece : path.pieces) {
                    EXPECT_NEAR(dist(piece[0], Point(200, 0, 0)), 100, 1e-9 * scale) << "on the circle";
                    const Point a = piece[0] - Point(200, 0, 0), b = piece[1] - Point(200, 0, 0);
                    const double angle = std::acos(std::clamp((a.x * b.x + a.y * b.y) / (100.0 * 100.0), -1.0, 1.0));
                    EXPECT_LE(100 * (1 - std::cos(angle / 2)), tol * (1 + 1e-9)) << "the arc's sagitta over the chord";
                }
                EXPECT_GE(path.pieces.size(), 16u);
            }
            continue;
        }
        // Exact: one C per Bezier piece of the curve, each the curve on that piece's parameter interval.
        const std::vector<BezierPiece> pieces = curveBezierPieces(c);
        ASSERT_EQ(path.pieces.size(), pieces.size());
        for (std::size_t j = 0; j < pieces.size(); ++j) {
            const auto& piece = path.pieces[j];
            ASSERT_EQ(piece.size(), 4u) << "C commands only, degree 1 and 2 elevated";
            if (pieces[j].ctrl.size() == 4) {
                for (std::size_t k = 0; k < 4; ++k) EXPECT_LE(dist(piece[k], pieces[j].ctrl[k]), 1e-12 * scale) << "piece " << j;
            }
            for (int s = 0; s <= 16; ++s) {
                const double mu = s / 16.0, t = pieces[j].t0 + mu * (pieces[j].t1 - pieces[j].t0);
                const Point expected = c.kind == CurveKind::BSpline ? bsplineBySum(c, t) : curveEval(c, t);
                EXPECT_LE(dist(bezierAt(piece, mu), expected), 1e-9 * scale) << "piece " << j << " at mu = " << mu;
            }
        }
    }
}

TEST(ExportFamilies, EveryPointFormatStatesTheCurveAtItsT) {
    const Document doc = load(kFamilies);
    const auto rows = parseCsv(exportDocument(doc, ExportFormat::Csv, ExportSampling{0, 0.5}), false, doc.curves.size());
    const auto samples = parseCsv(exportDocument(doc, ExportFormat::Csv, ExportSampling{33, 0}), false, doc.curves.size());
    for (std::size_t i = 0; i < doc.curves.size(); ++i) {
        const Curve& c = doc.curves[i];
        SCOPED_TRACE(c.name);
        ASSERT_GE(rows[i].size(), 2u);
        const Domain d = curveDomain(c);
        EXPECT_EQ(rows[i].front().t, d.t0);
        EXPECT_EQ(rows[i].back().t, d.t1);
        for (const Row& r : rows[i]) {
            EXPECT_EQ(r.p, curveEval(c, r.t));
            if (c.kind == CurveKind::BSpline && c.weights.empty()) {
                EXPECT_LE(dist(r.p, bsplineBySum(c, r.t)), 1e-9 * scaleOf(c)) << "t = " << r.t;
            }
        }
        ASSERT_EQ(samples[i].size(), 33u);
        for (const Row& r : samples[i]) EXPECT_EQ(r.p, curveEval(c, r.t));
    }
    const nlohmann::json j = nlohmann::json::parse(exportDocument(doc, ExportFormat::Json, ExportSampling{5, 0}));
    ASSERT_EQ(j["curves"].size(), doc.curves.size());
    for (std::size_t i = 0; i < doc.curves.size(); ++i) {
        EXPECT_EQ(j["curves"][i]["kind"], std::string(kindName(doc.curves[i].kind)));
        EXPECT_EQ(j["curves"][i]["points"].size(), 5u);
    }
    const std::string obj = exportDocument(doc, ExportFormat::Obj, ExportSampling{5, 0});
    std::size_t vertices = 0;
    for (const std::string& line : split(obj, '\n')) vertices += line.rfind("v ", 0) == 0;
    EXPECT_EQ(vertices, 5 * doc.curves.size());
}

// The bundled examples: the lecture's kinds sampled against their closed forms (expectSamples), the families at
// evenly spaced t over their domain on curveEval, a non-rational 2D bspline on its Cox-de Boor sum, and the NURBS
// circle of families-2d.json on its circle.
TEST(ExportExamples, BundledExamplesLoadAndExport) {
    for (const char* name : {"every-kind-2d.json", "families-2d.json", "curves-3d.json"}) {
        SCOPED_TRACE(name);
        const LoadResult r = loadDocument(std::string(SPLINELAB_SOURCE_DIR) + "/assets/examples/" + name);
        ASSERT_TRUE(r.document) << r.error;
        Document lecture = *r.document, families = *r.document;
        const auto isFamily = [](const Curve& c) {
            return c.kind == CurveKind::BSpline || c.kind == CurveKind::NaturalCubic || c.kind == CurveKind::CatmullRom;
        };
        std::erase_if(lecture.curves, isFamily);
        std::erase_if(families.curves, [&](const Curve& c) { return !isFamily(c); });
        const auto is3D = [](const Document& d) {
            return std::any_of(d.curves.begin(), d.curves.end(), [](const Curve& c) { return c.dim == 3; });
        };
        if (!lecture.curves.empty()) expectSamples(lecture, exportDocument(lecture, ExportFormat::Csv, ExportSampling{11, 0}), is3D(lecture), 11);
        if (families.curves.empty()) continue;
        const auto rows = parseCsv(exportDocument(families, ExportFormat::Csv, ExportSampling{11, 0}), is3D(families), families.curves.size());
        for (std::size_t i = 0; i < families.curves.size(); ++i) {
            const Curve& c = families.curves[i];
            SCOPED_TRACE(c.name);
            const Domain d = curveDomain(c);
            ASSERT_EQ(rows[i].size(), 11u);
            for (std::size_t k = 0; k < 11; ++k) {
                const Row& row = rows[i][k];
                EXPECT_NEAR(row.t, d.t0 + (d.t1 - d.t0) * double(k) / 10, 1e-15 * std::max({1.0, std::abs(d.t0), std::abs(d.t1)}));
                const Point exact = curveEval(c, row.t);
                EXPECT_EQ(row.p, c.dim == 3 ? exact : Point(exact.x, exact.y, 0));
                if (c.kind == CurveKind::BSpline && c.weights.empty() && c.dim == 2) {
                    EXPECT_LE(dist(row.p, bsplineBySum(c, row.t)), 1e-9 * scaleOf(c)) << "t = " << row.t;
                }
                if (c.name == "NURBS circle, radius 90") {
                    EXPECT_NEAR(dist(row.p, Point(1000, 650, 0)), 90, 1e-12 * 90);
                }
            }
        }
    }
}

}  // namespace
