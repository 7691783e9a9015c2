// Export by arc length: rows at arc length k D (or equally spaced in length), checked against closed-form lengths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "io/document.hpp"
#include "io/export.hpp"
#include "io_test_support.hpp"

using namespace splinelab;
using namespace splinelab::iotest;

namespace {

Document docOf(std::vector<Curve> curves) {
    Document d;
    d.curves = std::move(curves);
    return d;
}

Curve curveOf(CurveKind k, std::vector<Point> pts) {
    Curve c;
    c.kind = k;
    c.points = std::move(pts);
    return c;
}

// The arc length of the quadratic Bezier P0, P1, P2 from 0 to t, in closed form (|B'|^2 = A t^2 + B t + C).
double quadraticLengthTo(const Point& P0, const Point& P1, const Point& P2, double t) {
    const Point a = P0 - 2.0 * P1 + P2, b = 2.0 * (P1 - P0);
    const long double A = 4 * glm::dot(a, a), B = 4 * glm::dot(a, b), C = glm::dot(b, b);
    auto F = [&](long double u) {
        const long double q = std::sqrt(A * u * u + B * u + C);
        return (2 * A * u + B) * q / (4 * A) +
               (4 * A * C - B * B) / (8 * A * std::sqrt(A)) * std::log(2 * std::sqrt(A) * q + 2 * A * u + B);
    };
    return static_cast<double>(F(t) - F(0));
}

}  // namespace

TEST(ExportArcLength, RowCountsAtExactMultiplesDoNotRepeatTheEnd) {
    EXPECT_EQ(arcLengthRows(10, 2.5), 5);  // 0, 2.5, 5, 7.5 and the end (10), not 10 twice
    EXPECT_EQ(arcLengthRows(10, 3), 5);    // 0, 3, 6, 9, 10
    EXPECT_EQ(arcLengthRows(10, 10), 2);
    EXPECT_EQ(arcLengthRows(10, 20), 2);
    EXPECT_EQ(arcLengthRows(0, 1), 1);
    EXPECT_EQ(arcLengthRows(1, 0.1), 11);  // 0.1 * 10 rounds to 1: within 1e-9 of the end, so the end
}

TEST(ExportArcLength, AStraightLineIsCutAtItsParameter) {
    // (0, 0) to (6, 8): length 10, arc length 10 t.
    const Document d = docOf({curveOf(CurveKind::Bezier, {Point(0, 0, 0), Point(6, 8, 0)})});
    ExportSampling s;
    s.spacing = 2.5;
    const auto rows = exportPoints(d, s)[0];
    ASSERT_EQ(rows.size(), 5u);
    for (size_t k = 0; k < rows.size(); ++k) {
        EXPECT_NEAR(rows[k].t, 0.25 * k, 1e-12);
        EXPECT_NEAR(dist(rows[k].p, Point(6, 8, 0) * (0.25 * k)), 0, 1e-11);
    }
    EXPECT_EQ(rows.back().t, 1.0);
}

TEST(ExportArcLength, SpacingRowsAreAtMultiplesOfDOnAQuadratic) {
    const Point P0(0, 0, 0), P1(100, 200, 0), P2(300, 50, 0);
    const Document d = docOf({curveOf(CurveKind::Bezier, {P0, P1, P2})});
    const double total = quadraticLengthTo(P0, P1, P2, 1.0);
    ExportSampling s;
    s.spacing = 17.25;
    const auto rows = exportPoints(d, s)[0];
    ASSERT_EQ(rows.size(), static_cast<size_t>(std::ceil(total / 17.25)) + 1);
    for (size_t k = 0; k + 1 < rows.size(); ++k)
        EXPECT_NEAR(quadraticLengthTo(P0, P1, P2, rows[k].t), 17.25 * k, 1e-9 * total) << k;
    EXPECT_EQ(rows.back().t, 1.0);
    EXPECT_EQ(rows.back().p, P2);
    for (size_t k = 1; k < rows.size(); ++k) EXPECT_GT(rows[k].t, rows[k - 1].t);
}

TEST(ExportArcLength, SamplesEquallySpacedInLength) {
    const Point P0(0, 0, 0), P1(1000, 1, 0), P2(0, 2, 0);  // a hairpin: far from uniform in t
    const Document d = docOf({curveOf(CurveKind::Bezier, {P0, P1, P2})});
    const double total = quadraticLengthTo(P0, P1, P2, 1.0);
    ExportSampling s;
    s.samples = 9;
    s.arcLength = true;
    const auto rows = exportPoints(d, s)[0];
    ASSERT_EQ(rows.size(), 9u);
    EXPECT_EQ(rows.front().t, 0.0);
    EXPECT_EQ(rows.back().t, 1.0);
    for (size_t k = 0; k < rows.size(); ++k)
        EXPECT_NEAR(quadraticLengthTo(P0, P1, P2, rows[k].t), total * k / 8.0, 1e-9 * total) << k;
    // Every row is the curve at its t, as for the other samplings.
    for (const FlatVertex& v : rows) EXPECT_EQ(v.p, curveEval(d.curves[0], v.t));
}

TEST(ExportArcLength, EveryPointFormatAndAParabola) {
    // y = x^2 over [-1, 2]: s(x) = [u sqrt(1 + u^2) + asinh u] / 4 with u = 2x, from -1.
    const Document d = docOf({curveOf(CurveKind::Parabola, {Point(-1, 1, 0), Point(0, 0, 0), Point(2, 4, 0)})});
    auto S = [](double x) { const double u = 2 * x; return (u * std::sqrt(1 + u * u) + std::asinh(u)) / 4; };
    ExportSampling s;
    s.spacing = 0.5;
    const auto rows = exportPoints(d, s)[0];
    ASSERT_EQ(rows.size(), static_cast<size_t>(std::ceil((S(2) - S(-1)) / 0.5)) + 1);
    for (size_t k = 0; k + 1 < rows.size(); ++k) EXPECT_NEAR(S(rows[k].t) - S(-1), 0.5 * k, 1e-9 * (S(2) - S(-1)));
    // The same rows in every point format: JSON's t list, OBJ's vertices, CSV's lines.
    const nlohmann::json j = nlohmann::json::parse(exportDocument(d, ExportFormat::Json, s));
    ASSERT_EQ(j["curves"][0]["t"].size(), rows.size());
    for (size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(j["curves"][0]["t"][k].get<double>(), rows[k].t);
    const std::string obj = exportDocument(d, ExportFormat::Obj, s);
    size_t vertices = 0;
    for (size_t at = obj.find("\nv "); at != std::string::npos; at = obj.find("\nv ", at + 1)) ++vertices;
    EXPECT_EQ(vertices, rows.size());
    const std::string csv = exportDocument(d, ExportFormat::Csv, s);
    EXPECT_EQ(static_cast<size_t>(std::count(csv.begin(), csv.end(), '\n')), rows.size() + 1);
}
