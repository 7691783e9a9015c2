// The point drag: the selection dragged from where it started, a parabola's knots kept apart in x, a
// bezier-spline's joints carrying their handles and its handles following their joints' modes; one undo step.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "curves/joint_modes.hpp"
#include "editor/model/curve_edits.hpp"
#include "editor/model/view.hpp"
#include "editor/tools/gesture_steps.hpp"

namespace splinelab {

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


}  // namespace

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

void stepPointDrag(EditorState& s, PointDrag& d, glm::dvec2 pixel, Modifiers mods) {
    const glm::dvec2 w0 = s.view.pixelToWorld(d.startPixel), w1 = s.view.pixelToWorld(pixel);
    Point delta(w1.x - w0.x, w1.y - w0.y, 0.0);
    if (mods.ctrl) {
        const auto primary = std::find_if(d.moved.begin(), d.moved.end(),
                                          [&](const PointDrag::Moved& m) { return m.ref == d.primary; });
        // The primary point may be a handle riding on its knot; then the knot snaps.
        const Point start = primary != d.moved.end()
                                ? primary->start
                                : pointPosition(curveAt(s, d.primary.curve), PointRef{d.primary.curve, d.primary.index, false});
        const Point snapped = snapToGrid(start + delta, gridSnapStep(s.view));
        delta = Point(snapped.x - start.x, snapped.y - start.y, 0.0);
    }
    applyDragDelta(s, d, delta);
}

void commitPointDrag(EditorState& s, const PointDrag& d) {
    if (!d.changed) return;
    auto changes = dragChanges(s, d);
    if (changes.empty()) return;
    s.history.record(pointsLabel("move", d.moved.size()), std::move(changes));
}

void cancelPointDrag(EditorState& s, const PointDrag& d) {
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

}  // namespace splinelab
