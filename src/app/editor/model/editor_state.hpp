// The editor without a window: the open document, its file, history, view, selection and the tools that
// act on them. The window and the panels translate input into these calls; tests call them directly.
//
// [SECTION] State
// [SECTION] Pointer tools (pixel coordinates are framebuffer pixels, as in ViewTransform)
// [SECTION] Edits (each one undo step)
// [SECTION] History
// [SECTION] View
// [SECTION] Files
// [SECTION] The lecture tour
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "editor/model/curve_length_cache.hpp"
#include "editor/model/history.hpp"
#include "editor/model/picking.hpp"
#include "editor/model/point_index.hpp"
#include "io/document.hpp"
#include "io/export.hpp"
#include "scene/scene_edits.hpp"
#include "render/scene_geometry.hpp"
#include "render/scene_style.hpp"
#include "render/view_transform.hpp"

namespace splinelab {

// ---------------------------------------------------------------------------------------------------------
// [SECTION] State
// ---------------------------------------------------------------------------------------------------------

struct Modifiers {
    bool shift = false;  // adds to the selection
    bool ctrl = false;   // snaps to the grid while dragging
    bool alt = false;    // on a bspline control point: the vertical drag sets its weight (WeightDrag)
};

// A drag in progress: the points it moves and where they started, so that every step moves them from
// their original positions (no drift) and the whole drag becomes one undo step.
struct PointDrag {
    glm::dvec2 startPixel{0, 0};
    PointRef primary;                  // the point under the mouse: it is the one that snaps
    struct Moved {
        PointRef ref;
        Point start;                   // world position at the start (handle: handle position)
        std::optional<Point> startTangent;  // handles: the explicit gradient before, if there was one
    };
    std::vector<Moved> moved;
    // Bezier-spline points that move by the joint rules, not by the selection (joint_modes.hpp): the handles a
    // dragged joint carries, the opposite handle of a dragged one, the handles of auto joints beside a dragged joint.
    std::vector<Moved> followers;
    std::vector<std::pair<int, Curve>> curvesBefore;  // curves whose change is not a point edit (a default
                                                      // gradient made explicit, an auto joint made smooth), as they were
    bool changed = false;
};

// A drag of the curve itself (curve_drag.hpp), grabbed at parameter t away from its points: each step moves the
// control points from where they were at the press by the least change that puts the curve's point at t under the
// cursor. The whole drag is one undo step; Escape puts everything back.
struct CurveDrag {
    int curve = -1;
    double t = 0;
    glm::dvec2 startPixel{0, 0};
    Point grabbed{0.0};           // the curve's point at t when pressed
    Curve before;                 // the curve as it was
    std::vector<size_t> touched;  // the points a step may move (restored before each step)
    bool changed = false;
};

// Alt+drag on a bspline's control point: the vertical distance dragged scales its weight exponentially (up heavier,
// by e every kWeightDragPixelsPerE pixels), so a weight stays positive and a drag back returns it exactly. The curve
// gains weights (all 1) at the press; the whole drag is one undo step, Escape puts the curve back.
struct WeightDrag {
    int curve = -1;
    int index = -1;
    glm::dvec2 startPixel{0, 0};
    Curve before;         // the curve as it was
    double startWeight = 1;
    bool changed = false;
};
inline constexpr double kWeightDragPixelsPerE = 120;
// Weights a drag cannot pass (a weight of 1e-6 next to 1 already makes the point's pull vanish).
inline constexpr double kMinDraggedWeight = 1e-6, kMaxDraggedWeight = 1e6;

// A rubber band dragged from empty canvas: the points inside it are selected as it moves (added to those
// selected before with Shift). Escape gives the selection back as it was before the press.
struct BoxSelect {
    glm::dvec2 startPixel{0, 0}, currentPixel{0, 0};
    std::vector<PointRef> base;      // kept while the band moves: the selection before (Shift), else nothing
    Selection beforePress;           // what Escape restores
};

// A box smaller than this (pixels, both sides) is a click, not a box.
inline constexpr double kBoxSelectMinPx = 3;

// One stop of the lecture tour: a figure, what it shows, and the user's edits of it.
struct TourStop {
    std::string part;   // the part of the tour it belongs to ("Beyond the lecture"); empty: the lecture's own
    std::string title;
    std::string text;
    std::string sourceName;  // e.g. "lecture/de-casteljau.json"
    std::string path;        // once saved as a file
    Document document;
    History history;
    std::uint64_t savedId = 0;
    Layers layers;
    double mu = 0.5;
    std::optional<PointRef> select;  // the point selected when the stop is shown (its "select": "CURVE:POINT")
};

struct StatusLine {
    std::string text;
    bool error = false;
    double age = 0;  // seconds since it was set (ageStatus): a stale message is cleared
};

// A message is stale, and the status bar clears it, this long after it was set (an error stays longer).
inline constexpr double kStatusStaleSeconds = 8;
inline constexpr double kStatusErrorStaleSeconds = 20;

struct EditorState {
    Document doc;
    std::string path;               // where Save writes; empty: not saved yet (Save asks for a path)
    std::string displayName = "untitled";
    History history;
    std::uint64_t savedId = 0;      // history id of the state last saved or loaded
    SceneStyle style;               // theme, layers, widths, tolerance: how the renderer draws
    SceneFocus focus;               // the selection, the hovered point, mu: what the renderer highlights
    ViewTransform view;             // framebuffer pixels; its canvas is the window's canvas (see setCanvas)
    bool viewFollowsDocument = true;  // no zoom or pan yet: a resize refits the document's view, as render does
    PickOptions pick;               // radius in framebuffer pixels (the window scales it by the DPI factor)
    StatusLine status;
    bool playing = false;           // mu animates
    double playSpeed = 0.25;        // mu per second
    std::optional<PointDrag> drag;
    std::optional<CurveDrag> curveDrag;  // the curve itself grabbed (an approximating kind)
    std::optional<WeightDrag> weightDrag;  // a bspline control point's weight dragged (Alt)
    std::optional<BoxSelect> box;   // a rubber band in progress
    std::optional<glm::dvec2> cursorPixel;  // where the pointer last moved over the canvas (none: it left)
    std::vector<TourStop> tour;     // empty unless the bundled tour is open
    int tourIndex = -1;
    // Every change to doc goes through noteEdit (the tools below do it): the pick index follows at once, and
    // edits collects them for the renderer, which the window hands to Renderer::draw and then clears.
    PointIndex pickIndex;
    SceneEdits edits;
    // The cursor readout's arc-length table (cursor_readout.hpp), made when the readout first needs it and kept
    // until noteEdit reports an edit of its curve: mutable, as the readout is asked of a const state every frame.
    mutable CurveLengthCache readoutLengths;

    bool dirty() const { return history.currentId() != savedId; }
};

// A fresh editor on a document (as opened from path, or untitled when path is empty), its view fitted to a
// canvas of that size (the whole image; the window then sets its canvas with setCanvas).
EditorState makeEditorState(Document doc, std::string path, glm::ivec2 size);
EditorState makeEditorState(Document doc, std::string path, PixelRect canvas);

// Tells the pick index and the pending render edits that doc changed as e says (after the change was made).
void noteEdit(EditorState& s, const SceneEdit& e);

void setStatus(EditorState& s, std::string text, bool error = false);
std::string windowTitle(const EditorState& s);  // "name.json* - splinelab": the unsaved mark is '*'

bool isSelected(const EditorState& s, const PointRef& ref);
void selectCurve(EditorState& s, int curve);    // -1: none; clears the point selection
void clearSelection(EditorState& s);
void validateSelection(EditorState& s);         // drops references that no longer exist (after undo, delete...)

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Pointer tools (pixel coordinates are framebuffer pixels, as in ViewTransform)
// ---------------------------------------------------------------------------------------------------------

// Left button down: picks a point (selects it, shift toggles it in the selection, and starts a drag of the
// selection; with Alt on a bspline's control point, a drag of its weight instead, WeightDrag), else a curve (selects it and grabs it: a bezier, bezier-spline or bspline is dragged by the curve
// itself at the picked t, see CurveDrag; an interpolating kind by its knot nearest to the press), else clears the
// point selection (the selected curve stays, so a double-click on empty canvas can append to it; Shift keeps it)
// and starts a rubber band.
void pointerDown(EditorState& s, glm::dvec2 pixel, Modifiers mods);
// Mouse moved: drags the selection (Ctrl snaps the point under the mouse to the grid) or the grabbed curve (Ctrl
// snaps the grabbed point), moves the rubber band (selecting the points inside it), or updates the hover. A
// bezier-spline's joints carry their handles, and its handles follow their joints' modes (joint_modes.hpp).
void pointerMove(EditorState& s, glm::dvec2 pixel, Modifiers mods);
// Left button up: ends the drag (a drag that moved something is one undo step) or the rubber band.
void pointerUp(EditorState& s);
// Escape during a drag: everything goes back to where it was, nothing is recorded; during a rubber band, the
// selection goes back to what it was before the press.
void cancelDrag(EditorState& s);
bool gestureInProgress(const EditorState& s);  // a point drag or a rubber band: Escape cancels it
// The rubber band's corners in framebuffer pixels (for drawing), when one is being dragged far enough to count.
std::optional<std::pair<glm::dvec2, glm::dvec2>> selectionBox(const EditorState& s);
// Every knot and control point of every visible curve (Ctrl+A); the arrow keys then nudge them all.
void selectAll(EditorState& s);
// Double-click: on a curve inserts a point there (see insertPointAt); on empty canvas appends a point to the
// selected curve. On a point it does nothing more than the click did.
void doubleClick(EditorState& s, glm::dvec2 pixel);

// A bezier-spline joint: curve, and joint index (points[3 joint]).
struct JointRef {
    int curve = -1;
    size_t joint = 0;
    bool operator==(const JointRef&) const = default;
};
// The bezier-spline joint whose point or handle is under the pixel (as a click would pick it), for the right-click
// menu of handle modes; it becomes the selection (the joint's point).
std::optional<JointRef> jointUnder(EditorState& s, glm::dvec2 pixel);

// The grid spacing the renderer draws at this zoom: the minor lines when they are drawn, else the major ones.
double gridSnapStep(const ViewTransform& view);

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Edits (each one undo step; on refusal the document is unchanged and the status says why)
// ---------------------------------------------------------------------------------------------------------

bool nudgeSelection(EditorState& s, glm::dvec2 pixelDelta);   // arrow keys: moves by pixels (y down)
bool deleteSelection(EditorState& s);                         // points; selected handles reset their gradient
bool setPoint(EditorState& s, const PointRef& ref, const Point& value);  // numeric field: position or, for a
                                                                         // handle, the gradient itself
bool setTangentDefault(EditorState& s, int curve, int knot);  // back to the central difference
// A bspline control point's weight (the points table, WeightDrag): a finite number > 0, else refused with a
// message. A curve without weights gains them (all 1) when one is set to anything but 1, and loses them when every
// weight is 1 again (the same curve, non-rational).
bool setWeight(EditorState& s, int curve, int index, double weight);
double weightOf(const Curve& c, size_t index);  // 1 without weights
// The handle mode of bezier-spline joints (joint indices: joint i is points[3i]), applied at once (setJointMode in
// joint_modes.hpp): one undo step. Refused for other kinds and when nothing would change.
bool setJointModes(EditorState& s, int curve, const std::vector<size_t>& joints, JointMode mode);
// The same for the joints of the selected points of bezier-splines (a selected handle stands for its joint): the
// keys Shift+C, Shift+S, Shift+Y, Shift+A.
bool setSelectedJointModes(EditorState& s, JointMode mode);
// Inserts a point at parameter t (see insertPointAt; clicked: where the user clicked, world units). The status
// says whether the shape was kept, and for a hermite curve by how many pixels the split patch moved.
bool insertAt(EditorState& s, int curve, double t, std::optional<Point> clicked = std::nullopt);
bool raiseCurveDegree(EditorState& s, int curve);              // bezier: degree elevation, the same shape
bool appendTo(EditorState& s, int curve, const Point& world);
bool addCurve(EditorState& s, CurveKind kind);                // a small example of the kind, centred in view
bool removeCurve(EditorState& s, int curve);
bool renameCurve(EditorState& s, int curve, const std::string& name);
bool setCurveHidden(EditorState& s, int curve, bool hidden);
// Hermite, bspline (periodic uniform: explicit knots are dropped), natural-cubic (its end tangents too) and
// catmull-rom; refused with the reason when the curve cannot be closed (too few points).
bool setCurveClosed(EditorState& s, int curve, bool closed);
// Switches a curve's kind: keepShape uses the exact conversion (refused when none exists); otherwise the same
// points are read as the other kind (counts adjusted minimally).
bool changeKind(EditorState& s, int curve, CurveKind kind, bool keepShape);
// Replaces a curve by another (a general edit, e.g. from a panel); refused when the new curve is invalid.
bool replaceCurve(EditorState& s, int curve, Curve replacement, const std::string& label);

// ---------------------------------------------------------------------------------------------------------
// [SECTION] History
// ---------------------------------------------------------------------------------------------------------

bool undo(EditorState& s);
bool redo(EditorState& s);

// ---------------------------------------------------------------------------------------------------------
// [SECTION] View
// ---------------------------------------------------------------------------------------------------------

// The box that fitView fits into the canvas: the document's view (effectiveView, what render fits into its
// picture, and which holds every point unless the document chose otherwise), grown when a gradient handle's
// diamond lies outside it, to hold them all with a margin of 5% of its larger side: a handle that the view
// leaves out would otherwise land under a panel (lecture stop 9's last knot).
Box2 viewToFit(const EditorState& s);
// viewToFit(s) fitted into the canvas by render's rule (aspect kept, centred): for a document whose markers are
// all in its view, the canvas shows what render draws in a picture of the canvas's size.
void fitView(EditorState& s);
// The canvas moved or changed size (a window resize, the sidebar dragged, shown or hidden): a view that follows
// the document is fitted again; a zoomed or panned one keeps its scale and the world point at the canvas's
// centre. Sizes below 1x1 become 1x1 (minimised windows).
void setCanvas(EditorState& s, PixelRect canvas);
void zoomAt(EditorState& s, glm::dvec2 pixel, double factor);
void panBy(EditorState& s, glm::dvec2 pixelDelta);
void advanceAnimation(EditorState& s, double seconds);        // mu while playing, wrapping over [0, 1]

// ---------------------------------------------------------------------------------------------------------
// [SECTION] The status bar: the last message, the cursor's world coordinates, the point under it
// ---------------------------------------------------------------------------------------------------------

// Time passes for the message: once older than kStatusStaleSeconds (errors: kStatusErrorStaleSeconds) it is cleared.
void ageStatus(EditorState& s, double seconds);
// A point's name as the user reads it: "P3 of curve "arch"" (control points of the approximating kinds, as the
// labels layer and the points table spell them), "knot 3 of curve "arch"" (the interpolating kinds), "gradient
// of knot 3 of curve "arch"" (a hermite handle); unnamed curves are "curve 2". Empty for a reference that is not
// in the document.
std::string pointName(const Document& doc, const PointRef& ref);
// A world coordinate to the digits a pixel resolves at this scale (pixels per world unit): 0.01 at 50 px per
// unit, whole numbers at 0.5; never "-0", never an exponent for |v| below 1e15.
std::string formatCoordinate(double v, double pixelsPerUnit);
// "x 3.25, y -1.50": the world point under the cursor on the canvas; empty when the cursor is not on it.
std::string cursorWorldText(const EditorState& s);
// The point being dragged, else the one hovered: its name and coordinates ("knot 1 of curve "h": (400, 400)";
// a handle shows its gradient). Empty when there is none.
std::string pointUnderCursorText(const EditorState& s);

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Files
// ---------------------------------------------------------------------------------------------------------

// Loads path; on failure the open document is untouched and the status shows the loader's message.
bool openDocument(EditorState& s, const std::string& path);
// File > New: an empty untitled document (view [0, 16] x [0, 10]) in place of the open one, leaving the tour.
void newDocument(EditorState& s);
// Replaces the open document by an already loaded one (a new history). The labels and weights layers are set by
// labelsShownByDefault, the comb's scale to defaultCombScale of its curves
// in its view.
void adoptDocument(EditorState& s, Document doc, std::string path);
// Point names help while they do not crowd the canvas: on for documents of at most kLabelsByDefaultMaxPoints points
// (every curve's, hidden ones included), off beyond.
inline constexpr size_t kLabelsByDefaultMaxPoints = 50;
bool labelsShownByDefault(const Document& doc);
bool saveDocument(EditorState& s);                             // to s.path; refused when there is none
bool saveDocumentAs(EditorState& s, const std::string& path);  // then s.path = path
// Writes the export as `splinelab export` with the same format and sampling does (writeExportFile: one code path);
// the default sampling is the command line's default (the tolerance from the view).
bool exportTo(EditorState& s, const std::string& path, ExportFormat format, const ExportSampling& sampling = {});

// ---------------------------------------------------------------------------------------------------------
// [SECTION] The lecture tour
// ---------------------------------------------------------------------------------------------------------

// Opens the tour (stops as given; each stop's labels and weights layers on when its show list names them or
// labelsShownByDefault);
// the first stop becomes the open document.
void startTour(EditorState& s, std::vector<TourStop> stops);
// Shows stop i (clamped); the current stop keeps its edits and history for when the user comes back.
bool goToTourStop(EditorState& s, int index);
bool anyTourStopDirty(const EditorState& s);
// Every stop with unsaved edits (the one shown included), in tour order: what closing the tour would lose.
std::vector<int> editedTourStops(const EditorState& s);
// Saves one stop's document (the shown one or a stashed one) to path; it then belongs to that file.
bool saveTourStopAs(EditorState& s, int stop, const std::string& path);
// Saves every edited stop into folder, each under its bundled file name (or the name of the file it was saved
// to); stops on the first failure (the status names it). True when every edited stop was saved.
bool saveEditedTourStopsInto(EditorState& s, const std::string& folder);

}  // namespace splinelab
