// Builds a scene's strokes and markers in pixel space: grid, control polygons, de Casteljau's and de Boor's
// constructions, the curvature comb, measure's bounds, extrema and inflections, curves, Hermite handles, points,
// their names, the joints' continuity and the editor's highlights.
//
// [SECTION] Palette
// [SECTION] Curves in pixel space
// [SECTION] What grows with the points, a piece at a time
// [SECTION] Overlays
// [SECTION] Picking helpers
// [SECTION] Grid
// [SECTION] Scene
#include "render/scene_geometry.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include <glm/geometric.hpp>

#include "curves/bezier.hpp"
#include "curves/bspline.hpp"
#include "curves/hermite.hpp"
#include "curves/kind_facts.hpp"
#include "curves/patches.hpp"
#include "render/stroke_cache.hpp"
#include "render/stroke_font.hpp"

namespace splinelab {

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Palette
// ---------------------------------------------------------------------------------------------------------

namespace {

constexpr Rgba hex(unsigned rgb, float alpha = 1) {
    return {((rgb >> 16) & 0xff) / 255.0f, ((rgb >> 8) & 0xff) / 255.0f, (rgb & 0xff) / 255.0f, alpha};
}

// Viridis at 0, 1/4, 1/2, 3/4, 1: perceptually uniform, lightness increasing, safe for colour-blind viewers.
Rgba viridis(float t) {
    static const Rgba stops[] = {hex(0x440154), hex(0x3B528B), hex(0x21918C), hex(0x5EC962), hex(0xFDE725)};
    t = std::clamp(t, 0.0f, 1.0f) * 4;
    const int i = std::min(static_cast<int>(t), 3);
    const float f = t - i;
    return stops[i] * (1 - f) + stops[i + 1] * f;
}

Palette makePalette(Theme theme) {
    Palette p;
    p.theme = theme;
    if (theme == Theme::Light) {
        p.background = hex(0xFFFFFF);
        p.gridMinor = hex(0xF0F0F0);
        p.gridMajor = hex(0xDCDCDC);
        p.axis = hex(0x9A9A9A);
        p.label = hex(0x6E6E6E);
        p.polygon = hex(0x8C8C8C);
        p.handle = hex(0x505050);
        p.ink = hex(0x000000);
        p.pointOfMu = hex(0xD55E00);  // vermillion
        p.extremum = hex(0xF0E442);   // yellow: the Okabe-Ito colour no curve uses on a light ground
        p.influence = Rgba(0.941f, 0.894f, 0.259f, 0.9f);  // the same yellow, a highlighter pen's
        // Okabe-Ito: blue, vermillion, bluish green, reddish purple, orange, sky blue.
        p.curves = {hex(0x0072B2), hex(0xD55E00), hex(0x009E73), hex(0xCC79A7), hex(0xE69F00), hex(0x56B4E9)};
    } else {
        p.background = hex(0x1B1B1D);
        p.gridMinor = hex(0x252528);
        p.gridMajor = hex(0x36363A);
        p.axis = hex(0x7A7A80);
        p.label = hex(0xA8A8AE);
        p.polygon = hex(0x8E8E94);
        p.handle = hex(0xC8C8C8);
        p.ink = hex(0xFFFFFF);
        p.pointOfMu = hex(0xF0E442);  // yellow
        p.extremum = hex(0xF0E442);   // yellow, outlined in white: a diamond, not mu's disc
        p.influence = Rgba(1.0f, 1.0f, 1.0f, 0.3f);  // a glow
        // Okabe-Ito, light ones first on a dark ground: sky blue, orange, bluish green, reddish purple, yellow, vermillion.
        p.curves = {hex(0x56B4E9), hex(0xE69F00), hex(0x009E73), hex(0xCC79A7), hex(0xF0E442), hex(0xD55E00)};
    }
    return p;
}

}  // namespace

Rgba Palette::constructionLevel(int level, int levels) const {
    const float t = levels <= 1 ? 0.0f : float(level) / float(levels - 1);
    // Keep the ramp's far end readable against the background.
    return theme == Theme::Light ? viridis(0.70f * t) : viridis(0.30f + 0.70f * t);
}

const Palette& paletteFor(Theme theme) {
    static const Palette light = makePalette(Theme::Light), dark = makePalette(Theme::Dark);
    return theme == Theme::Light ? light : dark;
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Curves in pixel space
// ---------------------------------------------------------------------------------------------------------

PixelPolyline flattenToPixels(const Curve& c, const ViewTransform& view, double tolPx) {
    PixelPolyline out;
    if (curveProblem(c)) return out;
    const AxisMap map = view.toPixels();
    // What lies beyond the canvas (with a margin wider than any stroke) is not refined.
    const double margin = 64.0;
    const glm::dvec2 lo = glm::dvec2(view.origin), hi = lo + glm::dvec2(view.size);
    const Box2 clip{lo - margin, hi + margin};
    const std::vector<FlatVertex> flat = flattenCurveMapped(c, tolPx, map, clip);
    out.points.reserve(flat.size());
    for (const FlatVertex& v : flat) out.points.push_back({v.p.x, v.p.y});
    const std::vector<double> joints = curveJoints(c);
    size_t k = 0;
    for (size_t j = 0; j + 1 < joints.size(); ++j) {
        while (k < flat.size() && flat[k].t < joints[j]) ++k;
        out.pieceStart.push_back(static_cast<int>(std::min(k, flat.empty() ? size_t(0) : flat.size() - 1)));
    }
    return out;
}

std::vector<StrokeSegment> strokeSegments(std::span<const glm::dvec2> polyline) {
    std::vector<StrokeSegment> out;
    if (polyline.size() == 1) out.push_back({glm::vec2(polyline[0]), glm::vec2(polyline[0]), 0});
    double s = 0;
    for (size_t i = 1; i < polyline.size(); ++i) {
        out.push_back({glm::vec2(polyline[i - 1]), glm::vec2(polyline[i]), static_cast<float>(s)});
        s += glm::length(polyline[i] - polyline[i - 1]);
    }
    return out;
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] What grows with the points, a piece at a time
// ---------------------------------------------------------------------------------------------------------

namespace {

// A closed bspline's control polygon closes: P(m-1) joins P0 (the periodic curve uses P_(i mod m)).
bool closedPolygon(const Curve& c) { return c.closed && c.points.size() >= 2; }

// How many primitives span sp of a batch of this part makes.
std::size_t spanSize(PointPart part, const PointSpan& sp, std::span<const Curve> curves) {
    if (sp.last <= sp.first) return 0;
    if (part != PointPart::Polygon) return static_cast<std::size_t>(sp.last - sp.first);
    // The polyline through points first..min(last, n - 1): one segment per step, a lone point one dot. A closed
    // curve's polygon is closed: its last span goes on to point n, which is point 0.
    const Curve& c = curves[static_cast<size_t>(sp.curve)];
    const int n = static_cast<int>(c.points.size());
    const int end = std::min(sp.last, closedPolygon(c) ? n : n - 1);
    return end > sp.first ? static_cast<std::size_t>(end - sp.first) : end == sp.first ? 1 : 0;
}

}  // namespace

PointPieces::PointPieces(const PointBatch& batch, std::span<const Curve> curves, const ViewTransform& view)
    : batch_(batch), curves_(curves), view_(view) {
    for (const PointSpan& sp : batch.spans) size_ += spanSize(batch.part, sp, curves);
    if (!batch.strokes() && size_ > kMarkerDetailLimit) {
        thin_ = true;
        cellMargin_ = static_cast<int>(std::ceil(batch.pointRadiusPx)) + 1;
        cells_ = view.size + glm::ivec2(2 * cellMargin_);
        taken_.assign((static_cast<std::size_t>(cells_.x) * static_cast<std::size_t>(cells_.y) + 63) / 64, 0);
    }
}

void PointPieces::restart() {
    span_ = 0;
    next_ = 0;
    s_ = 0;
    if (thin_) std::fill(taken_.begin(), taken_.end(), 0);
}

bool PointPieces::advance() {
    while (span_ < batch_.spans.size() &&
           static_cast<std::size_t>(next_) >= spanSize(batch_.part, batch_.spans[span_], curves_)) {
        ++span_;
        next_ = 0;
        s_ = 0;
    }
    return span_ < batch_.spans.size();
}

std::size_t PointPieces::next(std::vector<StrokeSegment>& out, std::size_t max) {
    assert(batch_.strokes());
    std::size_t made = 0;
    while (made < max && advance()) {
        const PointSpan& sp = batch_.spans[span_];
        const Curve& c = curves_[static_cast<size_t>(sp.curve)];
        const int count = static_cast<int>(spanSize(batch_.part, sp, curves_));
        for (; next_ < count && made < max; ++next_, ++made) {
            const int k = sp.first + next_;
            if (batch_.part == PointPart::GradientLines) {
                // From the incoming handle to the outgoing one, through the knot.
                const Point& knot = c.points[static_cast<size_t>(k)];
                const Point g = curveTangentAt(c, static_cast<size_t>(k));
                out.push_back({glm::vec2(view_.worldToPixel(hermiteHandle(knot, -g))),
                               glm::vec2(view_.worldToPixel(hermiteHandle(knot, g))), 0});
            } else if (sp.first == static_cast<int>(c.points.size()) - 1 && !closedPolygon(c)) {  // a lone point
                const glm::vec2 p(view_.worldToPixel(c.points[static_cast<size_t>(k)]));      // (strokeSegments' dot)
                out.push_back({p, p, 0});
            } else {  // strokeSegments' running length, carried from piece to piece
                const glm::dvec2 a = view_.worldToPixel(c.points[static_cast<size_t>(k)]);
                const glm::dvec2 b = view_.worldToPixel(c.points[(static_cast<size_t>(k) + 1) % c.points.size()]);
                out.push_back({glm::vec2(a), glm::vec2(b), static_cast<float>(s_)});
                s_ += glm::length(b - a);
            }
        }
    }
    return made;
}

std::size_t PointPieces::next(std::vector<Marker>& out, std::size_t max) {
    assert(!batch_.strokes());
    const Palette& pal = paletteFor(batch_.theme);
    const float r = batch_.pointRadiusPx;
    std::size_t made = 0;
    while (made < max && advance()) {
        const PointSpan& sp = batch_.spans[span_];
        const Curve& c = curves_[static_cast<size_t>(sp.curve)];
        const Rgba colour = pal.curveColour(sp.curve);
        const int count = sp.last - sp.first;
        // At the level of detail, whether the marker centred at q is drawn: its cell's first.
        auto firstInCell = [&](glm::dvec2 q) {
            if (!thin_) return true;
            const double cx = std::floor(q.x) + cellMargin_, cy = std::floor(q.y) + cellMargin_;
            if (!(cx >= 0 && cy >= 0 && cx < cells_.x && cy < cells_.y)) return false;  // wholly outside the image
            const std::size_t cell = static_cast<std::size_t>(cy) * static_cast<std::size_t>(cells_.x) +
                                     static_cast<std::size_t>(cx);
            const std::uint64_t bit = std::uint64_t(1) << (cell % 64);
            if (taken_[cell / 64] & bit) return false;
            taken_[cell / 64] |= bit;
            return true;
        };
        for (; next_ < count && made < max; ++next_) {
            const int k = sp.first + next_;
            if (batch_.part == PointPart::GradientEnds) {
                const glm::dvec2 h = view_.worldToPixel(knotHandle(c, static_cast<size_t>(k)));
                if (!firstInCell(h)) continue;
                out.push_back({glm::vec2(h), r - 0.5f, MarkerShape::Diamond, pal.handle, pal.background, 1});
                ++made;
                continue;
            }
            const glm::dvec2 qd = view_.worldToPixel(c.points[static_cast<size_t>(k)]);
            if (!firstInCell(qd)) continue;
            ++made;
            const glm::vec2 q(qd);
            if (isOnCurvePoint(c, static_cast<size_t>(k)))
                out.push_back({q, r, MarkerShape::Disc, colour, pal.background, 1.5f});
            else
                out.push_back({q, r * 0.85f, MarkerShape::Square, pal.background, colour, 2});
        }
    }
    return made;
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Overlays
// ---------------------------------------------------------------------------------------------------------

glm::dvec2 placeBeside(glm::dvec2 anchor, glm::dvec2 dir, glm::dvec2 size, double clearance) {
    // The box's extent along dir from its centre is its support |dx| w/2 + |dy| h/2.
    const double support = std::abs(dir.x) * size.x * 0.5 + std::abs(dir.y) * size.y * 0.5;
    const glm::dvec2 centre = anchor + dir * (clearance + support);
    return centre - size * 0.5;
}

namespace {

// The direction of the label of points `indices` of c, all one point (q): away from all their neighbours.
glm::dvec2 labelDirectionOf(const Curve& c, std::span<const int> indices, const ViewTransform& view) {
    const int n = static_cast<int>(c.points.size());
    const glm::dvec2 q = view.worldToPixel(c.points[static_cast<size_t>(indices.front())]);
    glm::dvec2 sum{0, 0}, along{0, 0};
    int neighbours = 0;
    for (const int index : indices)
        for (int step : {-1, 1}) {
            int k = index + step;
            if (c.closed) k = (k + n) % n;
            if (k < 0 || k >= n || k == index) continue;
            const glm::dvec2 d = view.worldToPixel(c.points[static_cast<size_t>(k)]) - q;
            const double l = glm::length(d);
            if (l < 1e-9) continue;
            sum += d / l;
            along = d / l;
            ++neighbours;
        }
    if (neighbours == 0) return glm::normalize(glm::dvec2(1, -1));
    if (glm::length(sum) > 0.25) return -sum / glm::length(sum);
    const glm::dvec2 perp{along.y, -along.x};  // in line: to the side, the upper one on screen (of a vertical line,
    if (std::abs(perp.y) < 1e-9) return perp.x >= 0 ? perp : -perp;  // the right)
    return perp.y < 0 ? perp : -perp;
}

}  // namespace

glm::dvec2 labelDirection(const Curve& c, int index, const ViewTransform& view) {
    const int one[] = {index};
    return labelDirectionOf(c, one, view);
}

namespace {

// In the world rectangle the view shows (the image, or the canvas within it).
bool inView(const Box2& shown, const Point& p) {
    return p.x >= shown.min.x && p.y >= shown.min.y && p.x <= shown.max.x && p.y <= shown.max.y;
}

// Clear of a point's marker and of the selection ring drawn around it (radius r + 4, 2 px wide), with a gap.
double overlayClearance(const SceneStyle& style) { return style.pointRadiusPx + 4 + 1 + 2; }

}  // namespace

namespace {

// Point k's name where the labels layer puts it.
TextLabel pointLabel(const Curve& c, int i, int k, const ViewTransform& view, const SceneStyle& style) {
    TextLabel l;
    l.text = 'P' + std::to_string(k);
    l.size = {strokeTextWidth(l.text, kOverlayTextPx), kOverlayTextPx};
    l.anchor = view.worldToPixel(c.points[static_cast<size_t>(k)]);
    l.origin = placeBeside(l.anchor, labelDirection(c, k, view), l.size, overlayClearance(style));
    l.curve = i;
    l.index = k;
    return l;
}

}  // namespace

std::vector<TextLabel> pointLabels(std::span<const Curve> curves, const ViewTransform& view, const SceneStyle& style) {
    std::vector<TextLabel> out;
    const Box2 shown = view.visibleWorld();
    for (int i = 0; i < static_cast<int>(curves.size()); ++i) {
        const Curve& c = curves[static_cast<size_t>(i)];
        if (c.hidden || curveProblem(c)) continue;
        // A point that is another of the curve's (a NURBS circle's P8 = P0, a closing joint) joins that point's
        // name, "P0 = P8", rather than writing a second name over the first.
        // Its place is away from the neighbours of all of them (a closing point's label goes outside the corner).
        std::map<std::array<double, 3>, std::pair<size_t, std::vector<int>>> named;  // label, the points it names
        for (int k = 0; k < static_cast<int>(c.points.size()); ++k) {
            const Point& p = c.points[static_cast<size_t>(k)];
            if (!inView(shown, p)) continue;
            if (const auto it = named.find({p.x, p.y, p.z}); it != named.end()) {
                TextLabel& l = out[it->second.first];
                it->second.second.push_back(k);
                l.text += " = P" + std::to_string(k);
                l.size.x = strokeTextWidth(l.text, kOverlayTextPx);
                l.origin = placeBeside(l.anchor, labelDirectionOf(c, it->second.second, view), l.size, overlayClearance(style));
                continue;
            }
            if (out.size() >= kMaxOverlayTexts) return out;
            named.emplace(std::array<double, 3>{p.x, p.y, p.z}, std::pair{out.size(), std::vector<int>{k}});
            out.push_back(pointLabel(c, i, k, view, style));
        }
    }
    return out;
}

std::string weightLabelText(double weight) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "w %.4g", weight);
    return buf;
}

std::vector<TextLabel> weightLabels(std::span<const Curve> curves, const ViewTransform& view, const SceneStyle& style) {
    std::vector<TextLabel> out;
    const Box2 shown = view.visibleWorld();
    const double h = kOverlayTextPx;
    for (int i = 0; i < static_cast<int>(curves.size()); ++i) {
        const Curve& c = curves[static_cast<size_t>(i)];
        if (c.weights.empty() || c.hidden || curveProblem(c)) continue;  // only a valid bspline has weights
        for (int k = 0; k < static_cast<int>(c.points.size()); ++k) {
            const double w = c.weights[static_cast<size_t>(k)];
            if (w == 1.0 || !inView(shown, c.points[static_cast<size_t>(k)])) continue;
            if (out.size() >= kMaxOverlayTexts) return out;
            TextLabel l;
            l.text = weightLabelText(w);
            l.size = {strokeTextWidth(l.text, h), h};
            l.anchor = view.worldToPixel(c.points[static_cast<size_t>(k)]);
            l.curve = i;
            l.index = k;
            const glm::dvec2 dir = labelDirection(c, k, view);
            if (style.layers.labels) {
                // A second line of the name's tag, away from the point: above the name when the name is above the
                // point (y down), else below it; flush with the name's side away from the point.
                const TextLabel name = pointLabel(c, i, k, view, style);
                l.origin.x = dir.x < -0.3  ? name.origin.x + name.size.x - l.size.x
                             : dir.x > 0.3 ? name.origin.x
                                           : name.origin.x + (name.size.x - l.size.x) / 2;
                l.origin.y = dir.y <= 0 ? name.origin.y - 2 - h : name.origin.y + name.size.y + 2;
            } else {
                l.origin = placeBeside(l.anchor, dir, l.size, overlayClearance(style));
            }
            out.push_back(std::move(l));
        }
    }
    return out;
}

std::string continuityBadgeText(const JointContinuity& j) {
    std::string s = 'C' + std::to_string(j.parametric);
    if (j.parametric >= 0 && j.geometric != j.parametric) s += " G" + std::to_string(j.geometric);
    return s;
}

namespace {

// The point of c at a chain's joint t, when the joint is one (points[t] or points[3 t] on unit-patch chains).
std::optional<int> pointAtJoint(const Curve& c, double t, const ViewTransform& view, glm::dvec2 q) {
    const double u = t - curveDomain(c).t0;
    if (!(u >= 0) || u > 1e15) return std::nullopt;
    const long long j = std::llround(u);
    const long long n = static_cast<long long>(c.points.size());
    for (long long k : {j, 3 * j}) {
        if (c.closed && n > 0) k %= n;
        if (k < 0 || k >= n) continue;
        if (glm::length(view.worldToPixel(c.points[static_cast<size_t>(k)]) - q) < 0.5) return static_cast<int>(k);
    }
    return std::nullopt;
}

}  // namespace

std::vector<TextLabel> continuityBadges(std::span<const Curve> curves, const ViewTransform& view, const SceneStyle& style) {
    std::vector<TextLabel> out;
    const Box2 shown = view.visibleWorld();
    const double h = kOverlayTextPx;
    for (int i = 0; i < static_cast<int>(curves.size()); ++i) {
        const Curve& c = curves[static_cast<size_t>(i)];
        if (c.hidden || curveProblem(c)) continue;
        const std::vector<JointContinuity> joints = curveJointContinuity(piecedCurve(c));
        for (size_t k = 0; k < joints.size(); ++k) {
            const JointContinuity& j = joints[k];
            if (!inView(shown, j.point)) continue;
            const glm::dvec2 q = view.worldToPixel(j.point);
            if (out.size() >= kMaxOverlayTexts) return out;
            // The normal on screen (y down) of the curve's direction there; any side when it has none.
            const Point d = curveDeriv(c, j.t);
            glm::dvec2 tangent{d.x, -d.y};
            glm::dvec2 dir = glm::length(tangent) > 0 ? glm::dvec2(-tangent.y, tangent.x) / glm::length(tangent) : glm::dvec2(0, 1);
            if (const std::optional<int> p = pointAtJoint(c, j.t, view, q)) {
                if (glm::dot(dir, labelDirection(c, *p, view)) > 0) dir = -dir;
            } else if (dir.y < 0) {
                dir = -dir;  // below the curve
            }
            TextLabel b;
            b.text = continuityBadgeText(j);
            b.size = {strokeTextWidth(b.text, h), h};
            b.origin = placeBeside(q, dir, b.size, overlayClearance(style));
            b.anchor = q;
            b.curve = i;
            b.index = static_cast<int>(k);
            out.push_back(std::move(b));
        }
    }
    return out;
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] The influence layer
// ---------------------------------------------------------------------------------------------------------

namespace {

std::string shortNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v == 0 ? 0.0 : v);  // no "-0"
    return buf;
}

}  // namespace

std::optional<PointInfluence> pointInfluence(std::span<const Curve> curves, const Selection& selection,
                                             std::span<const char> shown) {
    for (auto it = selection.points.rbegin(); it != selection.points.rend(); ++it) {
        const PointRef& ref = *it;
        if (ref.handle || ref.curve < 0 || ref.curve >= static_cast<int>(curves.size())) continue;
        const Curve& c = curves[static_cast<size_t>(ref.curve)];
        if (ref.index < 0 || ref.index >= static_cast<int>(c.points.size())) continue;
        const bool drawn = shown.size() == curves.size() ? shown[static_cast<size_t>(ref.curve)] != 0
                                                         : !c.hidden && !curveProblem(c);
        if (!drawn) continue;
        PointInfluence in;
        in.curve = ref.curve;
        in.index = ref.index;
        in.ranges = curvePointSupport(c, static_cast<size_t>(ref.index));
        const Domain domain = curveDomain(c);
        if (in.ranges.size() == 1 && in.ranges[0].t0 <= domain.t0 && in.ranges[0].t1 >= domain.t1) {
            in.patchCount = patchCount(c);  // the whole curve: no patches made (a natural cubic's would be solved)
            if (in.patchCount > 0) in.patches = {{0, in.patchCount}};
        } else {
            const CurvePatches patches(c);
            in.patches = patchesWithin(patches, in.ranges);
            in.patchCount = patches.count();
        }
        for (const PatchRange& r : in.patches) in.patchesInside += r.last - r.first;
        const std::string name = 'P' + std::to_string(ref.index);
        if (in.ranges.empty()) {
            in.readout = name + " does not move the curve";
            return in;
        }
        in.readout = name + " moves t in ";
        for (size_t k = 0; k < in.ranges.size(); ++k)
            in.readout += (k ? " and [" : "[") + shortNumber(in.ranges[k].t0) + ", " + shortNumber(in.ranges[k].t1) + "]";
        if (in.patchCount == 1) in.readout += ": the whole curve";
        else if (in.patchesInside == in.patchCount)
            in.readout += ": all " + std::to_string(in.patchCount) + " " + std::string(kindFacts(c.kind).pieces);
        else
            in.readout += ": " + std::to_string(in.patchesInside) + " of " + std::to_string(in.patchCount) + " " +
                          std::string(in.patchCount != 1 ? kindFacts(c.kind).pieces : kindFacts(c.kind).piece);
        return in;
    }
    return std::nullopt;
}

TextLabel influenceReadout(const PointInfluence& influence, std::span<const Curve> curves, const ViewTransform& view,
                           const SceneStyle& style) {
    TextLabel l;
    l.text = influence.readout;
    l.curve = influence.curve;
    l.index = influence.index;
    const double room = view.size.x - 2 * kInfluenceInsetPx;
    const double width = strokeTextWidth(l.text, kInfluenceTextPx);
    const double h = width > room && width > 0 ? std::max(1.0, kInfluenceTextPx * room / width) : kInfluenceTextPx;
    l.size = {strokeTextWidth(l.text, h), h};
    l.anchor = view.worldToPixel(curves[static_cast<size_t>(influence.curve)].points[static_cast<size_t>(influence.index)]);
    // The first corner whose plate (the box and kInfluencePlatePx round it) keeps clear of the point's ring.
    const glm::dvec2 lo = glm::dvec2(view.origin) + kInfluenceInsetPx, hi = glm::dvec2(view.origin + view.size) - kInfluenceInsetPx;
    const glm::dvec2 corners[] = {lo, {hi.x - l.size.x, lo.y}, {lo.x, hi.y - l.size.y}, hi - l.size};
    l.origin = corners[0];
    for (const glm::dvec2& c : corners) {
        const glm::dvec2 nearest = glm::clamp(l.anchor, c, c + l.size);
        if (glm::length(l.anchor - nearest) >= kInfluencePlatePx + l.size.y / 2 + overlayClearance(style)) {
            l.origin = c;
            break;
        }
    }
    return l;
}

namespace {

// The comb's samples of a curve: enough teeth to read a single Bezier's comb, fewer per patch on long chains.
std::vector<CurvatureSample> combSamples(const Curve& c) {
    const PiecedCurve pc = piecedCurve(c);
    if (pc.count == 0) return {};
    const int perPiece = static_cast<int>(std::clamp<size_t>(128 / pc.count, 8, 48));
    return curvatureCombSamples(pc, perPiece, kMaxCombTeeth);
}

}  // namespace

double defaultCombScale(std::span<const Curve> curves, const Box2& view) {
    const double side = std::min(view.max.x - view.min.x, view.max.y - view.min.y);
    if (!(side > 0) || !std::isfinite(side)) return 1.0;
    std::vector<double> k;
    for (const Curve& c : curves)
        if (!c.hidden)
            for (const CurvatureSample& s : combSamples(c)) k.push_back(std::abs(s.curvature));
    const double straight = (side / 8) * (side / 8);
    if (k.empty()) return straight;
    const auto q = k.begin() + static_cast<std::ptrdiff_t>(0.9 * static_cast<double>(k.size() - 1));
    std::nth_element(k.begin(), q, k.end());
    const double scale = side / 10 / *q;
    return *q > 1e-12 / side && std::isfinite(scale) ? scale : straight;
}

std::vector<CombTooth> curvatureComb(const Curve& c, const ViewTransform& view, double scale) {
    std::vector<CombTooth> out;
    for (const CurvatureSample& s : combSamples(c)) {
        // Outwards: against the left normal where the curve turns left (positive curvature), along it otherwise.
        const Point tip = s.point - (scale * s.curvature) * s.normal;
        out.push_back({view.worldToPixel(s.point), view.worldToPixel(tip), s.run});
    }
    return out;
}

MeasureMarks measureMarks(const Curve& c) {
    // The last few curves marked, by value: comparing a curve is far cheaper than measuring it.
    struct Memo {
        Curve curve;
        MeasureMarks marks;
    };
    static thread_local std::vector<Memo> memo;
    for (const Memo& m : memo)
        if (m.curve == c) return m.marks;
    CurveMeasurements m;  // what the marks need of measureCurve, and no more (no length, joints or curvature)
    if (!curveProblem(c)) {
        const PiecedCurve pc = piecedCurve(c);
        m.bounds = curveBounds(pc);
        m.extrema = curveExtrema(pc);
        m.inflections = curveInflections(pc);
    }
    MeasureMarks out = measureMarks(c, m);
    constexpr size_t kMemoCurves = 8;
    if (memo.size() >= kMemoCurves) memo.erase(memo.begin());
    memo.push_back({c, out});
    return out;
}

MeasureMarks measureMarks(const Curve& c, const CurveMeasurements& m) {
    MeasureMarks out;
    if (curveProblem(c)) return out;
    out.valid = true;
    out.bounds = {{m.bounds.min.x, m.bounds.min.y}, {m.bounds.max.x, m.bounds.max.y}};
    for (const Extremum& e : m.extrema)
        if (e.axis < 2) out.extrema.push_back(e.point);
    for (const Inflection& f : m.inflections) out.inflections.push_back({f.point, curveDeriv(c, f.t)});
    return out;
}

bool measureMarked(const Selection& selection, int curve) { return selection.curve < 0 || selection.curve == curve; }

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Picking helpers
// ---------------------------------------------------------------------------------------------------------

std::optional<ConstructionPatch> constructionPatch(const Curve& c, double mu) {
    if (kindFacts(c.kind).construction != Construction::DeCasteljau || curveProblem(c)) return std::nullopt;
    const CurvePatches patches(c);
    const PatchAt at = patches.atConstructionMu(mu);
    return ConstructionPatch{patches.patch(at.index).ctrl, at.mu};
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Grid
// ---------------------------------------------------------------------------------------------------------

GridSpacing gridSpacing(const ViewTransform& view) {
    constexpr double kGridTargetPx = 70;  // major lines at least this far apart
    constexpr double kMinorMinPx = 8;     // minor lines only when at least this far apart
    const double raw = kGridTargetPx / view.scale;
    const double base = std::pow(10.0, std::floor(std::log10(raw)));
    const double m = raw / base;
    const int mant = m <= 1 ? 1 : m <= 2 ? 2 : m <= 5 ? 5 : 10;
    GridSpacing g;
    g.major = mant * base;
    g.minorDiv = mant == 2 ? 4 : 5;
    g.minor = g.major / g.minorDiv;
    g.minorShown = g.minor * view.scale >= kMinorMinPx;
    return g;
}

namespace {

constexpr double kLabelHeightPx = 9;

std::string formatGridValue(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    const std::string s = buf;
    if (s.find_first_not_of("-0.") == std::string::npos) return "0";  // no "-0"
    return s;
}

void addLine(StrokeBatch& b, glm::dvec2 a, glm::dvec2 c) { b.segments.push_back({glm::vec2(a), glm::vec2(c), 0}); }

void addPolyline(StrokeBatch& b, std::span<const glm::dvec2> pts) {
    for (const StrokeSegment& s : strokeSegments(pts)) b.segments.push_back(s);
}

// Grid lines sit on pixel centres, so 1 px lines stay crisp.
double crisp(double p) { return std::floor(p) + 0.5; }

void buildGrid(const ViewTransform& view, const Palette& pal, std::vector<DrawItem>& items) {
    const Box2 vis = view.visibleWorld();
    const GridSpacing grid = gridSpacing(view);
    const double step = grid.major, minor = grid.minor;
    const int minorDiv = grid.minorDiv;
    const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    // The canvas's edges in the image: lines span it, labels stay inside it.
    const double X0 = view.origin.x, Y0 = view.origin.y, X1 = X0 + view.size.x, Y1 = Y0 + view.size.y;

    StrokeBatch minorLines{{pal.gridMinor, 1}, {}}, majorLines{{pal.gridMajor, 1}, {}}, axes{{pal.axis, 1}, {}};
    StrokeBatch labels{{pal.label, 1.1f}, {}};

    if (grid.minorShown) {
        for (long long i = static_cast<long long>(std::ceil(vis.min.x / minor)); i * minor <= vis.max.x; ++i)
            if (i % minorDiv != 0) {
                const double x = crisp(view.worldToPixel(glm::dvec2(i * minor, 0)).x);
                addLine(minorLines, {x, Y0}, {x, Y1});
            }
        for (long long i = static_cast<long long>(std::ceil(vis.min.y / minor)); i * minor <= vis.max.y; ++i)
            if (i % minorDiv != 0) {
                const double y = crisp(view.worldToPixel(glm::dvec2(0, i * minor)).y);
                addLine(minorLines, {X0, y}, {X1, y});
            }
    }
    const glm::dvec2 origin = view.worldToPixel(glm::dvec2(0, 0));
    const double labelRow = std::clamp(origin.y + 4, Y0 + 2, Y1 - 2 - kLabelHeightPx);
    for (long long i = static_cast<long long>(std::ceil(vis.min.x / step)); i * step <= vis.max.x; ++i) {
        const double x = crisp(view.worldToPixel(glm::dvec2(i * step, 0)).x);
        addLine(i == 0 ? axes : majorLines, {x, Y0}, {x, Y1});
        const std::string text = formatGridValue(i * step, decimals);
        for (const auto& line : strokeText(text, {x + 3, labelRow}, kLabelHeightPx)) addPolyline(labels, line);
    }
    for (long long i = static_cast<long long>(std::ceil(vis.min.y / step)); i * step <= vis.max.y; ++i) {
        const double y = crisp(view.worldToPixel(glm::dvec2(0, i * step)).y);
        addLine(i == 0 ? axes : majorLines, {X0, y}, {X1, y});
        if (i == 0) continue;  // the x labels already show 0 at the origin
        const std::string text = formatGridValue(i * step, decimals);
        const double col = std::clamp(origin.x + 4, X0 + 2, X1 - 2 - strokeTextWidth(text, kLabelHeightPx));
        for (const auto& line : strokeText(text, {col, y - 3 - kLabelHeightPx}, kLabelHeightPx)) addPolyline(labels, line);
    }
    for (StrokeBatch* b : {&minorLines, &majorLines, &axes, &labels})
        if (!b->segments.empty()) items.push_back(std::move(*b));
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Scene
// ---------------------------------------------------------------------------------------------------------

// The approximating kinds: their points are a control polygon.
bool hasControlPolygon(CurveKind k) { return kindFacts(k).group == CurveGroup::Approximating; }

glm::dvec2 px(const ViewTransform& view, const Point& p) { return view.worldToPixel(p); }

}  // namespace

SceneGeometry buildSceneGeometry(std::span<const Curve> curves, const ViewTransform& view, const SceneStyle& style,
                                 const SceneFocus& focus, const StrokeCache* cache, const std::vector<CurveMarks>* given) {
    const Palette& pal = paletteFor(style.theme);
    const Layers& L = style.layers;
    SceneGeometry g;
    g.background = pal.background;
    std::vector<DrawItem>& items = g.items;
    const int count = static_cast<int>(curves.size());
    if (cache && (cache->size() != curves.size() || !(cache->view() == view))) cache = nullptr;  // not for these
    std::vector<char> shown(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i)
        shown[static_cast<size_t>(i)] = !curves[i].hidden && (cache ? cache->curve(i).valid : !curveProblem(curves[i]));
    auto visible = [&](int i) { return shown[static_cast<size_t>(i)] != 0; };
    // The points of curve i worth drawing: those of its chunks in view, or all of them.
    std::vector<std::pair<int, int>> ranges;
    auto pointRanges = [&](int i) -> const std::vector<std::pair<int, int>>& {
        ranges.clear();
        if (cache && cache->curve(i).piecewise) {
            for (const StrokeChunk& k : cache->curve(i).chunks)
                if (k.inView) ranges.push_back({k.firstPoint, k.firstPoint + k.pointCount});
        } else {
            ranges.push_back({0, static_cast<int>(curves[i].points.size())});
        }
        return ranges;
    };
    const float thin = 1.25f;
    const float r = style.pointRadiusPx;

    if (L.grid) buildGrid(view, pal, items);

    // The spans of curve i's points worth drawing.
    auto spansOf = [&](int i, std::vector<PointSpan>& out) {
        for (const auto& [a, b] : pointRanges(i)) out.push_back({i, a, b});
    };
    auto pointBatch = [&](PointPart part, StrokeStyle stroke) {
        PointBatch b;
        b.part = part;
        b.style = stroke;
        b.theme = style.theme;
        b.pointRadiusPx = r;
        return b;
    };

    if (L.polygon)
        for (int i = 0; i < count; ++i) {
            if (!visible(i) || !hasControlPolygon(curves[i].kind)) continue;
            PointBatch batch = pointBatch(PointPart::Polygon, {pal.polygon, thin, 5, 4});
            spansOf(i, batch.spans);  // each range with the point that joins it to the next
            items.push_back(std::move(batch));
        }

    if (L.comb) {
        const double scale = style.combScale > 0 ? style.combScale : defaultCombScale(curves, view.visibleWorld());
        for (int i = 0; i < count; ++i) {
            if (!visible(i)) continue;
            const std::vector<CombTooth> teeth = curvatureComb(curves[i], view, scale);
            Rgba toothColour = pal.curveColour(i), envelopeColour = toothColour;
            toothColour.a = 0.45f;
            envelopeColour.a = 0.85f;
            StrokeBatch lines{{toothColour, 1}, {}}, envelope{{envelopeColour, thin}, {}};
            for (size_t k = 0; k < teeth.size(); ++k) {
                addLine(lines, teeth[k].base, teeth[k].tip);
                if (k > 0 && teeth[k - 1].run == teeth[k].run) addLine(envelope, teeth[k - 1].tip, teeth[k].tip);
            }
            if (!lines.segments.empty()) items.push_back(std::move(lines));
            if (!envelope.segments.empty()) items.push_back(std::move(envelope));
        }
    }

    // The measure layers' marks: given (the editor's, perhaps stale) or measured here. marks[i] is curve i's, or
    // nullptr where it is not marked.
    const bool anyMarks = L.bounds || L.extrema || L.inflections;
    std::vector<const MeasureMarks*> marks(anyMarks ? static_cast<size_t>(count) : 0, nullptr);
    std::vector<float> marksAlpha(marks.size(), 1.0f);
    std::vector<MeasureMarks> measuredHere(given ? 0 : marks.size());
    for (int i = 0; i < static_cast<int>(marks.size()); ++i) {
        if (!visible(i) || !measureMarked(focus.selection, i)) continue;
        const size_t k = static_cast<size_t>(i);
        if (!given) {
            measuredHere[k] = measureMarks(curves[i]);
            marks[k] = &measuredHere[k];
        } else if (k < given->size() && (*given)[k].marks) {
            marks[k] = (*given)[k].marks.get();
            if ((*given)[k].stale) marksAlpha[k] = kStaleMarksAlpha;
        }
        if (marks[k] && !marks[k]->valid) marks[k] = nullptr;
    }
    auto faded = [&](Rgba c, size_t k) {
        c.a *= marksAlpha[k];
        return c;
    };
    if (L.bounds)
        for (int i = 0; i < count; ++i) {
            const MeasureMarks* m = marks[static_cast<size_t>(i)];
            if (!m) continue;
            const glm::dvec2 a = view.worldToPixel(m->bounds.min), b = view.worldToPixel(m->bounds.max);
            const glm::dvec2 box[] = {a, {b.x, a.y}, b, {a.x, b.y}, a};
            items.push_back(StrokeBatch{{faded(pal.curveColour(i), static_cast<size_t>(i)), thin, 6, 4}, strokeSegments(box)});
        }

    MarkerBatch constructionPoints, pointOfMu;
    if (L.construction)
        for (int i = 0; i < count; ++i) {
            if (!visible(i) || (focus.selection.curve >= 0 && focus.selection.curve != i)) continue;
            std::vector<std::vector<Point>> levels;
            int firstLevel = L.polygon ? 1 : 0;  // level 0 is the control polygon: drawn here when no layer draws it
            if (kindFacts(curves[i].kind).construction == Construction::DeBoor) {
                if (curveProblem(curves[i])) continue;
                // de Boor: level 0 is the p + 1 active control points, drawn solid and ringed.
                levels = deBoorLevels(curves[i], curveParameterAtMu(curves[i], focus.mu)).levels;
                firstLevel = 0;
                const Rgba colour = pal.constructionLevel(0, static_cast<int>(levels.size()) - 1);
                for (const Point& p : levels[0])
                    constructionPoints.markers.push_back({glm::vec2(px(view, p)), r + 3.5f, MarkerShape::Square, Rgba(0), colour, 1.5f});
            } else {
                const std::optional<ConstructionPatch> patch = constructionPatch(curves[i], focus.mu);
                if (!patch) continue;
                levels = deCasteljauLevels(patch->ctrl, patch->localMu);
            }
            const int n = static_cast<int>(levels.size()) - 1;  // the degree
            for (int l = firstLevel; l < n; ++l) {
                const Rgba colour = pal.constructionLevel(l, n);
                std::vector<glm::dvec2> poly;
                for (const Point& p : levels[l]) poly.push_back(px(view, p));
                items.push_back(StrokeBatch{{colour, thin}, strokeSegments(poly)});
                if (l > 0)
                    for (const glm::dvec2& q : poly)
                        constructionPoints.markers.push_back({glm::vec2(q), 3.5f, MarkerShape::Disc, colour, pal.background, 1});
            }
            pointOfMu.markers.push_back({glm::vec2(px(view, levels[n][0])), r + 1.5f, MarkerShape::Disc, pal.pointOfMu, pal.ink, 1.5f});
        }

    // Under the curves: the highlighter over the patches the selected point moves, and a tick across the curve at
    // each end of that range inside the domain.
    const std::optional<PointInfluence> influence =
        L.influence ? pointInfluence(curves, focus.selection, shown) : std::optional<PointInfluence>();
    if (influence) {
        const Curve& c = curves[static_cast<size_t>(influence->curve)];
        const float haloWidth = style.lineWidthPx + kInfluenceHaloPx;
        StrokeBatch halo{{pal.influence, haloWidth}, {}}, ticks{{pal.ink, 2}, {}};
        // The whole curve (a natural cubic's, a Bezier's point): its stroke as the renderer keeps it, drawn wider in
        // the highlighter's colour, rather than the curve flattened again (and a natural cubic solved) every frame.
        const bool whole = influence->patches.size() == 1 && influence->patches[0].first == 0 &&
                           influence->patches[0].last == influence->patchCount;
        if (whole) items.push_back(CurveStrokeRef{influence->curve, {pal.influence, haloWidth}});
        const std::optional<CurvePatches> patches = whole ? std::nullopt : std::optional<CurvePatches>(std::in_place, c);
        const glm::dvec2 lo = glm::dvec2(view.origin), hi = lo + glm::dvec2(view.size);
        const PatchFlattening how{style.tolerancePx, view.toPixels(), Box2{lo - 64.0, hi + 64.0}};
        std::vector<glm::dvec2> run;
        for (const PatchRange& pr : whole ? std::vector<PatchRange>{} : influence->patches) {
            run.clear();
            flattenPatches(
                *patches, how,
                [&](const FlatPatch& fp) {
                    for (const FlatVertex& v : fp.vertices)
                        if (run.empty() || run.back() != glm::dvec2(v.p.x, v.p.y)) run.push_back({v.p.x, v.p.y});
                },
                pr.first, pr.last);
            addPolyline(halo, run);
        }
        const Domain d = curveDomain(c);
        const double half = haloWidth / 2.0 + 4.0;
        for (const Domain& r : influence->ranges)
            for (const double t : {r.t0, r.t1}) {
                if (t <= d.t0 || t >= d.t1) continue;
                const Point dv = curveDeriv(c, t);
                const glm::dvec2 dir{dv.x, -dv.y};  // on screen, y down
                if (!(glm::length(dir) > 0)) continue;
                const glm::dvec2 q = view.worldToPixel(curveEval(c, t)), n = glm::dvec2(-dir.y, dir.x) / glm::length(dir);
                addLine(ticks, q - n * half, q + n * half);
            }
        if (!halo.segments.empty()) items.push_back(std::move(halo));
        if (!ticks.segments.empty()) items.push_back(std::move(ticks));
    }

    if (L.curve)
        for (int i = 0; i < count; ++i)
            if (visible(i))
                items.push_back(CurveStrokeRef{i, {pal.curveColour(i), style.lineWidthPx + (i == focus.selection.curve ? 1.5f : 0.0f)}});

    if (L.tangents) {
        // The whole gradient line through each knot; the forward end (the draggable handle) is marked.
        PointBatch lines = pointBatch(PointPart::GradientLines, {pal.handle, thin});
        for (int i = 0; i < count; ++i)
            if (visible(i) && hasGradientHandles(curves[i].kind)) spansOf(i, lines.spans);
        if (PointPieces(lines, curves, view).size() > 0) {
            PointBatch ends = pointBatch(PointPart::GradientEnds, {});
            ends.spans = lines.spans;
            items.push_back(std::move(lines));
            items.push_back(std::move(ends));
        }
    }

    if (L.inflections) {  // a tick across the curve, along its normal on screen; stale ones in a batch of their own
        StrokeBatch ticks{{pal.ink, 2}, {}}, staleTicks{{pal.ink, 2}, {}};
        staleTicks.style.colour.a = pal.ink.a * kStaleMarksAlpha;
        for (size_t k = 0; k < marks.size(); ++k) {
            if (!marks[k]) continue;
            StrokeBatch& into = marksAlpha[k] < 1 ? staleTicks : ticks;
            for (const MeasureMarks::Tick& t : marks[k]->inflections) {
                const glm::dvec2 d{t.direction.x, -t.direction.y};  // on screen, y down
                if (!(glm::length(d) > 0)) continue;
                const glm::dvec2 q = view.worldToPixel(t.point), n = glm::dvec2(-d.y, d.x) / glm::length(d);
                addLine(into, q - n * double(kInflectionTickHalfPx), q + n * double(kInflectionTickHalfPx));
            }
        }
        for (StrokeBatch* b : {&staleTicks, &ticks})
            if (!b->segments.empty()) items.push_back(std::move(*b));
    }

    if (!constructionPoints.markers.empty()) items.push_back(std::move(constructionPoints));

    if (L.points) {
        PointBatch points = pointBatch(PointPart::Points, {});
        for (int i = 0; i < count; ++i)
            if (visible(i)) spansOf(i, points.spans);
        if (PointPieces(points, curves, view).size() > 0) items.push_back(std::move(points));
    }

    if (!pointOfMu.markers.empty()) items.push_back(std::move(pointOfMu));

    if (L.extrema) {  // over the points: an extremum is often beside a knot, whose disc would hide it
        MarkerBatch diamonds;
        for (size_t k = 0; k < marks.size(); ++k)
            if (marks[k])
                for (const Point& p : marks[k]->extrema)
                    diamonds.markers.push_back({glm::vec2(px(view, p)), kExtremumRadiusPx, MarkerShape::Diamond,
                                                faded(pal.extremum, k), faded(pal.ink, k), 1.25f});
        if (!diamonds.markers.empty()) items.push_back(std::move(diamonds));
    }

    // Names and badges over everything but the highlights: text in the label colour, badges in ink.
    auto addTexts = [&](const std::vector<TextLabel>& texts, Rgba colour, float width) {
        StrokeBatch b{{colour, width}, {}};
        for (const TextLabel& t : texts)
            for (const auto& line : strokeText(t.text, t.origin, t.size.y)) addPolyline(b, line);
        if (!b.segments.empty()) items.push_back(std::move(b));
    };
    if (L.labels) addTexts(pointLabels(curves, view, style), pal.label, 1.2f);
    if (L.badges) addTexts(continuityBadges(curves, view, style), pal.ink, 1.2f);
    if (L.weights) addTexts(weightLabels(curves, view, style), pal.label, 1.2f);
    if (influence) {  // on a plate of the background (one wide capsule), so the grid's lines and numbers stay behind it
        const TextLabel t = influenceReadout(*influence, curves, view, style);
        Rgba plate = pal.background;
        plate.a = 0.9f;
        const double y = t.origin.y + 0.5 * t.size.y;
        items.push_back(StrokeBatch{{plate, static_cast<float>(t.size.y + 2 * kInfluencePlatePx)},
                                    {{glm::vec2(t.origin.x, y), glm::vec2(t.origin.x + t.size.x, y), 0}}});
        addTexts({t}, pal.ink, 1.3f);
    }

    // The editor's highlights: rings around selected points (solid) and the hovered one (faint).
    MarkerBatch rings;
    auto ring = [&](const PointRef& ref, float alpha) {
        if (ref.curve < 0 || ref.curve >= count || !visible(ref.curve)) return;
        const Curve& c = curves[ref.curve];
        if (ref.index < 0 || ref.index >= static_cast<int>(c.points.size())) return;
        if (ref.handle ? !(L.tangents && hasGradientHandles(c.kind)) : !L.points) return;
        const Point p = ref.handle ? knotHandle(c, static_cast<size_t>(ref.index)) : c.points[ref.index];
        Rgba ink = pal.ink;
        ink.a = alpha;
        rings.markers.push_back({glm::vec2(px(view, p)), r + 4, MarkerShape::Disc, Rgba(0), ink, 2});
    };
    for (const PointRef& ref : focus.selection.points) ring(ref, 1);
    if (focus.selection.hovered) ring(*focus.selection.hovered, 0.45f);
    if (!rings.markers.empty()) items.push_back(std::move(rings));
    return g;
}

}  // namespace splinelab
