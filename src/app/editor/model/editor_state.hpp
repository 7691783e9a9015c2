// The editor's model, without a window: the open document, its file, its history, the selection, the view, and
// the gesture in progress. The rooms beside this one act on it: tools (the gestures), edits (each one undo step),
// files, the tour, the readouts; the window and the panels (ui) translate input into their calls.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "editor/model/curve_length_cache.hpp"
#include "editor/model/gesture.hpp"
#include "editor/model/history.hpp"
#include "editor/model/picking.hpp"
#include "editor/model/point_index.hpp"
#include "io/document.hpp"
#include "render/scene_geometry.hpp"
#include "render/scene_style.hpp"
#include "render/view_transform.hpp"
#include "scene/scene_edits.hpp"

namespace splinelab {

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
    Gesture gesture;                // the gesture in progress on the canvas (tools/gestures.hpp), NoGesture when none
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

// Tells the pick index and the pending render edits that doc changed as e says (after the change was made).
void noteEdit(EditorState& s, const SceneEdit& e);
void notePointsOf(EditorState& s, const PointRef& r);  // points[r.index] of curve r.curve moved
void noteCurve(EditorState& s, int curve);             // the curve changed as a whole
// What a splice applied forwards (or backwards) changed, as the caches see it (the points run, widened to the
// gradients' and weights' runs).
SceneEdit spliceSceneEdit(int curve, const PointSplice& sp, bool forward);
// After a history step was applied (forward: redone): what its changes touched, told to noteEdit.
void noteStep(EditorState& s, const HistoryStep& step, bool forward);

void setStatus(EditorState& s, std::string text, bool error = false);
// Time passes for the message: once older than kStatusStaleSeconds (errors: kStatusErrorStaleSeconds) it is cleared.
void ageStatus(EditorState& s, double seconds);
std::string windowTitle(const EditorState& s);  // "name.json* - splinelab": the unsaved mark is '*'

// "name.json" of a path (the title's name); "untitled" for none.
std::string fileNameOf(const std::string& path);

// The document's parts by index, checked or not.
bool validCurveIndex(const EditorState& s, int curve);
// Why a curve cannot be the result of an edit: it is invalid, or a saved document holding it would not load back (a
// coordinate typed beyond the loader's 1e100, a weight below its 1e-100), which would lose the work at the next open.
std::optional<std::string> savedCurveProblem(const Curve& c);
bool refExists(const Document& doc, const PointRef& ref);  // a point, or a hermite knot's handle, of the document
inline Curve& curveAt(EditorState& s, int curve) { return s.doc.curves[static_cast<size_t>(curve)]; }
// True when a and b draw and pick the same (a rename or a hide changes neither index nor strokes).
bool sameGeometry(const Curve& a, const Curve& b);

bool isSelected(const EditorState& s, const PointRef& ref);
void selectCurve(EditorState& s, int curve);    // -1: none; clears the point selection
void clearSelection(EditorState& s);
void validateSelection(EditorState& s);         // drops references that no longer exist (after undo, delete...)

}  // namespace splinelab
