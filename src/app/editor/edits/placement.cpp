// A free place in the view: the visible curves marked in a grid of cells, then a summed-area table finds the
// footprints with no marked cell, and the one nearest the centre wins.
#include "editor/edits/placement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace splinelab {

namespace {

struct Occupancy {
    int cols = 0, rows = 0;
    std::vector<unsigned char> cell;
    glm::dvec2 origin{0, 0};  // the canvas's corner in the image: cells count from it
    void mark(glm::dvec2 p) { markLocal(p - origin); }
    void markLocal(glm::dvec2 p) {
        const int x = static_cast<int>(std::floor(p.x / kPlacementCellPx)), y = static_cast<int>(std::floor(p.y / kPlacementCellPx));
        if (x >= 0 && y >= 0 && x < cols && y < rows) cell[static_cast<size_t>(y) * cols + x] = 1;
    }
    // The part of a -> b inside the canvas (Liang-Barsky), marked at half-cell steps.
    void markSegment(glm::dvec2 a, glm::dvec2 b) {
        a -= origin;
        b -= origin;
        const glm::dvec2 d = b - a;
        double t0 = 0, t1 = 1;
        const double W = cols * kPlacementCellPx, H = rows * kPlacementCellPx;
        const double p[4] = {-d.x, d.x, -d.y, d.y}, q[4] = {a.x, W - a.x, a.y, H - a.y};
        for (int i = 0; i < 4; ++i) {
            if (p[i] == 0) {
                if (q[i] < 0) return;
                continue;
            }
            const double r = q[i] / p[i];
            if (p[i] < 0) t0 = std::max(t0, r);
            else t1 = std::min(t1, r);
        }
        if (!(t0 <= t1)) return;
        const glm::dvec2 from = a + t0 * d, to = a + t1 * d;
        const double length = std::hypot(to.x - from.x, to.y - from.y);
        const int steps = static_cast<int>(std::ceil(length / (kPlacementCellPx / 2)));
        for (int i = 0; i <= steps; ++i) markLocal(from + (to - from) * (steps ? double(i) / steps : 0.0));
    }
};

glm::dvec2 xy(const Point& p) { return {p.x, p.y}; }

}  // namespace

std::optional<glm::dvec2> emptyPlaceInView(std::span<const Curve> curves, const ViewTransform& view, glm::dvec2 footprint) {
    Occupancy o;
    o.cols = static_cast<int>(std::ceil(view.size.x / kPlacementCellPx));
    o.rows = static_cast<int>(std::ceil(view.size.y / kPlacementCellPx));
    o.cell.assign(static_cast<size_t>(o.cols) * o.rows, 0);
    o.origin = glm::dvec2(view.origin);
    const Box2 image{glm::dvec2(view.origin), glm::dvec2(view.origin + view.size)};  // the canvas, in the image
    const AxisMap toPixels = view.toPixels();
    for (const Curve& c : curves) {
        if (c.hidden || curveProblem(c)) continue;
        const std::vector<FlatVertex> line = flattenCurveMapped(c, 2.0, toPixels, image);
        for (size_t i = 0; i + 1 < line.size(); ++i) o.markSegment(xy(line[i].p), xy(line[i + 1].p));
        if (line.size() == 1) o.mark(xy(line[0].p));
        // A Bezier kind's control polygon occupies cells too (a bspline's, though drawn, does not: only its markers).
        const bool polygon = c.kind == CurveKind::Bezier || c.kind == CurveKind::BezierSpline;
        for (size_t i = 0; i < c.points.size(); ++i) {
            const glm::dvec2 p = view.worldToPixel(c.points[i]);
            if (polygon && i + 1 < c.points.size()) o.markSegment(p, view.worldToPixel(c.points[i + 1]));
            else o.mark(p);
        }
    }
    // sum[(y) * (cols + 1) + x]: marked cells in [0, x) x [0, y).
    std::vector<int> sum(static_cast<size_t>(o.cols + 1) * (o.rows + 1), 0);
    auto at = [&](int x, int y) -> int& { return sum[static_cast<size_t>(y) * (o.cols + 1) + x]; };
    for (int y = 0; y < o.rows; ++y)
        for (int x = 0; x < o.cols; ++x) at(x + 1, y + 1) = o.cell[static_cast<size_t>(y) * o.cols + x] + at(x, y + 1) + at(x + 1, y) - at(x, y);
    const int w = static_cast<int>(std::ceil(footprint.x / kPlacementCellPx)), h = static_cast<int>(std::ceil(footprint.y / kPlacementCellPx));
    if (w > o.cols || h > o.rows) return std::nullopt;
    const glm::dvec2 centre = view.canvasCentre();
    std::optional<glm::dvec2> best;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int y = 0; y + h <= o.rows; ++y)
        for (int x = 0; x + w <= o.cols; ++x) {
            if (at(x + w, y + h) - at(x, y + h) - at(x + w, y) + at(x, y) != 0) continue;
            glm::dvec2 p = image.min + glm::dvec2((x + w * 0.5) * kPlacementCellPx, (y + h * 0.5) * kPlacementCellPx);
            p = glm::min(p, image.max - footprint * 0.5);  // the last cells may reach past the image's edge
            const double d = std::hypot(p.x - centre.x, p.y - centre.y);
            if (d < bestDistance) bestDistance = d, best = p;
        }
    return best;
}

}  // namespace splinelab
