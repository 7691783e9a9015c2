// The streamed export: the same bytes as the whole-text export, and for chains of cubics (flattened patch by
// patch, a few thousand at a time) the same vertices as flattenCurve.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io/export.hpp"

namespace splinelab {
namespace {

Document randomDocument(std::mt19937_64& gen) {
    std::uniform_real_distribution<double> u(-100, 100);
    Document doc;
    for (int k = 0; k < 4; ++k) {
        Curve c;
        c.kind = k % 2 ? CurveKind::BezierSpline : CurveKind::Hermite;
        c.dim = k == 3 ? 3 : 2;
        const int n = c.kind == CurveKind::BezierSpline ? 3 * 3000 + 1 : 5000;
        for (int i = 0; i < n; ++i) c.points.push_back(Point(i * 0.1 + u(gen) * 0.01, u(gen), c.dim == 3 ? u(gen) : 0.0));
        if (c.kind == CurveKind::Hermite) {
            c.closed = k == 2;
            c.tangents.assign(c.points.size(), std::nullopt);
            for (std::size_t i = 0; i < c.tangents.size(); i += 5) c.tangents[i] = Point(u(gen), u(gen), 0.0);
        }
        doc.curves.push_back(std::move(c));
    }
    Curve b;
    b.kind = CurveKind::Bezier;
    b.points = {Point(0, 0, 0), Point(5, 9, 0), Point(9, 1, 0)};
    doc.curves.push_back(b);
    return doc;
}

TEST(ExportStream, TheSameBytesAsTheWholeExport) {
    std::mt19937_64 gen(3);
    const Document doc = randomDocument(gen);
    for (const ExportSampling s : {ExportSampling{0, 0.05}, ExportSampling{0, 0.001}, ExportSampling{30000, 0}}) {
        std::string streamed;
        int pieces = 0;
        ASSERT_TRUE(streamExport(doc, ExportFormat::Csv, s, [&](std::string_view p) {
            streamed += p;
            ++pieces;
            return true;
        }));
        EXPECT_EQ(streamed, exportDocument(doc, ExportFormat::Csv, s));
        EXPECT_GT(pieces, 1);  // it did stream
    }
    std::string json;
    ASSERT_TRUE(streamExport(doc, ExportFormat::Json, ExportSampling{0, 0.05}, [&](std::string_view p) {
        json += p;
        return true;
    }));
    EXPECT_EQ(json, exportDocument(doc, ExportFormat::Json, ExportSampling{0, 0.05}));
    int calls = 0;
    EXPECT_FALSE(streamExport(doc, ExportFormat::Csv, ExportSampling{0, 0.001}, [&](std::string_view) { return ++calls < 2; }));
    EXPECT_EQ(calls, 2);  // it stops at the first refusal
}

TEST(ExportStream, ChainsAreFlattenCurvesVertices) {
    std::mt19937_64 gen(4);
    const Document doc = randomDocument(gen);
    const auto points = exportPoints(doc, ExportSampling{0, 0.01});
    for (std::size_t i = 0; i < doc.curves.size(); ++i) {
        const Curve& c = doc.curves[i];
        const std::vector<FlatVertex> v = flattenCurve(c, 0.01);
        ASSERT_EQ(points[i].size(), v.size()) << "curve " << i;
        for (std::size_t k = 0; k < v.size(); ++k) {
            Point p = curveEval(c, v[k].t);
            if (c.dim != 3) p.z = 0;
            ASSERT_EQ(points[i][k].t, v[k].t);
            ASSERT_EQ(points[i][k].p, p);
        }
    }
}

}  // namespace
}  // namespace splinelab
