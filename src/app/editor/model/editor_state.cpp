// The editor's state and tools: selection, dragging, insertion, deletion, kinds, history, view and files.
//
// [SECTION] State and selection
// [SECTION] Moving points
// [SECTION] Pointer tools
// [SECTION] Edits
// [SECTION] History
// [SECTION] View
// [SECTION] Files
// [SECTION] The lecture tour
#include "editor/model/editor_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "curves/curve_drag.hpp"
#include "curves/joint_modes.hpp"
#include "curves/patches.hpp"
#include "editor/edits/curve_edits.hpp"
#include "editor/edits/placement.hpp"
#include "io/atomic_file.hpp"
#include "render/scene_geometry.hpp"

namespace splinelab {

// ---------------------------------------------------------------------------------------------------------
// [SECTION] State and selection
// ---------------------------------------------------------------------------------------------------------

namespace {

std::string fileNameOf(const std::string& path) {
    if (path.empty()) return "untitled";
    return std::filesystem::path(path).filename().string();
}

bool refExists(const Document& doc, const PointRef& r) {
    if (r.curve < 0 || r.curve >= static_cast<int>(doc.curves.size())) return false;
    const Curve& c = doc.curves[static_cast<size_t>(r.curve)];
    if (r.index < 0 || r.index >= static_cast<int>(c.points.size())) return false;
    return !r.handle || c.kind == CurveKind::Hermite;
}

Curve& curveAt(EditorState& s, int i) { return s.doc.curves[static_cast<size_t>(i)]; }

// True when a and b draw and pick the same (a rename or a hide changes neither index nor strokes).
bool sameGeometry(const Curve& a, const Curve& b) {
    return a.kind == b.kind && a.dim == b.dim && a.closed == b.closed && a.points == b.points && a.tangents == b.tangents &&
           a.degree == b.degree && a.knots == b.knots && a.weights == b.weights && a.alpha == b.alpha &&
           a.endTangents == b.endTangents;
}

void notePointsOf(EditorState& s, const PointRef& r) { noteEdit(s, {SceneEdit::Kind::Points, r.curve, r.index, r.index}); }

void noteCurve(EditorState& s, int ci) { noteEdit(s, {SceneEdit::Kind::Curve, ci, 0, -1}); }

// What a splice applied forwards (or backwards) changed, as the caches see it: the points run, widened to the
// gradients' and weights' runs (an edit computed on a copy may reset a gradient beside the points it removes).
SceneEdit spliceSceneEdit(int curve, const PointSplice& sp, bool forward) {
    std::size_t first = sp.points.at, end = sp.points.at + (forward ? sp.points.removed : sp.points.inserted).size();
    auto widen = [&](const auto& run, bool any) {
        if (!any) return;
        const std::size_t from = (forward ? run.removed : run.inserted).size();
        if (from == 0 && (forward ? run.inserted : run.removed).empty()) return;
        first = std::min(first, run.at);
        end = std::max(end, run.at + from);
    };
    widen(sp.tangents, sp.tangentsStoredBefore || sp.tangentsStoredAfter);
    widen(sp.weights, true);
    const std::ptrdiff_t delta = forward ? sp.pointDelta() : -sp.pointDelta();
    const auto removed = static_cast<std::ptrdiff_t>(end - first);
    return {SceneEdit::Kind::Spliced, curve, static_cast<int>(first), static_cast<int>(end) - 1,
            static_cast<int>(removed + delta)};
}

// After a history step was applied (forward: redone): what its changes touched.
void noteStep(EditorState& s, const HistoryStep& step, bool forward) {
    bool structural = false;
    for (const DocumentChange& c : step.changes) {
        if (const auto* e = std::get_if<CurveEdit>(&c)) structural = structural || !e->before || !e->after;
        structural = structural || std::holds_alternative<SpliceEdit>(c);
    }
    if (structural && step.changes.size() > 1) return noteEdit(s, {});  // indices shifted between changes
    for (const DocumentChange& c : step.changes) {
        if (const auto* p = std::get_if<PointEdit>(&c)) {
            notePointsOf(s, p->ref);
            continue;
        }
        if (const auto* sp = std::get_if<SpliceEdit>(&c)) {
            noteEdit(s, spliceSceneEdit(sp->curve, sp->splice, forward));
            continue;
        }
        const auto& e = std::get<CurveEdit>(c);
        if (!e.before) noteEdit(s, {SceneEdit::Kind::Inserted, e.index, 0, -1});
        else if (!e.after) noteEdit(s, {SceneEdit::Kind::Removed, e.index, 0, -1});
        else if (!sameGeometry(*e.before, *e.after)) noteCurve(s, e.index);
    }
}
bool validCurveIndex(const EditorState& s, int i) { return i >= 0 && i < static_cast<int>(s.doc.curves.size()); }

}  // namespace

EditorState makeEditorState(Document doc, std::string path, glm::ivec2 size) {
    return makeEditorState(std::move(doc), std::move(path), PixelRect{{0, 0}, size});
}

EditorState makeEditorState(Document doc, std::string path, PixelRect canvas) {
    EditorState s;
    s.view = s.view.movedTo(canvas);
    adoptDocument(s, std::move(doc), std::move(path));
    s.status = {};
    return s;
}

void noteEdit(EditorState& s, const SceneEdit& e) {
    s.pickIndex.apply(s.doc.curves, e);
    s.readoutLengths.apply(e);
    s.edits.append(e);
}

void setStatus(EditorState& s, std::string text, bool error) { s.status = {std::move(text), error}; }

std::string windowTitle(const EditorState& s) {
    std::string title = s.displayName + (s.dirty() ? "*" : "");
    if (s.tourIndex >= 0 && s.path.empty())
        title = "tour " + std::to_string(s.tourIndex + 1) + "/" + std::to_string(s.tour.size()) + ": " + title;
    return title + " - splinelab";
}

bool isSelected(const EditorState& s, const PointRef& ref) {
    return std::find(s.focus.selection.points.begin(), s.focus.selection.points.end(), ref) != s.focus.selection.points.end();
}

void selectCurve(EditorState& s, int curve) {
    s.focus.selection.curve = validCurveIndex(s, curve) ? curve : -1;
    s.focus.selection.points.clear();
}

void clearSelection(EditorState& s) {
    s.focus.selection.points.clear();
    s.focus.selection.curve = -1;
}

void validateSelection(EditorState& s) {
    auto& sel = s.focus.selection.points;
    sel.erase(std::remove_if(sel.begin(), sel.end(), [&](const PointRef& r) { return !refExists(s.doc, r); }),
              sel.end());
    if (!validCurveIndex(s, s.focus.selection.curve)) s.focus.selection.curve = -1;
    if (s.focus.selection.hovered && !refExists(s.doc, *s.focus.selection.hovered)) s.focus.selection.hovered.reset();
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Moving points
// ---------------------------------------------------------------------------------------------------------

namespace {

// The bezier-spline points of a drag that move by the joint rules (PointDrag::followers), and the chains whose auto
// joints a dragged handle makes smooth (a change of the curve, not of a point: whole).
void addChainFollowers(const EditorState& s, PointDrag& d, std::set<int>& wholeCurves) {
    std::map<int, std::set<size_t>> chains;  // a chain's dragged points
    for (const PointDrag::Moved& m : d.moved)
        if (s.doc.curves[static_cast<size_t>(m.ref.curve)].kind == CurveKind::BezierSpline)
            chains[m.ref.curve].insert(static_cast<size_t>(m.ref.index));
    for (const auto& [ci, dragged] : chains) {
        const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
        const size_t n = c.points.size(), joints = (n - 1) / 3 + 1;
        std::set<size_t> follow;
        auto handlesOf = [&](size_t joint) {
            if (joint > 0) follow.insert(3 * joint - 1);
            if (3 * joint + 1 < n) follow.insert(3 * joint + 1);
        };
        for (size_t index : dragged) {
            if (!isHandleIndex(index)) {
                const size_t joint = index / 3;
                handlesOf(joint);  // carried
                for (size_t k = joint > 0 ? joint - 1 : 0; k <= std::min(joint + 1, joints - 1); ++k)
                    if (jointModeAt(c, k) == JointMode::Auto) handlesOf(k);
                continue;
            }
            const size_t joint = jointOfPoint(index);
            if (dragged.count(3 * joint)) continue;  // it travels with its joint
            if (const auto other = oppositeHandle(c, index)) follow.insert(*other);
            if (jointModeAt(c, joint) == JointMode::Auto) wholeCurves.insert(ci);
        }
        for (size_t f : follow)
            if (!dragged.count(f)) d.followers.push_back({PointRef{ci, static_cast<int>(f), false}, c.points[f], std::nullopt});
    }
}

// The joint rules after the dragged points moved by delta (PointDrag::followers from where they started): a dragged
// joint carries its handles, a dragged handle rules its joint's other one, auto joints beside a dragged joint follow.
void applyChainRules(EditorState& s, const PointDrag& d, const Point& delta) {
    if (d.followers.empty() && std::none_of(d.moved.begin(), d.moved.end(), [&](const PointDrag::Moved& m) {
            return curveAt(s, m.ref.curve).kind == CurveKind::BezierSpline;
        }))
        return;
    for (const PointDrag::Moved& f : d.followers) curveAt(s, f.ref.curve).points[static_cast<size_t>(f.ref.index)] = f.start;
    std::map<int, std::set<size_t>> chains;
    for (const PointDrag::Moved& m : d.moved)
        if (curveAt(s, m.ref.curve).kind == CurveKind::BezierSpline) chains[m.ref.curve].insert(static_cast<size_t>(m.ref.index));
    const Point step = Point(delta.x, delta.y, 0.0);
    for (const auto& [ci, dragged] : chains) {
        Curve& c = curveAt(s, ci);
        const size_t n = c.points.size();
        for (size_t index : dragged) {
            if (isHandleIndex(index)) continue;
            const size_t joint = index / 3;
            if (joint > 0 && !dragged.count(3 * joint - 1)) c.points[3 * joint - 1] += step;
            if (3 * joint + 1 < n && !dragged.count(3 * joint + 1)) c.points[3 * joint + 1] += step;
        }
        for (size_t index : dragged)
            if (isHandleIndex(index) && !dragged.count(3 * jointOfPoint(index))) followHandle(c, index);
        for (size_t index : dragged)
            if (!isHandleIndex(index)) refreshAutoJoints(c, index / 3 > 0 ? index / 3 - 1 : 0, index / 3 + 1);
    }
    for (const PointDrag::Moved& f : d.followers) notePointsOf(s, f.ref);
}

PointDrag beginPointDrag(const EditorState& s, glm::dvec2 pixel, const PointRef& primary,
                         const std::vector<PointRef>& refs) {
    PointDrag d;
    d.startPixel = pixel;
    d.primary = primary;
    std::set<std::pair<int, int>> movingKnots;
    for (const PointRef& r : refs)
        if (!r.handle) movingKnots.insert({r.curve, r.index});
    std::set<int> wholeCurves;
    for (const PointRef& r : refs) {
        if (!refExists(s.doc, r)) continue;
        const Curve& c = s.doc.curves[static_cast<size_t>(r.curve)];
        // A handle whose knot moves too keeps its gradient: it travels with the knot.
        if (r.handle && movingKnots.count({r.curve, r.index})) continue;
        PointDrag::Moved m{r, pointPosition(c, r), std::nullopt};
        if (r.handle) {
            if (static_cast<size_t>(r.index) < c.tangents.size() && c.tangents[static_cast<size_t>(r.index)])
                m.startTangent = *c.tangents[static_cast<size_t>(r.index)];
            else
                wholeCurves.insert(r.curve);
        }
        d.moved.push_back(m);
    }
    addChainFollowers(s, d, wholeCurves);
    for (int ci : wholeCurves) d.curvesBefore.emplace_back(ci, s.doc.curves[static_cast<size_t>(ci)]);
    return d;
}

bool finitePoint(const Point& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// A parabola's dragged knots stop this far (in pixels) from the x of its other knots: y = a2 x^2 + a1 x + a0 is a
// function of x, so two knots on one x have no parabola through them, and closer ones one that shoots off screen.
constexpr double kParabolaGapPx = 4;

// The x move of a parabola's dragged knots, limited so that none reaches within the gap of a knot that stays
// (nor passes it: a knot cannot cross another's x without landing on it). Sets why on a limit.
double parabolaLimitedDx(const EditorState& s, const PointDrag& d, int ci, double dx, std::string& why) {
    const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
    const double gap = kParabolaGapPx / s.view.scale;
    std::vector<bool> moving(c.points.size(), false);
    for (const PointDrag::Moved& m : d.moved)
        if (m.ref.curve == ci) moving[static_cast<size_t>(m.ref.index)] = true;
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    int loFrom = -1, loTo = -1, hiFrom = -1, hiTo = -1;
    for (const PointDrag::Moved& m : d.moved) {
        if (m.ref.curve != ci) continue;
        for (size_t k = 0; k < c.points.size(); ++k) {
            if (moving[k]) continue;
            const double fx = c.points[k].x;
            if (m.start.x > fx && fx + gap - m.start.x > lo) lo = fx + gap - m.start.x, loFrom = m.ref.index, loTo = static_cast<int>(k);
            if (m.start.x < fx && fx - gap - m.start.x < hi) hi = fx - gap - m.start.x, hiFrom = m.ref.index, hiTo = static_cast<int>(k);
        }
    }
    if (lo > hi) lo = hi = std::clamp(0.0, hi, lo);  // it started inside a gap: it keeps its x
    if (dx >= lo && dx <= hi) return dx;
    const bool low = dx < lo;
    const int from = low ? loFrom : hiFrom, to = low ? loTo : hiTo;
    why = "knot " + std::to_string(from) + " stops beside knot " + std::to_string(to) +
          "'s x: a parabola y = a2 x^2 + a1 x + a0 must stay a function of x, so no two knots share an x";
    return low ? lo : hi;
}

// Moves every point of the drag to start + delta (a parabola's knots limited in x, see parabolaLimitedDx). A step
// that would still make a curve invalid (a coordinate overflowing) is not taken: the points stay where the last
// good step put them.
bool applyDragDelta(EditorState& s, PointDrag& d, const Point& requested) {
    std::map<int, double> parabolaDx;
    std::string why;
    for (const PointDrag::Moved& m : d.moved)
        if (!parabolaDx.count(m.ref.curve) && curveAt(s, m.ref.curve).kind == CurveKind::Parabola)
            parabolaDx[m.ref.curve] = parabolaLimitedDx(s, d, m.ref.curve, requested.x, why);
    if (!why.empty()) setStatus(s, why, true);
    struct Undo {
        PointRef ref;
        Point point;
        std::optional<Point> tangent;
        bool tangentsWereEmpty;
    };
    std::vector<Undo> previous;
    previous.reserve(d.moved.size());
    std::set<int> touched;
    bool ok = true;
    for (const PointDrag::Moved& m : d.moved) {
        Curve& c = curveAt(s, m.ref.curve);
        const size_t i = static_cast<size_t>(m.ref.index);
        previous.push_back({m.ref, c.points[i], i < c.tangents.size() ? c.tangents[i] : std::nullopt, c.tangents.empty()});
        const auto limited = parabolaDx.find(m.ref.curve);
        const Point delta = limited == parabolaDx.end() ? requested : Point(limited->second, requested.y, requested.z);
        const Point target = m.start + delta;
        if (!finitePoint(target)) ok = false;
        setPointPosition(c, m.ref, target);
        touched.insert(m.ref.curve);
    }
    for (int ci : touched)
        if (curveAt(s, ci).kind == CurveKind::Parabola && curveProblem(curveAt(s, ci))) ok = false;
    if (!ok) {
        for (auto it = previous.rbegin(); it != previous.rend(); ++it) {
            Curve& c = curveAt(s, it->ref.curve);
            const size_t i = static_cast<size_t>(it->ref.index);
            if (it->ref.handle) {
                if (it->tangentsWereEmpty) c.tangents.clear();
                else c.tangents[i] = it->tangent;
            } else {
                c.points[i] = it->point;
            }
        }
        for (const PointDrag::Moved& m : d.moved) notePointsOf(s, m.ref);
        return false;
    }
    applyChainRules(s, d, requested);
    for (const PointDrag::Moved& m : d.moved) notePointsOf(s, m.ref);
    d.changed = true;
    return true;
}

// The one undo step of a finished drag: point edits, or whole curves where a default gradient became explicit.
// (GCC 12 at -O2 sees the vector's moves of std::optional<Curve> as maybe uninitialised: GCC bug 80635.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
std::vector<DocumentChange> dragChanges(const EditorState& s, const PointDrag& d) {
    std::vector<DocumentChange> changes;
    std::set<int> whole;
    for (const auto& [ci, before] : d.curvesBefore) {
        whole.insert(ci);
        const Curve& now = s.doc.curves[static_cast<size_t>(ci)];
        if (now != before) changes.push_back(CurveEdit{ci, before, now});
    }
    for (const PointDrag::Moved& m : d.moved) {
        if (whole.count(m.ref.curve)) continue;
        const Curve& c = s.doc.curves[static_cast<size_t>(m.ref.curve)];
        const size_t i = static_cast<size_t>(m.ref.index);
        if (m.ref.handle) {
            const Point now = *c.tangents[i];
            if (now != *m.startTangent) changes.push_back(PointEdit{m.ref, *m.startTangent, now});
        } else if (c.points[i] != m.start) {
            changes.push_back(PointEdit{m.ref, m.start, c.points[i]});
        }
    }
    for (const PointDrag::Moved& f : d.followers) {
        if (whole.count(f.ref.curve)) continue;
        const Point now = s.doc.curves[static_cast<size_t>(f.ref.curve)].points[static_cast<size_t>(f.ref.index)];
        if (now != f.start) changes.push_back(PointEdit{f.ref, f.start, now});
    }
    return changes;
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

std::string pointsLabel(const char* verb, size_t n) {
    return std::string(verb) + (n == 1 ? " 1 point" : ' ' + std::to_string(n) + " points");
}

Point snapToGrid(const Point& p, double step) {
    return Point(std::round(p.x / step) * step, std::round(p.y / step) * step, p.z);
}

bool boxIsBigEnough(const BoxSelect& b) {
    const glm::dvec2 d = glm::abs(b.currentPixel - b.startPixel);
    return d.x >= kBoxSelectMinPx || d.y >= kBoxSelectMinPx;
}

// The rubber band's selection: its base, and every knot and control point of a visible curve inside the band
// (when the points are shown). Handles are not taken: they travel with their knots.
void selectInBox(EditorState& s) {
    const BoxSelect& b = *s.box;
    auto& sel = s.focus.selection.points;
    sel = b.base;
    if (!boxIsBigEnough(b) || !s.style.layers.points) return;
    const glm::dvec2 w0 = s.view.pixelToWorld(b.startPixel), w1 = s.view.pixelToWorld(b.currentPixel);
    const glm::dvec2 lo = glm::min(w0, w1), hi = glm::max(w0, w1);
    std::set<std::pair<int, int>> already;
    for (const PointRef& r : b.base)
        if (!r.handle) already.insert({r.curve, r.index});
    for (size_t ci = 0; ci < s.doc.curves.size(); ++ci) {
        const Curve& c = s.doc.curves[ci];
        if (c.hidden) continue;
        for (size_t i = 0; i < c.points.size(); ++i) {
            const Point& p = c.points[i];
            if (p.x < lo.x || p.x > hi.x || p.y < lo.y || p.y > hi.y) continue;
            if (!already.empty() && already.count({static_cast<int>(ci), static_cast<int>(i)})) continue;
            sel.push_back(PointRef{static_cast<int>(ci), static_cast<int>(i), false});
        }
    }
}

// Grabs a curve where it was picked: an approximating kind by the curve itself at the picked t (CurveDrag), an
// interpolating kind by its knot nearest to the press (a drag of that knot alone).
void grabCurve(EditorState& s, glm::dvec2 pixel, const CurveHit& hit) {
    const Curve& c = curveAt(s, hit.curve);
    if (isInterpolating(c.kind)) {
        const glm::dvec2 w = s.view.pixelToWorld(pixel);
        size_t best = 0;
        double bestDistance = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < c.points.size(); ++i) {
            const double dx = c.points[i].x - w.x, dy = c.points[i].y - w.y, d = dx * dx + dy * dy;
            if (d < bestDistance) bestDistance = d, best = i;
        }
        const PointRef knot{hit.curve, static_cast<int>(best), false};
        s.drag = beginPointDrag(s, pixel, knot, {knot});
        return;
    }
    CurveDrag g;
    g.curve = hit.curve;
    g.t = hit.t;
    g.startPixel = pixel;
    g.grabbed = curveEval(c, hit.t);
    g.before = c;
    for (const ControlWeight& w : curveDragWeights(c, hit.t)) {
        g.touched.push_back(w.index);
        if (c.kind == CurveKind::BezierSpline)
            if (const auto other = oppositeHandle(c, w.index)) g.touched.push_back(*other);
    }
    s.curveDrag = std::move(g);
}

// One step of a curve drag: the points back where they were at the press, then the least change that puts the
// grabbed point on target. A step that would leave a point not finite is not taken.
void stepCurveDrag(EditorState& s, CurveDrag& g, const Point& target) {
    Curve& c = curveAt(s, g.curve);
    auto restore = [&] {
        for (size_t i : g.touched) c.points[i] = g.before.points[i];
        if (c.jointModes != g.before.jointModes) c.jointModes = g.before.jointModes;
    };
    restore();
    bool ok = finitePoint(target) && dragCurveTo(c, g.t, target);
    for (size_t i : g.touched) ok = ok && finitePoint(c.points[i]);
    if (!ok) restore();
    for (size_t i : g.touched) notePointsOf(s, PointRef{g.curve, static_cast<int>(i), false});
    if (ok) g.changed = true;
}

// One step of a weight drag: the weight at the press times e^(pixels dragged up / kWeightDragPixelsPerE), within
// [kMinDraggedWeight, kMaxDraggedWeight]. Only that weight changes, so the renderer re-flattens what a move of the
// point would (its p + 1 spans).
void stepWeightDrag(EditorState& s, WeightDrag& g, glm::dvec2 pixel) {
    Curve& c = curveAt(s, g.curve);
    const double w = std::clamp(g.startWeight * std::exp((g.startPixel.y - pixel.y) / kWeightDragPixelsPerE),
                                kMinDraggedWeight, kMaxDraggedWeight);
    if (c.weights.empty()) c.weights.assign(c.points.size(), 1.0);
    const size_t i = static_cast<size_t>(g.index);
    if (c.weights[i] == w) return;
    c.weights[i] = w;
    g.changed = true;
    notePointsOf(s, PointRef{g.curve, g.index, false});
    char text[64];
    std::snprintf(text, sizeof text, "weight of P%d: %.6g", g.index, w);
    setStatus(s, text);
}

}  // namespace

double gridSnapStep(const ViewTransform& view) { return gridSpacing(view).snapStep(); }

std::optional<JointRef> jointUnder(EditorState& s, glm::dvec2 pixel) {
    PickOptions opt = s.pick;
    opt.preferredCurve = s.focus.selection.curve;
    opt.points = s.style.layers.points;
    opt.handles = s.style.layers.tangents;
    const auto ref = s.pickIndex.pick(s.doc.curves, s.view, pixel, opt);
    if (!ref || ref->handle || curveAt(s, ref->curve).kind != CurveKind::BezierSpline) return std::nullopt;
    const JointRef j{ref->curve, jointOfPoint(static_cast<size_t>(ref->index))};
    s.focus.selection.curve = j.curve;
    s.focus.selection.points = {PointRef{j.curve, static_cast<int>(3 * j.joint), false}};
    return j;
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Pointer tools
// ---------------------------------------------------------------------------------------------------------

void pointerDown(EditorState& s, glm::dvec2 pixel, Modifiers mods) {
    if (s.drag || s.curveDrag || s.weightDrag) pointerUp(s);
    s.box.reset();
    PickOptions opt = s.pick;
    opt.preferredCurve = s.focus.selection.curve;
    opt.points = s.style.layers.points;
    opt.handles = s.style.layers.tangents;
    auto& sel = s.focus.selection.points;
    if (const auto ref = s.pickIndex.pick(s.doc.curves, s.view, pixel, opt)) {
        const bool selected = isSelected(s, *ref);
        if (mods.shift) {
            if (selected) sel.erase(std::find(sel.begin(), sel.end(), *ref));
            else sel.push_back(*ref);
        } else if (!selected) {
            sel = {*ref};
        }
        s.focus.selection.curve = ref->curve;
        if (mods.alt && !ref->handle && curveAt(s, ref->curve).kind == CurveKind::BSpline) {
            const Curve& c = curveAt(s, ref->curve);
            sel = {*ref};
            s.weightDrag = WeightDrag{ref->curve, ref->index, pixel, c, weightOf(c, static_cast<size_t>(ref->index)), false};
            return;
        }
        if (mods.alt) setStatus(s, "Alt+drag sets the weight of a bspline's control point; this point's curve has none");
        if (isSelected(s, *ref)) s.drag = beginPointDrag(s, pixel, *ref, s.focus.selection.points);
        return;
    }
    if (const auto hit = s.pickIndex.pickCurve(s.doc.curves, s.view, pixel, s.pick.radiusPx, s.focus.selection.curve)) {
        if (!mods.shift || hit->curve != s.focus.selection.curve) sel.clear();
        s.focus.selection.curve = hit->curve;
        if (!mods.shift) grabCurve(s, pixel, *hit);
        return;
    }
    const Selection before = s.focus.selection;
    if (!mods.shift) sel.clear();
    s.box = BoxSelect{pixel, pixel, sel, before};
}

void pointerMove(EditorState& s, glm::dvec2 pixel, Modifiers mods) {
    s.cursorPixel = pixel;
    if (s.weightDrag) {
        stepWeightDrag(s, *s.weightDrag, pixel);
        return;
    }
    if (s.curveDrag) {
        CurveDrag& g = *s.curveDrag;
        const glm::dvec2 w0 = s.view.pixelToWorld(g.startPixel), w1 = s.view.pixelToWorld(pixel);
        Point target = g.grabbed + Point(w1.x - w0.x, w1.y - w0.y, 0.0);
        if (mods.ctrl) target = snapToGrid(target, gridSnapStep(s.view));
        stepCurveDrag(s, g, target);
        return;
    }
    if (s.box) {
        s.box->currentPixel = pixel;
        selectInBox(s);
        return;
    }
    if (s.drag) {
        const glm::dvec2 w0 = s.view.pixelToWorld(s.drag->startPixel), w1 = s.view.pixelToWorld(pixel);
        Point delta(w1.x - w0.x, w1.y - w0.y, 0.0);
        if (mods.ctrl) {
            const auto primary = std::find_if(s.drag->moved.begin(), s.drag->moved.end(),
                                              [&](const PointDrag::Moved& m) { return m.ref == s.drag->primary; });
            // The primary point may be a handle riding on its knot; then the knot snaps.
            const Point start = primary != s.drag->moved.end()
                                    ? primary->start
                                    : pointPosition(curveAt(s, s.drag->primary.curve),
                                                    PointRef{s.drag->primary.curve, s.drag->primary.index, false});
            const Point snapped = snapToGrid(start + delta, gridSnapStep(s.view));
            delta = Point(snapped.x - start.x, snapped.y - start.y, 0.0);
        }
        applyDragDelta(s, *s.drag, delta);
        return;
    }
    PickOptions opt = s.pick;
    opt.preferredCurve = s.focus.selection.curve;
    opt.points = s.style.layers.points;
    opt.handles = s.style.layers.tangents;
    s.focus.selection.hovered = s.pickIndex.pick(s.doc.curves, s.view, pixel, opt);
}

void pointerUp(EditorState& s) {
    s.box.reset();  // its selection was made as it moved
    if (s.weightDrag) {
        WeightDrag g = std::move(*s.weightDrag);
        s.weightDrag.reset();
        const Curve& now = curveAt(s, g.curve);
        if (!g.changed || now == g.before) return;
        s.history.record("drag a weight", {CurveEdit{g.curve, std::move(g.before), now}});
        return;
    }
    if (s.curveDrag) {
        CurveDrag g = std::move(*s.curveDrag);
        s.curveDrag.reset();
        if (!g.changed) return;
        const Curve& now = curveAt(s, g.curve);
        if (now == g.before) return;
        std::vector<DocumentChange> changes;
        if (now.jointModes != g.before.jointModes) {
            changes.push_back(CurveEdit{g.curve, std::move(g.before), now});
        } else {
            for (size_t i : g.touched)
                if (now.points[i] != g.before.points[i])
                    changes.push_back(PointEdit{PointRef{g.curve, static_cast<int>(i), false}, g.before.points[i], now.points[i]});
        }
        s.history.record("drag the curve", std::move(changes));
        return;
    }
    if (!s.drag) return;
    const PointDrag d = std::move(*s.drag);
    s.drag.reset();
    if (!d.changed) return;
    auto changes = dragChanges(s, d);
    if (changes.empty()) return;
    const size_t n = d.moved.size();
    s.history.record(pointsLabel("move", n), std::move(changes));
}

void cancelDrag(EditorState& s) {
    if (s.box) {
        s.focus.selection = s.box->beforePress;
        s.box.reset();
        validateSelection(s);
    }
    if (s.weightDrag) {
        WeightDrag g = std::move(*s.weightDrag);
        s.weightDrag.reset();
        curveAt(s, g.curve) = std::move(g.before);
        notePointsOf(s, PointRef{g.curve, g.index, false});
    }
    if (s.curveDrag) {
        CurveDrag g = std::move(*s.curveDrag);
        s.curveDrag.reset();
        Curve& c = curveAt(s, g.curve);
        for (size_t i : g.touched) c.points[i] = g.before.points[i];
        c.jointModes = g.before.jointModes;
        for (size_t i : g.touched) notePointsOf(s, PointRef{g.curve, static_cast<int>(i), false});
    }
    if (!s.drag) return;
    PointDrag d = std::move(*s.drag);
    s.drag.reset();
    for (const auto& [ci, before] : d.curvesBefore) curveAt(s, ci) = before;
    std::set<int> whole;
    for (const auto& cb : d.curvesBefore) whole.insert(cb.first);
    for (const PointDrag::Moved& m : d.moved) {
        if (whole.count(m.ref.curve)) continue;
        Curve& c = curveAt(s, m.ref.curve);
        if (m.ref.handle) c.tangents[static_cast<size_t>(m.ref.index)] = m.startTangent;
        else c.points[static_cast<size_t>(m.ref.index)] = m.start;
        notePointsOf(s, m.ref);
    }
    for (const PointDrag::Moved& f : d.followers) {
        if (whole.count(f.ref.curve)) continue;
        curveAt(s, f.ref.curve).points[static_cast<size_t>(f.ref.index)] = f.start;
        notePointsOf(s, f.ref);
    }
    for (int ci : whole) noteCurve(s, ci);
}

bool gestureInProgress(const EditorState& s) {
    return s.drag.has_value() || s.box.has_value() || s.curveDrag.has_value() || s.weightDrag.has_value();
}

std::optional<std::pair<glm::dvec2, glm::dvec2>> selectionBox(const EditorState& s) {
    if (!s.box || !boxIsBigEnough(*s.box)) return std::nullopt;
    return std::pair{glm::min(s.box->startPixel, s.box->currentPixel), glm::max(s.box->startPixel, s.box->currentPixel)};
}

void selectAll(EditorState& s) {
    if (s.drag || s.curveDrag || s.weightDrag) cancelDrag(s);
    auto& sel = s.focus.selection.points;
    sel.clear();
    for (size_t ci = 0; ci < s.doc.curves.size(); ++ci) {
        const Curve& c = s.doc.curves[ci];
        if (c.hidden) continue;
        for (size_t i = 0; i < c.points.size(); ++i) sel.push_back(PointRef{static_cast<int>(ci), static_cast<int>(i), false});
    }
    setStatus(s, sel.empty() ? "nothing to select: every curve is hidden" : pointsLabel("selected", sel.size()));
}

void doubleClick(EditorState& s, glm::dvec2 pixel) {
    s.box.reset();
    if (s.drag || s.curveDrag || s.weightDrag) cancelDrag(s);
    PickOptions opt = s.pick;
    opt.preferredCurve = s.focus.selection.curve;
    opt.points = s.style.layers.points;
    opt.handles = s.style.layers.tangents;
    if (s.pickIndex.pick(s.doc.curves, s.view, pixel, opt)) return;
    if (const auto hit = s.pickIndex.pickCurve(s.doc.curves, s.view, pixel, s.pick.radiusPx, s.focus.selection.curve)) {
        const glm::dvec2 w = s.view.pixelToWorld(pixel);
        insertAt(s, hit->curve, hit->t, Point(w.x, w.y, 0.0));
        return;
    }
    if (!validCurveIndex(s, s.focus.selection.curve)) {
        setStatus(s, "select a curve first: a double-click on empty canvas appends a point to it", true);
        return;
    }
    const glm::dvec2 w = s.view.pixelToWorld(pixel);
    appendTo(s, s.focus.selection.curve, Point(w.x, w.y, 0.0));
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Edits
// ---------------------------------------------------------------------------------------------------------

namespace {

bool recordCurveChange(EditorState& s, int ci, Curve after, std::string label) {
    Curve before = curveAt(s, ci);
    if (before == after) return false;
    curveAt(s, ci) = after;
    if (!sameGeometry(before, after)) noteCurve(s, ci);
    s.history.record(std::move(label), {CurveEdit{ci, std::move(before), std::move(after)}});
    return true;
}

// "0.42 px", "12.3 px", "140 px", "less than 0.01 px": a distance on screen as the status reports it.
std::string pixelsText(double px) {
    if (!(px >= 0.005)) return "less than 0.01 px";
    char buf[32];
    std::snprintf(buf, sizeof buf, px < 10 ? "%.2f px" : px < 100 ? "%.1f px" : "%.0f px", px);
    return buf;
}

std::string curveLabel(const EditorState& s, int ci) {
    const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
    return c.name.empty() ? "curve " + std::to_string(ci) : c.name;
}

}  // namespace

bool nudgeSelection(EditorState& s, glm::dvec2 pixelDelta) {
    if (s.drag || s.focus.selection.points.empty()) return false;
    validateSelection(s);
    PointDrag d = beginPointDrag(s, {0, 0}, s.focus.selection.points.front(), s.focus.selection.points);
    const Point delta(s.view.pixelsToWorld(pixelDelta.x), -s.view.pixelsToWorld(pixelDelta.y), 0.0);
    if (!applyDragDelta(s, d, delta)) {
        setStatus(s, "cannot move there: the curve would be invalid", true);
        return false;
    }
    auto changes = dragChanges(s, d);
    if (changes.empty()) return false;
    s.history.record(pointsLabel("nudge", d.moved.size()), std::move(changes));
    return true;
}

bool deleteSelection(EditorState& s) {
    validateSelection(s);
    if (s.focus.selection.points.empty()) {
        setStatus(s, "nothing selected to delete", true);
        return false;
    }
    std::map<int, std::pair<std::vector<int>, std::vector<int>>> perCurve;  // points, handles
    for (const PointRef& r : s.focus.selection.points)
        (r.handle ? perCurve[r.curve].second : perCurve[r.curve].first).push_back(r.index);
    std::vector<DocumentChange> changes;
    std::string message;
    for (const auto& [ci, which] : perCurve) {
        CurveSpliceResult r = deleteSplice(curveAt(s, ci), which.first, which.second);
        if (!r.splice && !r.curve) {
            setStatus(s, curveLabel(s, ci) + ": " + r.message, true);
            return false;
        }
        message = r.message;
        if (r.splice) changes.push_back(SpliceEdit{ci, std::move(*r.splice)});
        else changes.push_back(CurveEdit{ci, curveAt(s, ci), std::move(*r.curve)});
    }
    for (const DocumentChange& c : changes) {
        applyChange(s.doc, c, true);
        if (const auto* e = std::get_if<SpliceEdit>(&c)) noteEdit(s, spliceSceneEdit(e->curve, e->splice, true));
        else noteCurve(s, std::get<CurveEdit>(c).index);
    }
    s.history.record(perCurve.size() == 1 ? message : "delete points", std::move(changes));
    s.focus.selection.points.clear();
    s.focus.selection.hovered.reset();
    setStatus(s, perCurve.size() == 1 ? message : "points deleted");
    return true;
}

bool setPoint(EditorState& s, const PointRef& ref, const Point& value) {
    if (!refExists(s.doc, ref)) return false;
    Curve c = curveAt(s, ref.curve);
    const size_t i = static_cast<size_t>(ref.index);
    if (ref.handle) {
        if (c.tangents.empty()) c.tangents.assign(c.points.size(), std::nullopt);
        c.tangents[i] = c.dim == 2 ? Point(value.x, value.y, 0.0) : value;
    } else if (c.kind == CurveKind::BezierSpline) {
        moveChainPoint(c, i, value);
    } else {
        c.points[i] = c.dim == 2 ? Point(value.x, value.y, 0.0) : value;
    }
    if (auto problem = curveProblem(c)) {
        setStatus(s, "refused: " + *problem, true);
        return false;
    }
    return recordCurveChange(s, ref.curve, std::move(c), ref.handle ? "edit a gradient" : "edit a point");
}

bool setJointModes(EditorState& s, int curve, const std::vector<size_t>& joints, JointMode mode) {
    if (!validCurveIndex(s, curve)) return false;
    Curve c = curveAt(s, curve);
    if (c.kind != CurveKind::BezierSpline) {
        setStatus(s, "handle modes belong to bezier-spline joints", true);
        return false;
    }
    for (size_t j : joints) setJointMode(c, j, mode);
    const size_t n = joints.size();
    const std::string what = n == 1 ? "joint " + std::to_string(joints.front()) : std::to_string(n) + " joints";
    if (!recordCurveChange(s, curve, std::move(c), "make " + what + " " + std::string(jointModeName(mode)))) {
        setStatus(s, what + ": already " + std::string(jointModeName(mode)));
        return false;
    }
    setStatus(s, what + " " + std::string(jointModeName(mode)));
    return true;
}

bool setSelectedJointModes(EditorState& s, JointMode mode) {
    validateSelection(s);
    std::map<int, std::set<size_t>> perCurve;
    for (const PointRef& r : s.focus.selection.points)
        if (curveAt(s, r.curve).kind == CurveKind::BezierSpline) perCurve[r.curve].insert(jointOfPoint(static_cast<size_t>(r.index)));
    if (perCurve.empty()) {
        setStatus(s, "select a joint or a handle of a bezier-spline to set its handle mode", true);
        return false;
    }
    if (perCurve.size() == 1) {
        const auto& [ci, joints] = *perCurve.begin();
        return setJointModes(s, ci, std::vector<size_t>(joints.begin(), joints.end()), mode);
    }
    std::vector<DocumentChange> changes;
    for (const auto& [ci, joints] : perCurve) {
        Curve c = curveAt(s, ci);
        for (size_t j : joints) setJointMode(c, j, mode);
        if (c == curveAt(s, ci)) continue;
        changes.push_back(CurveEdit{ci, curveAt(s, ci), c});
        curveAt(s, ci) = std::move(c);
        noteCurve(s, ci);
    }
    if (changes.empty()) return false;
    s.history.record("make joints " + std::string(jointModeName(mode)), std::move(changes));
    setStatus(s, "joints " + std::string(jointModeName(mode)));
    return true;
}

double weightOf(const Curve& c, size_t index) { return index < c.weights.size() ? c.weights[index] : 1.0; }

bool setWeight(EditorState& s, int curve, int index, double weight) {
    if (!refExists(s.doc, PointRef{curve, index, false})) return false;
    if (curveAt(s, curve).kind != CurveKind::BSpline) {
        setStatus(s, "refused: only bspline control points have weights", true);
        return false;
    }
    if (!std::isfinite(weight) || !(weight > 0)) {
        setStatus(s, "refused: a weight must be a finite number > 0", true);
        return false;
    }
    Curve c = curveAt(s, curve);
    if (c.weights.empty()) {
        if (weight == 1.0) return false;
        c.weights.assign(c.points.size(), 1.0);
    }
    c.weights[static_cast<size_t>(index)] = weight;
    if (std::all_of(c.weights.begin(), c.weights.end(), [](double w) { return w == 1.0; })) c.weights.clear();
    if (auto problem = curveProblem(c)) {
        setStatus(s, "refused: " + *problem, true);
        return false;
    }
    return recordCurveChange(s, curve, std::move(c), "set a weight");
}

bool setTangentDefault(EditorState& s, int curve, int knot) {
    if (!validCurveIndex(s, curve)) return false;
    const int handles[] = {knot};
    CurveEditResult r = deletePoints(curveAt(s, curve), {}, handles);
    if (!r.curve) return false;
    return recordCurveChange(s, curve, std::move(*r.curve), "reset a gradient");
}

bool insertAt(EditorState& s, int curve, double t, std::optional<Point> clicked) {
    if (!validCurveIndex(s, curve)) return false;
    CurveSpliceResult r = insertSpliceAt(curveAt(s, curve), t, clicked);
    const bool done = r.splice || r.curve;
    if (done && r.shapeChange) r.message = "new knot at the click; the split patch moved by up to " +
                                           pixelsText(*r.shapeChange * s.view.scale) +
                                           " (one gradient per knot cannot keep both halves exactly)";
    setStatus(s, r.message, !done);
    if (!done) return false;
    if (r.splice) {  // only the points around the insertion are kept and told to the caches: O(1) in a long chain
        SpliceEdit e{curve, std::move(*r.splice)};
        applySplice(curveAt(s, curve), e.splice, true);
        noteEdit(s, spliceSceneEdit(curve, e.splice, true));
        s.history.record("insert a point", {std::move(e)});
    } else {
        recordCurveChange(s, curve, std::move(*r.curve), "insert a point");
    }
    s.focus.selection.curve = curve;
    s.focus.selection.points.clear();
    if (r.newIndex >= 0) s.focus.selection.points.push_back(PointRef{curve, r.newIndex, false});
    return true;
}

bool raiseCurveDegree(EditorState& s, int curve) {
    if (!validCurveIndex(s, curve)) return false;
    CurveEditResult r = raiseDegree(curveAt(s, curve));
    setStatus(s, r.message, !r.curve);
    if (!r.curve) return false;
    recordCurveChange(s, curve, std::move(*r.curve), "raise the degree");
    validateSelection(s);
    return true;
}

bool appendTo(EditorState& s, int curve, const Point& world) {
    if (!validCurveIndex(s, curve)) return false;
    CurveEditResult r = appendPoint(curveAt(s, curve), world);
    setStatus(s, r.message, !r.curve);
    if (!r.curve) return false;
    recordCurveChange(s, curve, std::move(*r.curve), "append a point");
    s.focus.selection.curve = curve;
    s.focus.selection.points = {PointRef{curve, r.newIndex, false}};
    return true;
}

bool addCurve(EditorState& s, CurveKind kind) {
    const Box2 vis = s.view.visibleWorld();
    glm::dvec2 c = (vis.min + vis.max) * 0.5;
    double r = std::min(vis.max.x - vis.min.x, vis.max.y - vis.min.y) / 5;
    // In empty space: the examples span [-1, 1] x [-0.8, 1] r, and the curves swing out a little further. At a
    // fifth of the view, else smaller, else (a crowded view) at the centre.
    bool placed = false;
    for (int attempt = 0; attempt < 3 && !placed; ++attempt, r /= 1.6) {
        const double rp = s.view.worldToPixels(r);
        if (const auto at = emptyPlaceInView(s.doc.curves, s.view, glm::dvec2(2.3 * rp, 2.2 * rp))) {
            c = s.view.pixelToWorld(*at + glm::dvec2(0, 0.1 * rp));  // the box is centred on y = 0.1 r
            placed = true;
        }
    }
    if (!placed) r = std::min(vis.max.x - vis.min.x, vis.max.y - vis.min.y) / 5;
    auto at = [&](double x, double y) { return Point(c.x + x * r, c.y + y * r, 0.0); };
    Curve curve;
    curve.kind = kind;
    switch (kind) {
        case CurveKind::Bezier: curve.points = {at(-1, -0.5), at(-0.5, 1), at(0.5, 1), at(1, -0.5)}; break;
        case CurveKind::BezierSpline:
            curve.points = {at(-1, 0), at(-0.8, 0.8), at(-0.3, 0.8), at(0, 0), at(0.3, -0.8), at(0.8, -0.8), at(1, 0)};
            break;
        case CurveKind::Hermite: curve.points = {at(-1, -0.3), at(0, 0.6), at(1, -0.3)}; break;
        case CurveKind::Quadratic:
        case CurveKind::Parabola: curve.points = {at(-1, -0.5), at(0, 0.5), at(1, -0.5)}; break;
        case CurveKind::Polynomial: curve.points = {at(-1, 0), at(-0.33, 0.7), at(0.33, -0.7), at(1, 0)}; break;
        case CurveKind::BSpline:  // degree 3 on the default clamped knots: five control points, two segments
            curve.points = {at(-1, -0.5), at(-0.5, 1), at(0, -0.3), at(0.5, 1), at(1, -0.5)};
            break;
        case CurveKind::NaturalCubic:
        case CurveKind::CatmullRom: curve.points = {at(-1, -0.3), at(-0.33, 0.6), at(0.33, -0.4), at(1, 0.3)}; break;
    }
    curve.name = std::string(kindName(kind)) + " " + std::to_string(s.doc.curves.size());
    if (auto problem = curveProblem(curve)) {  // only when the view is degenerate
        setStatus(s, "cannot add a curve here: " + *problem, true);
        return false;
    }
    const int index = static_cast<int>(s.doc.curves.size());
    s.doc.curves.push_back(curve);
    noteEdit(s, {SceneEdit::Kind::Inserted, index, 0, -1});
    s.history.record("add a " + std::string(kindName(kind)), {CurveEdit{index, std::nullopt, curve}});
    selectCurve(s, index);
    setStatus(s, "added " + curve.name + (placed ? "" : " at the centre: the view has no empty place for it"));
    return true;
}

bool removeCurve(EditorState& s, int curve) {
    if (!validCurveIndex(s, curve)) return false;
    Curve before = curveAt(s, curve);
    s.doc.curves.erase(s.doc.curves.begin() + curve);
    noteEdit(s, {SceneEdit::Kind::Removed, curve, 0, -1});
    s.history.record("delete a curve", {CurveEdit{curve, std::move(before), std::nullopt}});
    clearSelection(s);
    s.focus.selection.hovered.reset();
    return true;
}

bool renameCurve(EditorState& s, int curve, const std::string& name) {
    if (!validCurveIndex(s, curve)) return false;
    Curve c = curveAt(s, curve);
    c.name = name;
    return recordCurveChange(s, curve, std::move(c), "rename a curve");
}

bool setCurveHidden(EditorState& s, int curve, bool hidden) {
    if (!validCurveIndex(s, curve)) return false;
    Curve c = curveAt(s, curve);
    c.hidden = hidden;
    return recordCurveChange(s, curve, std::move(c), hidden ? "hide a curve" : "show a curve");
}

bool setCurveClosed(EditorState& s, int curve, bool closed) {
    if (!validCurveIndex(s, curve)) return false;
    Curve c = curveAt(s, curve);
    if (c.kind != CurveKind::Hermite && c.kind != CurveKind::BSpline && c.kind != CurveKind::NaturalCubic &&
        c.kind != CurveKind::CatmullRom)
        return false;
    if (c.closed == closed) return false;
    c.closed = closed;
    if (closed && c.kind == CurveKind::BSpline) c.knots.clear();  // the periodic uniform knots
    if (closed && c.kind == CurveKind::NaturalCubic) c.endTangents = {};  // a closed curve has no ends
    if (auto problem = curveProblem(c)) {
        setStatus(s, "refused: " + *problem, true);
        return false;
    }
    return recordCurveChange(s, curve, std::move(c), closed ? "close a curve" : "open a curve");
}

bool changeKind(EditorState& s, int curve, CurveKind kind, bool keepShape) {
    if (!validCurveIndex(s, curve)) return false;
    const Curve& c = curveAt(s, curve);
    const std::string from(kindName(c.kind)), to(kindName(kind));
    if (c.kind == kind) return false;
    ShapeConversion shape = keepShape ? convertKeepingShape(c, kind) : ShapeConversion{};
    std::optional<Curve> r = keepShape ? std::move(shape.curve) : std::optional<Curve>(reinterpretKeepPoints(c, kind));
    if (!r) {  // convertKeepingShape says why, in a line for the user
        setStatus(s, shape.reason.empty() ? "no exact conversion from " + from + " to " + to + " for this curve" : shape.reason, true);
        return false;
    }
    if (auto problem = curveProblem(*r)) {
        setStatus(s, "refused: as " + to + ", " + *problem, true);
        return false;
    }
    recordCurveChange(s, curve, std::move(*r), (keepShape ? "convert to " : "reinterpret as ") + to);
    s.focus.selection.points.clear();
    validateSelection(s);
    setStatus(s, keepShape ? from + " converted to " + to + ": the same shape"
                           : "the same points read as " + to + ": see how the curve changes");
    return true;
}

bool replaceCurve(EditorState& s, int curve, Curve replacement, const std::string& label) {
    if (!validCurveIndex(s, curve)) return false;
    if (auto problem = curveProblem(replacement)) {
        setStatus(s, "refused: " + *problem, true);
        return false;
    }
    const bool changed = recordCurveChange(s, curve, std::move(replacement), label);
    validateSelection(s);
    return changed;
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] History
// ---------------------------------------------------------------------------------------------------------

bool undo(EditorState& s) {
    if (s.drag || s.curveDrag || s.weightDrag) cancelDrag(s);
    const HistoryStep* step = s.history.undo(s.doc);
    if (!step) {
        setStatus(s, "nothing to undo");
        return false;
    }
    noteStep(s, *step, false);
    validateSelection(s);
    setStatus(s, "undone: " + step->label);
    return true;
}

bool redo(EditorState& s) {
    if (s.drag || s.curveDrag || s.weightDrag) cancelDrag(s);
    const HistoryStep* step = s.history.redo(s.doc);
    if (!step) {
        setStatus(s, "nothing to redo");
        return false;
    }
    noteStep(s, *step, true);
    validateSelection(s);
    setStatus(s, "redone: " + step->label);
    return true;
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] View
// ---------------------------------------------------------------------------------------------------------

Box2 viewToFit(const EditorState& s) {
    const Box2 view = effectiveView(s.doc);
    glm::dvec2 lo = view.min, hi = view.max;
    bool grown = false;
    auto hold = [&](const Point& p) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
        if (p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y) return;
        lo = glm::min(lo, glm::dvec2(p.x, p.y));
        hi = glm::max(hi, glm::dvec2(p.x, p.y));
        grown = true;
    };
    for (const Curve& c : s.doc.curves) {
        if (c.hidden) continue;
        if (s.style.layers.tangents && c.kind == CurveKind::Hermite && !curveProblem(c))
            for (const Point& h : knotHandles(c)) hold(h);
    }
    if (!grown) return view;
    const double margin = 0.05 * std::max(hi.x - lo.x, hi.y - lo.y);
    return Box2{lo - margin, hi + margin};
}

void fitView(EditorState& s) {
    s.view = ViewTransform::fitInto(viewToFit(s), s.view.canvas());
    s.viewFollowsDocument = true;
}

void setCanvas(EditorState& s, PixelRect canvas) {
    canvas.size = glm::max(canvas.size, glm::ivec2(1));
    if (canvas == s.view.canvas()) return;
    s.view = s.view.movedTo(canvas);
    if (s.viewFollowsDocument) fitView(s);
}

void zoomAt(EditorState& s, glm::dvec2 pixel, double factor) {
    if (!(factor > 0) || !std::isfinite(factor)) return;
    const ViewTransform v = s.view.zoomedAbout(pixel, factor);
    if (!(v.scale > 1e-200 && v.scale < 1e200) || !std::isfinite(v.center.x) || !std::isfinite(v.center.y)) return;
    s.view = v;
    s.viewFollowsDocument = false;
}

void panBy(EditorState& s, glm::dvec2 pixelDelta) {
    const ViewTransform v = s.view.panned(pixelDelta);
    if (!std::isfinite(v.center.x) || !std::isfinite(v.center.y)) return;
    s.view = v;
    s.viewFollowsDocument = false;
}

void ageStatus(EditorState& s, double seconds) {
    if (s.status.text.empty() || !(seconds > 0)) return;
    s.status.age += seconds;
    if (s.status.age > (s.status.error ? kStatusErrorStaleSeconds : kStatusStaleSeconds)) s.status = {};
}

std::string pointName(const Document& doc, const PointRef& ref) {
    if (ref.curve < 0 || ref.curve >= static_cast<int>(doc.curves.size())) return "";
    const Curve& c = doc.curves[static_cast<size_t>(ref.curve)];
    if (ref.index < 0 || ref.index >= static_cast<int>(c.points.size())) return "";
    const std::string curve = c.name.empty() ? "curve " + std::to_string(ref.curve) : "curve \"" + c.name + "\"";
    const std::string k = std::to_string(ref.index);
    if (ref.handle) return "gradient of knot " + k + " of " + curve;
    return (isInterpolating(c.kind) ? "knot " : "P") + k + " of " + curve;
}

std::string formatCoordinate(double v, double pixelsPerUnit) {
    if (!std::isfinite(v)) return v != v ? "nan" : (v > 0 ? "inf" : "-inf");
    const double perPixel = pixelsPerUnit > 0 && std::isfinite(pixelsPerUnit) ? 1 / pixelsPerUnit : 1;
    const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(perPixel) - 1e-9)), 0, 12);
    char buf[64];
    std::snprintf(buf, sizeof buf, std::abs(v) < 1e15 ? "%.*f" : "%.*g", std::abs(v) < 1e15 ? decimals : 6, v);
    std::string out = buf;
    if (out.find_first_not_of("-0.") == std::string::npos) return "0";  // no "-0", no "-0.00"
    return out;
}

std::string cursorWorldText(const EditorState& s) {
    if (!s.cursorPixel || !s.view.canvas().contains(*s.cursorPixel)) return "";
    const glm::dvec2 w = s.view.pixelToWorld(*s.cursorPixel);
    return "x " + formatCoordinate(w.x, s.view.scale) + ", y " + formatCoordinate(w.y, s.view.scale);
}

std::string pointUnderCursorText(const EditorState& s) {
    const std::optional<PointRef> ref = s.drag ? std::optional<PointRef>(s.drag->primary) : s.focus.selection.hovered;
    if (!ref) return "";
    const std::string name = pointName(s.doc, *ref);
    if (name.empty()) return "";
    const Curve& c = s.doc.curves[static_cast<size_t>(ref->curve)];
    Point p = c.points[static_cast<size_t>(ref->index)];
    if (ref->handle) {
        if (curveProblem(c)) return name;
        const size_t k = static_cast<size_t>(ref->index);  // the gradient itself, as the points table shows it (O(1))
        p = 3.0 * (knotHandle(c, k) - c.points[k]);
    }
    std::string out = name + ": (" + formatCoordinate(p.x, s.view.scale) + ", " + formatCoordinate(p.y, s.view.scale);
    if (c.dim == 3) out += ", " + formatCoordinate(p.z, s.view.scale);
    return out + ")";
}

void advanceAnimation(EditorState& s, double seconds) {
    if (!s.playing || !(seconds > 0)) return;
    s.focus.mu = std::fmod(s.focus.mu + seconds * s.playSpeed, 1.0);
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Files
// ---------------------------------------------------------------------------------------------------------

void adoptDocument(EditorState& s, Document doc, std::string path) {
    s.drag.reset();
    s.curveDrag.reset();
    s.weightDrag.reset();
    s.box.reset();
    s.doc = std::move(doc);
    noteEdit(s, {});
    s.path = std::move(path);
    s.displayName = fileNameOf(s.path);
    s.history.clear();
    s.savedId = s.history.currentId();
    clearSelection(s);
    s.focus.selection.hovered.reset();
    s.style.layers.labels = labelsShownByDefault(s.doc);
    s.style.layers.weights = s.style.layers.labels;  // the weights beside the names, by the same rule
    s.style.combScale = defaultCombScale(s.doc.curves, effectiveView(s.doc));
    fitView(s);
}

bool labelsShownByDefault(const Document& doc) {
    size_t points = 0;
    for (const Curve& c : doc.curves) points += c.points.size();
    return points <= kLabelsByDefaultMaxPoints;
}

bool openDocument(EditorState& s, const std::string& path) {
    LoadResult r = loadDocument(path);
    if (!r.document) {
        setStatus(s, r.error.empty() ? "cannot open " + path : r.error, true);
        return false;
    }
    // An opened file leaves the tour (the tour's stops stay as they were for a later start).
    s.tour.clear();
    s.tourIndex = -1;
    adoptDocument(s, std::move(*r.document), path);
    setStatus(s, "opened " + path);
    return true;
}

void newDocument(EditorState& s) {
    s.tour.clear();
    s.tourIndex = -1;
    Document doc;
    doc.view = Box2{{0, 0}, {16, 10}};
    adoptDocument(s, std::move(doc), "");
    setStatus(s, "a new document: add a curve from the Curve menu");
}

bool saveDocument(EditorState& s) {
    if (s.path.empty()) {
        setStatus(s, "this document has no file yet: use Save as (Ctrl+Shift+S)", true);
        return false;
    }
    return saveDocumentAs(s, s.path);
}

bool saveDocumentAs(EditorState& s, const std::string& path) {
    if (path.empty()) {
        setStatus(s, "give a file name to save to", true);
        return false;
    }
    const SaveResult r = saveDocumentAtomic(s.doc, path);
    if (!r.ok) {
        setStatus(s, r.error.empty() ? "cannot save " + path : r.error, true);
        return false;
    }
    s.path = path;
    s.displayName = fileNameOf(path);
    s.savedId = s.history.currentId();
    setStatus(s, "saved " + path);
    return true;
}

bool exportTo(EditorState& s, const std::string& path, ExportFormat format, const ExportSampling& sampling) {
    if (path.empty()) {
        setStatus(s, "give a file name to export to", true);
        return false;
    }
    const WriteResult w = writeExportFile(path, s.doc, format, sampling);
    if (!w.ok) {
        setStatus(s, w.error.empty() ? "cannot write " + path : w.error, true);
        return false;
    }
    setStatus(s, "exported " + path);
    return true;
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] The lecture tour
// ---------------------------------------------------------------------------------------------------------

namespace {

void stashTourStop(EditorState& s) {
    if (s.tourIndex < 0 || s.tourIndex >= static_cast<int>(s.tour.size())) return;
    TourStop& t = s.tour[static_cast<size_t>(s.tourIndex)];
    if (s.drag || s.curveDrag || s.weightDrag) cancelDrag(s);
    t.document = std::move(s.doc);
    t.history = std::move(s.history);
    t.savedId = s.savedId;
    t.path = s.path;
    t.layers = s.style.layers;
    t.mu = s.focus.mu;
}

}  // namespace

void startTour(EditorState& s, std::vector<TourStop> stops) {
    s.tour = std::move(stops);
    s.tourIndex = -1;
    if (s.tour.empty()) return;
    for (TourStop& t : s.tour) {
        t.layers.labels = t.layers.labels || labelsShownByDefault(t.document);
        t.layers.weights = t.layers.weights || labelsShownByDefault(t.document);
    }
    goToTourStop(s, 0);
}

bool goToTourStop(EditorState& s, int index) {
    if (s.tour.empty()) return false;
    index = std::clamp(index, 0, static_cast<int>(s.tour.size()) - 1);
    if (index == s.tourIndex) return false;
    stashTourStop(s);
    TourStop& t = s.tour[static_cast<size_t>(index)];
    s.tourIndex = index;
    s.drag.reset();
    s.curveDrag.reset();
    s.weightDrag.reset();
    s.box.reset();
    s.doc = std::move(t.document);
    t.document = {};
    noteEdit(s, {});
    s.history = std::move(t.history);
    t.history = History(s.history.limits());
    s.savedId = t.savedId;
    s.path = t.path;
    s.displayName = t.path.empty() ? t.sourceName : fileNameOf(t.path);
    s.style.layers = t.layers;
    s.focus.mu = t.mu;
    s.style.combScale = defaultCombScale(s.doc.curves, effectiveView(s.doc));
    clearSelection(s);
    if (t.select && refExists(s.doc, *t.select)) {  // the stop's point, while the user's edits keep it
        s.focus.selection.curve = t.select->curve;
        s.focus.selection.points = {*t.select};
    }
    s.focus.selection.hovered.reset();
    fitView(s);
    setStatus(s, t.title);
    return true;
}

std::vector<int> editedTourStops(const EditorState& s) {
    std::vector<int> out;
    for (size_t i = 0; i < s.tour.size(); ++i) {
        const bool shown = static_cast<int>(i) == s.tourIndex;
        if (shown ? s.dirty() : s.tour[i].history.currentId() != s.tour[i].savedId) out.push_back(static_cast<int>(i));
    }
    return out;
}

bool saveTourStopAs(EditorState& s, int stop, const std::string& path) {
    if (stop < 0 || stop >= static_cast<int>(s.tour.size())) return false;
    if (stop == s.tourIndex) return saveDocumentAs(s, path);
    if (path.empty()) {
        setStatus(s, "give a file name to save to", true);
        return false;
    }
    TourStop& t = s.tour[static_cast<size_t>(stop)];
    const SaveResult r = saveDocumentAtomic(t.document, path);
    if (!r.ok) {
        setStatus(s, r.error.empty() ? "cannot save " + path : r.error, true);
        return false;
    }
    t.path = path;
    t.savedId = t.history.currentId();
    setStatus(s, "saved stop " + std::to_string(stop + 1) + " as " + path);
    return true;
}

bool saveEditedTourStopsInto(EditorState& s, const std::string& folder) {
    if (folder.empty()) {
        setStatus(s, "give a folder to save the stops into", true);
        return false;
    }
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    const std::vector<int> edited = editedTourStops(s);
    for (int i : edited) {
        const TourStop& t = s.tour[static_cast<size_t>(i)];
        const std::string name = fileNameOf(t.path.empty() ? t.sourceName : t.path);
        if (!saveTourStopAs(s, i, (std::filesystem::path(folder) / name).string())) return false;
    }
    setStatus(s, "saved " + std::to_string(edited.size()) + (edited.size() == 1 ? " stop into " : " stops into ") + folder);
    return true;
}

bool anyTourStopDirty(const EditorState& s) {
    for (size_t i = 0; i < s.tour.size(); ++i)
        if (static_cast<int>(i) != s.tourIndex && s.tour[i].history.currentId() != s.tour[i].savedId) return true;
    return s.dirty();
}

}  // namespace splinelab
