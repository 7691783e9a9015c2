// A scene turned into drawing primitives in pixel space: stroke batches and markers, in drawing order.
// No GL (NanoVG's split): the GL backend in renderer.cpp only uploads and draws what this builds, and
// tests and the editor's picking read the same positions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "curves/curve.hpp"
#include "curves/measure.hpp"
#include "curves/patches.hpp"
#include "render/scene_style.hpp"
#include "render/view_transform.hpp"
#include "scene/selection.hpp"

namespace splinelab {

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Colours: Okabe-Ito, safe for colour-blind viewers, ordered so neighbours also differ in lightness
// ---------------------------------------------------------------------------------------------------------

using Rgba = glm::vec4;  // straight (not premultiplied) alpha, components in [0, 1]

struct Palette {
    Rgba background, gridMinor, gridMajor, axis, label, polygon, handle, ink, pointOfMu;
    Rgba extremum;             // the extrema layer's diamonds (outlined in ink)
    Rgba influence;            // the influence layer's highlighter under the curve
    std::vector<Rgba> curves;  // curve i uses curves[i % size]
    Rgba curveColour(int i) const { return curves[static_cast<size_t>(i) % curves.size()]; }
    Rgba constructionLevel(int level, int levels) const;  // graded (viridis-like ramp, lightness monotonic)
    Theme theme = Theme::Light;
};
const Palette& paletteFor(Theme theme);

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Primitives
// ---------------------------------------------------------------------------------------------------------

struct StrokeSegment {
    glm::vec2 a, b;  // pixels
    float s0 = 0;    // length along the stroke at a, for dashes
};
struct StrokeStyle {
    Rgba colour{0, 0, 0, 1};
    float widthPx = 1;
    float dashPx = 0, gapPx = 0;  // dashPx == 0: solid
    bool operator==(const StrokeStyle&) const = default;
};
// Segments of one colour and width, drawn as the union of round-capped capsules: overlaps at joins are not
// blended twice, so joins have neither gaps nor spikes nor dark knots.
struct StrokeBatch {
    StrokeStyle style;
    std::vector<StrokeSegment> segments;
};
// The stroke of document curve `curve`, whose segments the renderer caches per curve (see curveStroke).
struct CurveStrokeRef {
    int curve = -1;
    StrokeStyle style;
};

enum class MarkerShape : int { Disc = 0, Square = 1, Diamond = 2 };
struct Marker {
    glm::vec2 centre;       // pixels
    float radiusPx = 4;     // outer radius (half side for squares)
    MarkerShape shape = MarkerShape::Disc;
    Rgba fill{0, 0, 0, 1};  // alpha 0: hollow
    Rgba outline{0, 0, 0, 1};
    float outlineWidthPx = 1.5f;
};
struct MarkerBatch {
    std::vector<Marker> markers;
};

// What grows with the curves' points (control polygons, Hermite gradient lines and handles, the points' markers)
// is described, not built: PointPieces makes it a bounded piece at a time, so a frame of 10^6 points holds no
// 10^6-entry array. The pieces, end to end, are the batch the description stands for.
enum class PointPart : int {
    Polygon,        // strokes: each span's points as one polyline, with the point that joins it to the next (a
                    // closed curve's last span goes on to point 0: its polygon is closed)
    GradientLines,  // strokes: the whole gradient line through each Hermite knot
    GradientEnds,   // markers: a diamond on each Hermite handle
    Points,         // markers: discs on the curve, hollow squares off it
};
struct PointSpan {
    int curve = -1;
    int first = 0, last = 0;  // points [first, last) of curves[curve]
};
struct PointBatch {
    PointPart part = PointPart::Points;
    StrokeStyle style;            // for the stroke parts: one batch of this style (one union of capsules)
    Theme theme = Theme::Light;   // for the marker parts: their colours (paletteFor(theme)) and size
    float pointRadiusPx = 5.5f;
    std::vector<PointSpan> spans; // in drawing order
    bool strokes() const { return part == PointPart::Polygon || part == PointPart::GradientLines; }
};

using DrawItem = std::variant<StrokeBatch, CurveStrokeRef, MarkerBatch, PointBatch>;

struct SceneGeometry {
    Rgba background;
    std::vector<DrawItem> items;  // in drawing order: grid, polygons, construction, curves, handles, points
};

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Building
// ---------------------------------------------------------------------------------------------------------

class StrokeCache;
struct CurveMarks;
// What the user points at, passed to the drawing beside the style: the selection (drawn highlighted; the influence
// and measure layers follow it) and mu, the construction's parameter. The editor keeps one; render makes one from
// --select and --mu.
struct SceneFocus {
    Selection selection;
    double mu = 0.5;  // in [0, 1] over the whole curve: a chain of k patches shows the patch holding mu * k
    bool operator==(const SceneFocus&) const = default;
};
// Everything but the curves' own segments (those come from curveStroke, cached by the renderer). With a cache
// updated for these curves and this view, the points, handles and polygons of long curves are emitted only for
// the chunks in view, and validity comes from the cache (no O(points) check per frame). The measure layers' marks
// come from `marks` (one per curve, made elsewhere: the editor measures on a worker thread) when it is given, and
// are otherwise measured here, synchronously (measureMarks: `render` has no frames to spread the work over).
SceneGeometry buildSceneGeometry(std::span<const Curve> curves, const ViewTransform& view, const SceneStyle& style,
                                 const SceneFocus& focus, const StrokeCache* cache = nullptr, const std::vector<CurveMarks>* marks = nullptr);

// A curve flattened in pixel space: its exact Bezier pieces mapped to pixels (affine maps commute with
// Bezier) and flattened to tolPx, so the polyline is within tolPx of the true curve at this zoom.
struct PixelPolyline {
    std::vector<glm::dvec2> points;
    std::vector<int> pieceStart;  // index in points of each Bezier piece's first vertex (for per-patch updates)
};
PixelPolyline flattenToPixels(const Curve& c, const ViewTransform& view, double tolPx);  // empty if invalid
std::vector<StrokeSegment> strokeSegments(std::span<const glm::dvec2> polyline);       // with running lengths

// A marker batch of more than this many points is drawn at a level of detail: one marker per pixel cell (the
// first one whose centre falls in it), and none whose centre is farther outside the image than a marker's
// radius. A fitted view of 10^6 points then draws a few thousand markers instead of 2,000,000; the picture
// changes only where markers overlap to within a pixel. Smaller batches, and every golden image, draw them all.
inline constexpr std::size_t kMarkerDetailLimit = 20000;

// A PointBatch's primitives a piece at a time, in the batch's order; the curves and view must be those it was
// built for (valid curves). Restart to go through it again (strokes are drawn in two passes).
class PointPieces {
public:
    PointPieces(const PointBatch& batch, std::span<const Curve> curves, const ViewTransform& view);
    // Primitives in all pieces together: exactly what next gives, except that a marker batch over
    // kMarkerDetailLimit gives at most this many (one per pixel cell).
    std::size_t size() const { return size_; }
    bool thinned() const { return thin_; }  // markers at one per pixel cell (kMarkerDetailLimit)
    // Appends up to max of the next primitives to out (segments for the stroke parts, markers for the others);
    // returns how many it appended: 0 once everything was given.
    std::size_t next(std::vector<StrokeSegment>& out, std::size_t max);
    std::size_t next(std::vector<Marker>& out, std::size_t max);
    void restart();

private:
    bool advance();  // to the next span with something left; false at the end
    const PointBatch& batch_;
    std::span<const Curve> curves_;
    ViewTransform view_;
    std::size_t size_ = 0;
    std::size_t span_ = 0;
    int next_ = 0;     // the next point of spans[span_] to emit
    double s_ = 0;     // a polygon's running length so far in this span
    bool thin_ = false;                   // markers: one per pixel cell
    int cellMargin_ = 0;                  // cells kept beyond each side of the image (a marker's radius)
    glm::ivec2 cells_{0, 0};              // the image and its margins, in pixel cells
    std::vector<std::uint64_t> taken_;    // a bit per cell: a marker's centre fell in it
};

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Overlays: the points' names, the curvature comb, the joints' continuity
// ---------------------------------------------------------------------------------------------------------

// A line of stroke-font text (strokeText) in pixels, beside the thing it names.
struct TextLabel {
    std::string text;
    glm::dvec2 origin{0, 0};  // the text's top-left corner
    glm::dvec2 size{0, 0};    // its width and height
    glm::dvec2 anchor{0, 0};  // the marker or joint it names
    int curve = -1;
    int index = -1;           // the point (labels) or the joint, in curveJointContinuity's order (badges)
};
inline constexpr double kOverlayTextPx = 10;  // the height of labels and badges

// Where a box of this size goes beside anchor in the unit direction dir: every point b of the box has
// dot(b - anchor, dir) >= clearance, and the box's centre is on the ray. Returns the top-left corner.
glm::dvec2 placeBeside(glm::dvec2 anchor, glm::dvec2 dir, glm::dvec2 size, double clearance);

// Which way from point index of c its label goes (pixels, unit): away from its neighbours in the points' order
// (the bisector of the outside angle), perpendicular to them (upwards) when they are in line, up-right when alone.
glm::dvec2 labelDirection(const Curve& c, int index, const ViewTransform& view);

// The labels layer: "P<i>" (the editor's name of points[i]) beside each shown point in view, clear of its
// marker and of the selection ring around it (radius pointRadiusPx + 4, 2 px wide). Points of a curve that are
// equal share one label at the first of them, "P0 = P8" (its index the first's). At most kMaxOverlayTexts.
inline constexpr size_t kMaxOverlayTexts = 4000;
std::vector<TextLabel> pointLabels(std::span<const Curve> curves, const ViewTransform& view, const SceneStyle& style);

// The weights layer: "w 0.7071" (the weight to 4 significant digits) beside each shown bspline control point in view
// whose weight is not 1, clear of its marker: where its name would go (labelDirection), or, when the labels layer
// shows the name, as a second line of it, on the side away from the point. At most kMaxOverlayTexts.
std::string weightLabelText(double weight);
std::vector<TextLabel> weightLabels(std::span<const Curve> curves, const ViewTransform& view, const SceneStyle& style);

// A joint's continuity as a badge: its parametric class, and the geometric one when it differs: "C2", "C1",
// "C0 G1", "C1 G2", "C1 G0" (a stationary joint); "C-1" when even the positions differ.
std::string continuityBadgeText(const JointContinuity& j);
// The badges layer: for each shown curve, every joint of curveJointContinuity (measure's, one home) in view,
// its text beside it along the curve's normal there, clear of the point's marker, on the side away from its label
// when the joint is a labelled point.
std::vector<TextLabel> continuityBadges(std::span<const Curve> curves, const ViewTransform& view, const SceneStyle& style);

// The comb layer's teeth of one curve (pixels): at curvatureCombSamples' parameters, from the curve's point a line
// along the normal, scale x |signed curvature| world units long, to the outside of the bend (away from the centre
// of curvature); the envelope joins the tips of one run in order. A 3D curve's comb is its drawn projection's.
struct CombTooth {
    glm::dvec2 base, tip;
    size_t run;
};
inline constexpr size_t kMaxCombTeeth = 4096;  // per curve
std::vector<CombTooth> curvatureComb(const Curve& c, const ViewTransform& view, double scale);
// The comb scale that suits these curves in this view: the one at which a tooth at the 90th percentile of |curvature|
// over the shown curves' comb samples is a tenth of the view's shorter side (so a sharp tip does not shrink the rest
// of the comb to nothing); (side / 8)^2 when the curves are straight.
double defaultCombScale(std::span<const Curve> curves, const Box2& view);

// The influence layer: where the curve depends on the selected point, from the curves' rule (curvePointSupport), as
// the whole patches it covers (patchesWithin), and its readout: "P6 moves t in [3, 7]: 4 of 9 spans" (the kind's
// word for a patch: spans of a bspline, segments of a catmull-rom, pieces of the global kinds, patches of the
// chains), "P2 moves t in [0, 1]: the whole curve", "P0 does not move the curve".
struct PointInfluence {
    int curve = -1, index = -1;
    std::vector<Domain> ranges;
    std::vector<PatchRange> patches;
    size_t patchesInside = 0, patchCount = 0;
    std::string readout;
};
// Of the selection's last point that is not a Hermite handle, on a shown valid curve; nullopt when there is none.
// shown, when given (one per curve), says which curves are shown and valid (the scene knows it from its stroke cache:
// no O(points) check per frame); otherwise that is checked here.
std::optional<PointInfluence> pointInfluence(std::span<const Curve> curves, const Selection& selection,
                                             std::span<const char> shown = {});
// The readout's place: a corner of the canvas, kInfluenceInsetPx in, the first of top-left, top-right, bottom-left,
// bottom-right whose plate (a capsule round the text, kInfluencePlatePx + half the text height beyond it, in the background colour) keeps
// clear of the selected point's ring; top-left when none does. kInfluenceTextPx high, smaller when the canvas is too
// narrow for the line. anchor is the point.
inline constexpr double kInfluenceTextPx = 13;
inline constexpr double kInfluenceInsetPx = 14;
inline constexpr double kInfluencePlatePx = 6;
TextLabel influenceReadout(const PointInfluence& influence, std::span<const Curve> curves, const ViewTransform& view,
                           const SceneStyle& style);
inline constexpr float kInfluenceHaloPx = 10;  // the highlighter is the curve's width plus this

// The bounds, extrema and inflections layers of one curve (world units): curveBounds' box of the drawn (x, y),
// curveExtrema's points of x and y (the projection's: a 3D curve's z extrema are not drawn) and curveInflections'
// points with the curve's derivative there (the direction the tick crosses), from measure (one home). Empty for an
// invalid curve. Made again only when the curve changed: the editor redraws an unchanged curve every frame, and a
// 10^4-point curve takes a tenth of a second to measure.
struct MeasureMarks {
    bool valid = false;
    Box2 bounds;
    std::vector<Point> extrema;
    struct Tick {
        Point point, direction;
    };
    std::vector<Tick> inflections;
};
MeasureMarks measureMarks(const Curve& c);
// The same marks from measurements made already (m = measureCurve(c), or any with its bounds, extrema and
// inflections): what the editor's worker thread makes, so that the layers and the Measure panel share one measuring.
MeasureMarks measureMarks(const Curve& c, const CurveMeasurements& m);
// The marks of one curve as a caller hands them to buildSceneGeometry: those of the curve, or, while it is measured
// again (a drag of a long curve), those of its last measured version, stale, drawn at kStaleMarksAlpha so that they
// read as "updating"; none (nullptr) while a curve was never measured.
struct CurveMarks {
    std::shared_ptr<const MeasureMarks> marks;
    bool stale = false;
};
inline constexpr float kStaleMarksAlpha = 0.35f;
// Which curves the measure layers mark: the selected curve, or every shown curve when none is selected.
bool measureMarked(const Selection& selection, int curve);
inline constexpr float kInflectionTickHalfPx = 8.5f;  // the tick's half length across the curve, and its width 2 px
inline constexpr float kExtremumRadiusPx = 5.0f;      // the diamond's half diagonal

// ---------------------------------------------------------------------------------------------------------
// [SECTION] What the editor picks and drags (world units)
// ---------------------------------------------------------------------------------------------------------

// The grid at this zoom, drawn by the scene and snapped to by the editor: major lines on a 1-2-5 sequence at least
// 70 px apart, minor lines (a fifth, a quarter of a 2) shown when at least 8 px apart.
struct GridSpacing {
    double major = 1, minor = 0.2;  // world units
    int minorDiv = 5;               // minor lines per major step
    bool minorShown = true;
    double snapStep() const { return minorShown ? minor : major; }  // the finest lines drawn
};
GridSpacing gridSpacing(const ViewTransform& view);

// The patch de Casteljau's construction shows at mu in [0, 1] over the whole curve, and its local parameter
// (CurvePatches::atConstructionMu: of k patches the one holding mu k). Bezier kinds only.
struct ConstructionPatch {
    std::vector<Point> ctrl;  // the patch's control points (world)
    double localMu = 0;
};
std::optional<ConstructionPatch> constructionPatch(const Curve& c, double mu);

}  // namespace splinelab
