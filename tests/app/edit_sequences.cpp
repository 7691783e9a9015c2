// Random edit sequences through the editor's entry points, and the properties checked after each (edit_sequences.hpp).
#include "edit_sequences.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "curves/joint_modes.hpp"
#include "editor/tour/bundled.hpp"
#include "editor/model/curve_edits.hpp"
#include "editor/model/curve_length_cache.hpp"
#include "editor/edits/curve_params.hpp"
#include "editor/model/editor_state.hpp"
#include "editor/model/view.hpp"
#include "editor/edits/edits.hpp"
#include "editor/files/document_files.hpp"
#include "editor/tools/gestures.hpp"
#include "editor/readouts/measure_worker.hpp"
#include "editor/readouts/mu_readout.hpp"
#include "editor/model/picking.hpp"
#include "editor/model/point_index.hpp"
#include "io/document.hpp"
#include "render/scene_geometry.hpp"
#include "render/stroke_cache.hpp"

namespace splinelab::test {

// ---------------------------------------------------------------------------------------------------------
// The choices from bytes
// ---------------------------------------------------------------------------------------------------------

std::uint64_t ByteChoices::take(int count) {
    std::uint64_t v = 0;
    for (int i = 0; i < count; ++i) v = (v << 8) | (pos_ < bytes_.size() ? bytes_[pos_++] : 0u);
    return v;
}

std::uint64_t ByteChoices::below(std::uint64_t n) {
    if (n <= 1) return 0;
    int count = 1;
    while (count < 8 && (n - 1) >> (8 * count)) ++count;
    return take(count) % n;
}

double ByteChoices::real(double a, double b) { return a + (b - a) * static_cast<double>(take(2)) / 65535.0; }

namespace {

// ---------------------------------------------------------------------------------------------------------
// Random documents of every kind
// ---------------------------------------------------------------------------------------------------------

constexpr int kCanvasW = 800, kCanvasH = 600;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN(), kInf = std::numeric_limits<double>::infinity();

// Names a user can type (the sidebar's Name field gives UTF-8): quotes, backslashes, controls, other scripts.
std::string randomName(EditChoices& in) {
    static const char* const kNames[] = {"", "", "arch", "2", "P3", "quote \" and \\ back", "tab\there", "line\nbreak",
                                         "\x01\x1f", "\xc3\xa9t\xc3\xa9 \xe6\x9b\xb2\xe7\xb7\x9a \xf0\x9f\x99\x82", "  "};
    std::string name = kNames[in.below(std::size(kNames))];
    if (in.chance(10)) name += std::string(static_cast<std::size_t>(in.integer(1, 200)), 'x');
    return name;
}

Point randomPoint(EditChoices& in, int dim) {
    return Point(in.real(40, 760), in.real(40, 560), dim == 3 ? in.real(-200, 200) : 0.0);
}

JointMode randomMode(EditChoices& in) { return static_cast<JointMode>(in.below(4)); }
CurveKind randomKind(EditChoices& in) { return kAllKinds[in.below(std::size(kAllKinds))]; }

// A non-decreasing knot vector of n + p + 1 values whose interior values repeat at most p times.
std::vector<double> randomKnots(EditChoices& in, int n, int p) {
    std::vector<double> k;
    const bool clamped = in.chance(60);
    const int interior = n - p - 1;
    double u = in.chance(50) ? 0.0 : in.real(-5, 5);
    const double start = u;
    for (int i = 0; i <= p; ++i) k.push_back(clamped ? start : (u += in.real(0, 1)));
    int run = 0;
    for (int i = 0; i < interior; ++i) {
        if (!(run > 0 && run < p && in.chance(30))) {
            u += in.real(0.05, 2);
            run = 0;
        }
        ++run;
        k.push_back(u);
    }
    u += in.real(0.05, 2);
    for (int i = 0; i <= p; ++i) k.push_back(clamped ? u : (u += in.real(0, 1)));
    return k;
}

std::optional<Curve> randomCurve(EditChoices& in, CurveKind kind) {
    Curve c;
    c.kind = kind;
    c.name = randomName(in);
    c.dim = in.chance(8) ? 3 : 2;
    int n = 0;
    switch (kind) {
        case CurveKind::Bezier: n = in.integer(2, in.chance(10) ? 12 : 6); break;
        case CurveKind::BezierSpline: n = 3 * in.integer(1, 4) + 1; break;
        case CurveKind::Quadratic:
        case CurveKind::Parabola: n = 3; break;
        case CurveKind::Hermite:
        case CurveKind::Polynomial:
        case CurveKind::NaturalCubic:
        case CurveKind::CatmullRom: n = in.integer(2, 8); break;
        case CurveKind::BSpline: n = in.integer(2, 9); break;
    }
    for (int i = 0; i < n; ++i) c.points.push_back(randomPoint(in, c.dim));
    if (kind == CurveKind::Parabola)  // a function of x: the knots' x apart
        for (int i = 0; i < n; ++i) c.points[static_cast<size_t>(i)].x = 100 + 250 * i + in.real(-60, 60);
    if (kind == CurveKind::BezierSpline && in.chance(50))
        for (int j = 0; j <= (n - 1) / 3; ++j) c.jointModes.push_back(randomMode(in));
    if (std::all_of(c.jointModes.begin(), c.jointModes.end(), [](JointMode m) { return m == JointMode::Corner; }))
        c.jointModes.clear();  // all corners is no modes (the document's rule)
    if (kind == CurveKind::Hermite && in.chance(50))
        for (int i = 0; i < n; ++i)
            c.tangents.push_back(in.chance(50) ? std::optional<Point>(Point(in.real(-400, 400), in.real(-400, 400),
                                                                            c.dim == 3 ? in.real(-100, 100) : 0.0))
                                               : std::nullopt);
    if (std::none_of(c.tangents.begin(), c.tangents.end(), [](const auto& t) { return t.has_value(); })) c.tangents.clear();
    if (kind == CurveKind::BSpline) {
        c.degree = in.integer(1, std::min(n - 1, 5));
        if (in.chance(30))
            for (int i = 0; i < n; ++i) c.weights.push_back(in.chance(30) ? 1.0 : in.real(0.2, 5));
        if (in.chance(25)) c.closed = true;
        else if (in.chance(40)) c.knots = randomKnots(in, n, c.degree);
    }
    if (kind == CurveKind::NaturalCubic) {
        if (in.chance(25)) c.closed = true;
        else
            for (auto& e : c.endTangents)
                if (in.chance(30)) e = Point(in.real(-500, 500), in.real(-500, 500), 0.0);
    }
    if (kind == CurveKind::CatmullRom) {
        static const double kAlphas[] = {0, 0.5, 1};
        c.alpha = in.chance(75) ? kAlphas[in.below(3)] : in.real(0, 1);
    }
    if ((kind == CurveKind::Hermite || kind == CurveKind::CatmullRom) && in.chance(25)) c.closed = true;
    c.hidden = in.chance(5);
    if (curveProblem(c)) c.closed = false;
    if (curveProblem(c)) c.knots.clear();
    if (curveProblem(c)) return std::nullopt;
    return c;
}

Document randomDocument(EditChoices& in, int maxCurves) {
    if (in.chance(15)) {  // a bundled figure of a reasonable size
        const std::vector<std::string_view> names = bundledFileNames();
        const std::string_view name = names[in.below(names.size())];
        if (name != "tour.json")
            if (const auto text = bundledFile(name)) {
                LoadResult r = parseDocument(*text, name);
                size_t points = 0;
                if (r.document)
                    for (const Curve& c : r.document->curves) points += c.points.size();
                if (r.document && points <= 300) return std::move(*r.document);
            }
    }
    Document doc;
    if (in.chance(80)) doc.view = Box2{{0, 0}, {kCanvasW, kCanvasH}};
    const int curves = in.integer(1, maxCurves);
    for (int i = 0; i < curves; ++i)
        if (auto c = randomCurve(in, randomKind(in))) doc.curves.push_back(std::move(*c));
    return doc;
}

// ---------------------------------------------------------------------------------------------------------
// The sequence
// ---------------------------------------------------------------------------------------------------------

struct Failed {
    std::string what;
};

std::string str(const Point& p) {
    std::ostringstream o;
    o.precision(17);
    o << "(" << p.x << ", " << p.y << ", " << p.z << ")";
    return o.str();
}
std::string str(glm::dvec2 p) {
    std::ostringstream o;
    o.precision(17);
    o << "(" << p.x << ", " << p.y << ")";
    return o.str();
}
std::string str(double v) {
    std::ostringstream o;
    o.precision(17);
    o << v;
    return o.str();
}

class Sequence {
public:
    Sequence(EditChoices& in, const SequenceOptions& o) : in_(in), options_(o) {}
    SequenceResult run();

private:
    // Choosing what to act on
    int curveIndex() const { return s_.doc.curves.empty() ? -1 : static_cast<int>(in_.below(s_.doc.curves.size())); }
    int curveOfKind(CurveKind k) const;
    std::optional<PointRef> someRef(int ci, bool handles) const;
    glm::dvec2 pixelOf(const Point& w) const { return s_.view.worldToPixel(w); }
    glm::dvec2 pixelOnCurve(int ci) const;
    glm::dvec2 anyPixel() const {
        const PixelRect r = s_.view.canvas();
        return {in_.real(r.origin.x, r.origin.x + r.size.x), in_.real(r.origin.y, r.origin.y + r.size.y)};
    }
    glm::dvec2 jitter(glm::dvec2 p, double r) const { return p + glm::dvec2(in_.real(-r, r), in_.real(-r, r)); }
    double typedNumber(double lo, double hi) const;
    Modifiers mods(bool alt) const { return {in_.chance(15), in_.chance(15), alt}; }

    // The edits: each appends what it did to the log and returns whether the editor took it
    bool gesture(glm::dvec2 at, Modifiers m, bool vertical);
    bool step(std::uint64_t which);
    bool click(glm::dvec2 at, bool shift);

    // The properties
    void checkState(const char* when);
    void checkRoundTrip();
    void checkHistoryId();
    void checkCaches();
    void checkStrokes();
    void checkNearStrokes(const CurveStrokes& cs, const std::vector<StrokeSegment>& fresh, const std::string& where);
    void checkPicks();
    void checkReadoutLengths(int ci);
    void checkMeasureMarks(int ci);
    void fail(const std::string& what) const { throw Failed{what}; }

    EditChoices& in_;
    SequenceOptions options_;
    EditorState s_;
    StrokeCache strokes_;
    MeasureWorker worker_;
    std::map<std::uint64_t, std::string> bytesOf_;  // a history id's document, once seen
    std::vector<std::string> log_;
};

int Sequence::curveOfKind(CurveKind k) const {
    std::vector<int> of;
    for (size_t i = 0; i < s_.doc.curves.size(); ++i)
        if (s_.doc.curves[i].kind == k) of.push_back(static_cast<int>(i));
    if (of.empty() || in_.chance(10)) return curveIndex();  // sometimes the wrong kind: refused
    return of[in_.below(of.size())];
}

std::optional<PointRef> Sequence::someRef(int ci, bool handles) const {
    if (ci < 0) return std::nullopt;
    const Curve& c = s_.doc.curves[static_cast<size_t>(ci)];
    if (c.points.empty()) return std::nullopt;
    PointRef r{ci, static_cast<int>(in_.below(c.points.size())), false};
    r.handle = handles && c.kind == CurveKind::Hermite && in_.chance(35);
    return r;
}

glm::dvec2 Sequence::pixelOnCurve(int ci) const {
    if (ci < 0) return anyPixel();
    const Curve& c = s_.doc.curves[static_cast<size_t>(ci)];
    const Domain d = curveDomain(c);
    return pixelOf(curveEval(c, in_.real(d.t0, d.t1)));
}

double Sequence::typedNumber(double lo, double hi) const {
    // Beyond the document's range (1e100, refused) and at its edges; no huge accepted values, whose flattening would
    // take the test's time (a patch across 1e15 pixels is cut into kMaxFlattenVertices pieces).
    static const double kOdd[] = {0, -0.0, 1, -1, 1e-300, 1e300, -1e300, 1e101, 1e7, kNaN, kInf, -kInf, 5e-324};
    return in_.chance(85) ? in_.real(lo, hi) : kOdd[in_.below(std::size(kOdd))];
}

// A press at `at`, a few moves (vertical only for a weight drag), then the release, or Escape and the release.
bool Sequence::gesture(glm::dvec2 at, Modifiers m, bool vertical) {
    const std::uint64_t before = s_.history.currentId();
    pointerDown(s_, at, m);
    std::string what = "press " + str(at) + (m.shift ? " shift" : "") + (m.ctrl ? " ctrl" : "") + (m.alt ? " alt" : "");
    const int moves = in_.integer(1, 4);
    glm::dvec2 p = at;
    for (int i = 0; i < moves; ++i) {
        p += glm::dvec2(vertical ? 0 : in_.real(-90, 90), in_.real(-90, 90));
        const Modifiers mm{m.shift, in_.chance(20), m.alt};
        pointerMove(s_, p, mm);
        what += ", move " + str(p) + (mm.ctrl ? " ctrl" : "");
        if (in_.chance(25)) {
            log_.push_back(what + " (caches checked mid-gesture)");
            checkCaches();
            log_.pop_back();
        }
    }
    if (in_.chance(12)) {
        cancelDrag(s_);
        what += ", escape";
    }
    pointerUp(s_);
    log_.push_back(what + ", release");
    return s_.history.currentId() != before;
}

bool Sequence::click(glm::dvec2 at, bool shift) {
    pointerDown(s_, at, {shift, false, false});
    pointerUp(s_);
    return false;
}

bool Sequence::step(std::uint64_t which) {
    const int ci = curveIndex();
    const std::string c = "curve " + std::to_string(ci);
    switch (which) {
        case 0:
        case 1: {  // drag a point (the selection moves with it; a bezier-spline's joints carry their handles)
            const auto r = someRef(ci, s_.style.layers.tangents);
            if (!r) return false;
            log_.push_back("drag " + c + " point " + std::to_string(r->index) + (r->handle ? " handle" : ""));
            return gesture(jitter(pixelOf(pointPosition(s_.doc.curves[static_cast<size_t>(ci)], *r)), 2), mods(false), false);
        }
        case 2: log_.push_back("drag " + c + " by the curve"); return gesture(jitter(pixelOnCurve(ci), 1), mods(false), false);
        case 3: {  // Alt+drag a bspline control point: its weight
            const int b = curveOfKind(CurveKind::BSpline);
            const auto r = someRef(b, false);
            if (!r) return false;
            log_.push_back("weight drag curve " + std::to_string(b) + " point " + std::to_string(r->index));
            return gesture(pixelOf(s_.doc.curves[static_cast<size_t>(b)].points[static_cast<size_t>(r->index)]),
                           {false, false, true}, true);
        }
        case 4: log_.push_back("box or press on the canvas"); return gesture(anyPixel(), mods(false), false);
        case 5: {  // click a few points (Shift adds), or Ctrl+A
            if (in_.chance(30)) {
                selectAll(s_);
                log_.push_back("select all");
                return false;
            }
            const int k = in_.integer(1, 4);
            std::string what = "click";
            for (int i = 0; i < k; ++i) {
                const int cj = curveIndex();
                if (const auto r = someRef(cj, true)) {
                    const glm::dvec2 p = pixelOf(pointPosition(s_.doc.curves[static_cast<size_t>(cj)], *r));
                    click(p, i > 0);
                    what += " " + str(p);
                }
            }
            log_.push_back(what);
            return false;
        }
        case 6: {
            const glm::dvec2 d(in_.integer(-1, 1) * (in_.chance(30) ? 10 : 1), in_.integer(-1, 1) * (in_.chance(30) ? 10 : 1));
            log_.push_back("nudge " + str(d));
            return nudgeSelection(s_, d);
        }
        case 7: log_.push_back("delete the selection"); return deleteSelection(s_);
        case 8:
        case 9: {  // a double-click on a curve (insert) or on empty canvas (append to the selected curve)
            const glm::dvec2 p = which == 9 ? anyPixel() : jitter(pixelOnCurve(ci), 1);
            const std::uint64_t before = s_.history.currentId();
            pointerDown(s_, p, {});
            pointerUp(s_);
            doubleClick(s_, p);
            log_.push_back("double-click " + str(p));
            return s_.history.currentId() != before;
        }
        case 10: {
            if (ci < 0) return false;
            const Curve& cv = s_.doc.curves[static_cast<size_t>(ci)];
            const Domain d = curveDomain(cv);
            const double t = in_.chance(10) ? (in_.chance(50) ? d.t0 : d.t1) : in_.real(d.t0, d.t1);
            log_.push_back("insert into " + c + " at t " + str(t));
            return insertAt(s_, ci, t);
        }
        case 11: {
            const Point w = randomPoint(in_, 2);
            log_.push_back("append " + str(w) + " to " + c);
            return appendTo(s_, ci, w);
        }
        case 12:
        case 13: {
            const CurveKind k = randomKind(in_);
            const bool keepShape = in_.chance(50);
            log_.push_back("convert " + c + " to " + std::string(kindName(k)) + (keepShape ? " keeping the shape" : " keeping the points"));
            return changeKind(s_, ci, k, keepShape);
        }
        case 14: {  // joint modes: the right-click menu, or Shift+C/S/Y/A on the selection
            const JointMode m = randomMode(in_);
            if (in_.chance(50)) {
                log_.push_back("selected joints " + std::string(jointModeName(m)));
                return setSelectedJointModes(s_, m);
            }
            const int b = curveOfKind(CurveKind::BezierSpline);
            if (b < 0) return false;
            const size_t joints = s_.doc.curves[static_cast<size_t>(b)].points.size() / 3 + 1;
            std::vector<size_t> js;
            for (int i = in_.integer(1, 3); i > 0; --i) js.push_back(in_.below(joints + 1));  // one past: refused
            log_.push_back("joints of curve " + std::to_string(b) + " " + std::string(jointModeName(m)));
            return setJointModes(s_, b, js, m);
        }
        case 15: {  // catmull-rom's alpha: typed, a named button, or the slider dragged and released
            const int k = curveOfKind(CurveKind::CatmullRom);
            if (k < 0) return false;
            const double a = in_.chance(70) ? in_.real(0, 1) : typedNumber(-1, 2);
            const double before = s_.doc.curves[static_cast<size_t>(k)].alpha;
            if (in_.chance(40) && previewCurveAlpha(s_, k, in_.real(0, 1))) {
                previewCurveAlpha(s_, k, a);
                log_.push_back("alpha slider of curve " + std::to_string(k) + " to " + str(a) + " (checked mid-drag)");
                checkCaches();
                previewCurveAlpha(s_, k, before);  // the panel's release: back, then one step
                return setCurveAlpha(s_, k, a);
            }
            log_.push_back("alpha of curve " + std::to_string(k) + " " + str(a));
            return setCurveAlpha(s_, k, a);
        }
        case 16: {
            const int b = curveOfKind(CurveKind::BSpline);
            const int p = in_.integer(0, 22);
            log_.push_back("degree of curve " + std::to_string(b) + " " + std::to_string(p));
            return setCurveDegree(s_, b, p);
        }
        case 17: {
            const int k = curveOfKind(CurveKind::NaturalCubic);
            const int end = in_.integer(0, 1);
            std::optional<Point> t;
            if (k >= 0 && in_.chance(70))
                t = in_.chance(40) ? presentEndDerivative(s_.doc.curves[static_cast<size_t>(k)], end)
                                   : Point(typedNumber(-500, 500), typedNumber(-500, 500), 0.0);
            log_.push_back("end " + std::to_string(end) + " of curve " + std::to_string(k) + (t ? " clamped to " + str(*t) : " natural"));
            return setEndTangent(s_, k, end, t);
        }
        case 18: {
            const bool closed = in_.chance(60);
            log_.push_back((closed ? "close " : "open ") + c);
            return setCurveClosed(s_, ci, closed);
        }
        case 19: {  // a typed coordinate in the points table
            const auto r = someRef(ci, true);
            if (!r) return false;
            const Point v(typedNumber(-100, 900), typedNumber(-100, 700), typedNumber(-100, 100));
            log_.push_back("type " + str(v) + " into " + c + " point " + std::to_string(r->index) + (r->handle ? " handle" : ""));
            return setPoint(s_, *r, v);
        }
        case 20: {
            const int b = curveOfKind(CurveKind::BSpline);
            const auto r = someRef(b, false);
            if (!r) return false;
            const double w = in_.chance(20) ? 1.0 : typedNumber(0.01, 20);
            log_.push_back("type weight " + str(w) + " of curve " + std::to_string(b) + " point " + std::to_string(r->index));
            return setWeight(s_, b, r->index, w);
        }
        case 21: {  // a knot typed, dragged along the ruler, or the knots reset
            const int b = curveOfKind(CurveKind::BSpline);
            if (b < 0) return false;
            const Curve& cv = s_.doc.curves[static_cast<size_t>(b)];
            const size_t n = cv.points.size() + static_cast<size_t>(cv.degree) + 1;
            const size_t i = in_.below(n + 1);
            const Domain d = curveDomain(cv);
            const double u = in_.chance(80) ? in_.real(d.t0 - 1, d.t1 + 1) : typedNumber(-5, 5);
            if (in_.chance(15) && !cv.knots.empty()) {
                Curve reset = cv;
                reset.knots.clear();
                log_.push_back("reset the knots of curve " + std::to_string(b));
                return replaceCurve(s_, b, std::move(reset), "reset the knots");
            }
            if (in_.chance(50)) {
                log_.push_back("type knot " + std::to_string(i) + " of curve " + std::to_string(b) + " " + str(u));
                return setKnot(s_, b, i, u);
            }
            const auto drag = beginKnotDrag(s_, b, i);
            if (!drag) return false;
            for (int k = in_.integer(1, 3); k > 0; --k) dragKnotTo(s_, *drag, in_.real(d.t0 - 0.5, d.t1 + 0.5));
            log_.push_back("drag knot " + std::to_string(i) + " of curve " + std::to_string(b) + " (checked mid-drag)");
            checkCaches();
            return endKnotDrag(s_, *drag);
        }
        case 22: {
            const int h = curveOfKind(CurveKind::Hermite);
            const auto r = someRef(h, false);
            if (!r) return false;
            log_.push_back("default gradient of curve " + std::to_string(h) + " knot " + std::to_string(r->index));
            return setTangentDefault(s_, h, r->index);
        }
        case 23: log_.push_back("raise the degree of " + c); return raiseCurveDegree(s_, curveOfKind(CurveKind::Bezier));
        case 24: {  // the curves list: add, remove, rename, hide
            switch (in_.below(4)) {
                case 0: {
                    const CurveKind k = randomKind(in_);
                    log_.push_back("add a " + std::string(kindName(k)));
                    return addCurve(s_, k);
                }
                case 1: log_.push_back("remove " + c); return removeCurve(s_, ci);
                case 2: {
                    const std::string name = randomName(in_);
                    log_.push_back("rename " + c + " to \"" + name + "\"");
                    return renameCurve(s_, ci, name);
                }
                default: {
                    const bool hidden = in_.chance(50);
                    log_.push_back((hidden ? "hide " : "show ") + c);
                    return setCurveHidden(s_, ci, hidden);
                }
            }
        }
        case 25: {  // an undo and redo storm (Ctrl+Z, Ctrl+Y held down)
            // The window draws between two repeats of a held key: the caches are asked now and then.
            const int undos = in_.integer(0, 6), redos = in_.integer(0, 6);
            log_.push_back("undo x" + std::to_string(undos) + ", redo x" + std::to_string(redos));
            for (int i = 0; i < undos + redos; ++i) {
                if (i < undos) undo(s_);
                else redo(s_);
                if (in_.chance(40)) {
                    log_.push_back("  caches checked after " + std::string(i < undos ? "undo " : "redo ") + std::to_string(i < undos ? i + 1 : i - undos + 1));
                    checkCaches();
                }
            }
            return false;
        }
        default: {  // the view and the layers that decide what is pickable
            switch (in_.below(6)) {
                case 0: {
                    const double f = std::pow(1.15, in_.integer(-6, 6));
                    const glm::dvec2 p = anyPixel();
                    zoomAt(s_, p, f);
                    log_.push_back("zoom " + str(f) + " at " + str(p));
                    break;
                }
                case 1: {
                    const glm::dvec2 d(in_.real(-300, 300), in_.real(-300, 300));
                    panBy(s_, d);
                    log_.push_back("pan " + str(d));
                    break;
                }
                case 2:
                    fitView(s_);
                    log_.push_back("fit");
                    break;
                case 3: {
                    const PixelRect r{{in_.integer(0, 300), in_.integer(0, 60)}, {in_.integer(1, 1600), in_.integer(1, 1000)}};
                    setCanvas(s_, r);
                    log_.push_back("canvas " + str(glm::dvec2(r.origin)) + " size " + str(glm::dvec2(r.size)));
                    break;
                }
                case 4:
                    s_.style.layers.points = !s_.style.layers.points;
                    log_.push_back(std::string("points layer ") + (s_.style.layers.points ? "on" : "off"));
                    break;
                default:
                    s_.style.layers.tangents = !s_.style.layers.tangents;
                    log_.push_back(std::string("tangents layer ") + (s_.style.layers.tangents ? "on" : "off"));
                    break;
            }
            return false;
        }
    }
}

// ---------------------------------------------------------------------------------------------------------
// The properties
// ---------------------------------------------------------------------------------------------------------

// The first field in which two documents differ ("curves[1].tangents"), for a failure's message.
std::string firstDifference(const Document& a, const Document& b) {
    if (!(a.view == b.view)) return "view";
    if (a.curves.size() != b.curves.size()) return "the number of curves";
    for (size_t i = 0; i < a.curves.size(); ++i) {
        const Curve &x = a.curves[i], &y = b.curves[i];
        const std::string at = "curves[" + std::to_string(i) + "].";
        if (x.name != y.name) return at + "name";
        if (x.kind != y.kind) return at + "kind";
        if (x.dim != y.dim) return at + "dim";
        if (x.points != y.points) return at + "points";
        if (x.tangents != y.tangents) return at + "tangents";
        if (x.closed != y.closed) return at + "closed";
        if (x.hidden != y.hidden) return at + "hidden";
        if (x.degree != y.degree) return at + "degree";
        if (x.knots != y.knots) return at + "knots";
        if (x.weights != y.weights) return at + "weights";
        if (x.alpha != y.alpha) return at + "alpha";
        if (x.endTangents != y.endTangents) return at + "endTangents";
        if (x.jointModes != y.jointModes) return at + "jointModes";
    }
    return "nothing";
}

// The curve as the caches see it (the editor's sameGeometry): its name, visibility and joint modes aside (a rename,
// a hide or a mode changes no stroke or length).
Curve geometryOf(Curve c) {
    c.name.clear();
    c.hidden = false;
    c.jointModes.clear();
    return c;
}

// The document as the loader reads what it saved: joint modes that are all corners are none, gradients that are all
// default are none (the document format's rules; the editor may keep either form after an edit, and both save alike).
Document canonical(Document d) {
    for (Curve& c : d.curves) {
        if (std::all_of(c.jointModes.begin(), c.jointModes.end(), [](JointMode m) { return m == JointMode::Corner; }))
            c.jointModes.clear();
        if (std::none_of(c.tangents.begin(), c.tangents.end(), [](const auto& t) { return t.has_value(); })) c.tangents.clear();
    }
    return d;
}

void Sequence::checkRoundTrip() {
    const std::string bytes = serializeDocument(s_.doc);
    const LoadResult back = parseDocument(bytes, "saved.json");
    if (!back.document) fail("the saved document does not load: " + back.error + "\n" + bytes.substr(0, 4000));
    if (!(*back.document == canonical(s_.doc)))
        fail("the saved document loads as another document (" + firstDifference(canonical(s_.doc), *back.document) + ")\n" +
             bytes.substr(0, 4000));
    if (serializeDocument(*back.document) != bytes)
        fail("the loaded document saves as other bytes\n" + bytes.substr(0, 4000) + "\nagain:\n" + serializeDocument(*back.document).substr(0, 4000));
    for (size_t i = 0; i < s_.doc.curves.size(); ++i)
        if (auto problem = curveProblem(s_.doc.curves[i])) fail("curve " + std::to_string(i) + " is invalid: " + *problem);
}

void Sequence::checkHistoryId() {
    const std::string bytes = serializeDocument(s_.doc);
    const auto [it, fresh] = bytesOf_.emplace(s_.history.currentId(), bytes);
    if (!fresh && it->second != bytes)
        fail("history state " + std::to_string(it->first) + " is another document than when it was first reached "
             "(an edit that was not recorded, or an undo or redo that did not restore it)");
}

// The distance from p to the nearest of the segments (pixels).
double distanceToSegments(glm::dvec2 p, const std::vector<StrokeSegment>& segments) {
    double best = std::numeric_limits<double>::infinity();
    for (const StrokeSegment& g : segments) {
        const glm::dvec2 a(g.a), b(g.b), d = b - a;
        const double len2 = d.x * d.x + d.y * d.y;
        const double u = len2 > 0 ? std::clamp(((p - a).x * d.x + (p - a).y * d.y) / len2, 0.0, 1.0) : 0.0;
        const glm::dvec2 q = a + u * d - p;
        best = std::min(best, std::sqrt(q.x * q.x + q.y * q.y));
    }
    return best;
}

// A natural cubic's strokes: a drag moves every patch a little, and the cache flattens again only the patches that
// moved by more than the tolerance (stroke_cache.hpp), so its strokes are those of a fresh flattening within twice the
// tolerance (and float rounding), both ways, where the chunks are in view.
void Sequence::checkNearStrokes(const CurveStrokes& cs, const std::vector<StrokeSegment>& fresh, const std::string& where) {
    std::vector<StrokeSegment> kept;
    bool allInView = true;
    for (const StrokeChunk& k : cs.chunks) {
        if (!k.inView) {
            allInView = false;
            continue;
        }
        if (!k.built) fail(where + "a chunk in view is not built");
        kept.insert(kept.end(), k.segments.begin(), k.segments.end());
    }
    const double tol = 2 * s_.style.tolerancePx + 0.01;
    for (const StrokeSegment& g : kept)
        if (distanceToSegments(glm::dvec2(g.a), fresh) > tol || distanceToSegments(glm::dvec2(g.b), fresh) > tol)
            fail(where + "a kept segment is farther than twice the tolerance from a fresh flattening");
    if (allInView)
        for (const StrokeSegment& g : fresh)
            if (distanceToSegments(glm::dvec2(g.a), kept) > tol)
                fail(where + "a fresh flattening's vertex is farther than twice the tolerance from the kept strokes");
}

void Sequence::checkStrokes() {
    const std::span<const Curve> curves = s_.doc.curves;
    strokes_.update(curves, s_.view, s_.style.tolerancePx, &s_.edits);
    s_.edits.clear();
    if (strokes_.size() != curves.size()) fail("the stroke cache has " + std::to_string(strokes_.size()) + " curves");
    for (size_t i = 0; i < curves.size(); ++i) {
        const CurveStrokes& cs = strokes_.curve(static_cast<int>(i));
        const std::string where = "stroke cache, curve " + std::to_string(i) + ": ";
        if (cs.valid != !curveProblem(curves[i])) fail(where + "validity differs");
        if (curves[i].hidden || !cs.valid) continue;
        const PixelPolyline fresh = flattenToPixels(curves[i], s_.view, s_.style.tolerancePx);
        const std::vector<StrokeSegment> all = strokeSegments(fresh.points);
        if (curves[i].kind == CurveKind::NaturalCubic) {  // patches moved by less than the tolerance keep their strokes
            checkNearStrokes(cs, all, where);
            continue;
        }
        int points = 0;
        for (const StrokeChunk& k : cs.chunks) {
            if (k.firstPoint != points) {
                std::string layout;
                for (const StrokeChunk& q : cs.chunks)
                    layout += " [patches " + std::to_string(q.firstPatch) + "+" + std::to_string(q.patchCount) + ", points " +
                              std::to_string(q.firstPoint) + "+" + std::to_string(q.pointCount) + "]";
                fail(where + "a chunk's points do not follow the last one's (" + std::to_string(curves[i].points.size()) +
                     " points, " + std::to_string(cs.patches) + " patches, chunks" + layout + ")");
            }
            points += k.pointCount;
            if (cs.piecewise && k.inView != boundsInView(k.lo, k.hi, s_.view, kCullMarginPx)) fail(where + "a chunk's inView is wrong");
            if (!k.inView) continue;
            if (!k.built) fail(where + "a chunk in view is not built");
            size_t from = 0, to = all.size();
            if (cs.piecewise) {
                if (static_cast<size_t>(k.firstPatch + k.patchCount) > fresh.pieceStart.size())
                    fail(where + "a chunk holds more patches than the curve has");
                from = static_cast<size_t>(fresh.pieceStart[static_cast<size_t>(k.firstPatch)]);
                const int end = k.firstPatch + k.patchCount;
                to = end < cs.patches ? static_cast<size_t>(fresh.pieceStart[static_cast<size_t>(end)]) : all.size();
            }
            if (k.segments.size() != to - from)
                fail(where + "chunk at patch " + std::to_string(k.firstPatch) + " has " + std::to_string(k.segments.size()) +
                     " segments, a fresh flattening " + std::to_string(to - from));
            for (size_t j = 0; j < k.segments.size(); ++j)
                if (k.segments[j].a != all[from + j].a || k.segments[j].b != all[from + j].b)
                    fail(where + "chunk at patch " + std::to_string(k.firstPatch) + " segment " + std::to_string(j) + " differs");
        }
        if (points != static_cast<int>(curves[i].points.size())) fail(where + "its chunks hold another number of points");
        if (cs.piecewise) {  // culling never drops a visible piece: bounds hold their patches' control points
            const CurvePatches patches(curves[i]);
            for (const StrokeChunk& k : cs.chunks)
                for (int p = k.firstPatch; p < k.firstPatch + k.patchCount; ++p)
                    for (const Point& q : patches.patch(static_cast<size_t>(p)).ctrl)
                        if (!(q.x >= k.lo.x && q.x <= k.hi.x && q.y >= k.lo.y && q.y <= k.hi.y))
                            fail(where + "a chunk's bounds miss a control point of patch " + std::to_string(p));
        }
    }
}

void Sequence::checkPicks() {
    PickOptions o = s_.pick;
    o.preferredCurve = s_.focus.selection.curve;
    o.points = s_.style.layers.points;
    o.handles = s_.style.layers.tangents;
    PointIndex scratch;
    scratch.rebuild(s_.doc.curves);
    std::vector<glm::dvec2> at;
    for (size_t ci = 0; ci < s_.doc.curves.size(); ++ci) {
        const Curve& c = s_.doc.curves[ci];
        for (int k = 0; k < 4 && !c.points.empty(); ++k) {
            PointRef r{static_cast<int>(ci), static_cast<int>(in_.below(c.points.size())), false};
            r.handle = c.kind == CurveKind::Hermite && in_.chance(40);
            at.push_back(jitter(pixelOf(pointPosition(c, r)), 4));
        }
    }
    for (int k = 0; k < 3; ++k) at.push_back(anyPixel());
    for (const glm::dvec2 p : at) {
        const auto got = s_.pickIndex.pick(s_.doc.curves, s_.view, p, o), want = pickPoint(s_.doc.curves, s_.view, p, o);
        if (got != want) fail("the pick index picks another point than the scan at " + str(p));
        if (scratch.pick(s_.doc.curves, s_.view, p, o) != want) fail("a fresh pick index picks another point at " + str(p));
    }
    for (int k = 0; k < 2; ++k) {
        const glm::dvec2 p = jitter(pixelOnCurve(curveIndex()), 6);
        const auto hit = s_.pickIndex.pickCurve(s_.doc.curves, s_.view, p, o.radiusPx, o.preferredCurve);
        const auto ref = pickCurve(s_.doc.curves, s_.view, p, o.radiusPx, o.preferredCurve);
        if (hit.has_value() != ref.has_value()) fail("the pick index finds a curve where the scan does not, or not, at " + str(p));
        if (hit && (hit->curve != ref->curve || std::abs(hit->distancePx - ref->distancePx) > 1e-9))
            fail("the pick index finds curve " + std::to_string(hit->curve) + " at " + str(hit->distancePx) + " px, the scan curve " +
                 std::to_string(ref->curve) + " at " + str(ref->distancePx) + " px, at " + str(p));
    }
}

void Sequence::checkReadoutLengths(int ci) {
    const Curve& c = s_.doc.curves[static_cast<size_t>(ci)];
    const CurveLengthCache::Table& kept = s_.readoutLengths.of(s_.doc.curves, ci);
    if (!(geometryOf(kept.curve) == geometryOf(c))) {
        Document a, b;
        a.curves = {geometryOf(kept.curve)};
        b.curves = {geometryOf(c)};
        fail("the readout's arc-length table is of another version of curve " + std::to_string(ci) + " (" +
             firstDifference(a, b) + " differ)");
    }
    const CurveLengthCache::Table fresh(c);
    const double tol = 1e-8 * std::max(1.0, fresh.length.total());
    if (kept.length.pieceCount() != fresh.length.pieceCount() || std::abs(kept.length.total() - fresh.length.total()) > tol)
        fail("the readout's arc length of curve " + std::to_string(ci) + " is " + str(kept.length.total()) + ", afresh " +
             str(fresh.length.total()));
    const Domain d = curveDomain(c);
    for (int k = 0; k < 3; ++k) {
        const double t = in_.real(d.t0, d.t1);
        if (std::abs(kept.length.at(t) - fresh.length.at(t)) > tol)
            fail("the readout's arc length of curve " + std::to_string(ci) + " at t " + str(t) + " differs from a fresh table's");
    }
}

bool sameMarks(const MeasureMarks& a, const MeasureMarks& b) {
    if (a.valid != b.valid || !(a.bounds == b.bounds) || a.extrema != b.extrema ||
        a.inflections.size() != b.inflections.size())
        return false;
    for (size_t i = 0; i < a.inflections.size(); ++i)
        if (a.inflections[i].point != b.inflections[i].point || a.inflections[i].direction != b.inflections[i].direction) return false;
    return true;
}

void Sequence::checkMeasureMarks(int ci) {
    const Curve& c = s_.doc.curves[static_cast<size_t>(ci)];
    worker_.beginFrame(kMeasureBudget);
    const MeasureWorker::Answer a = worker_.get(c, ci, true);
    if (!a.current || !a.measured || !(geometryOf(a.measured->curve) == geometryOf(c))) fail("the measure worker answers for another version of curve " + std::to_string(ci));
    if (!a.measured->marks || !sameMarks(*a.measured->marks, measureMarks(c, measureCurve(c))))
        fail("the measure worker's marks of curve " + std::to_string(ci) + " differ from fresh ones");
}

void Sequence::checkCaches() {
    checkStrokes();
    checkPicks();
    if (!s_.doc.curves.empty()) {
        checkReadoutLengths(curveIndex());
        // Measuring is the dearest check (a worker's job, and the same again here): one step in four, at random.
        if (in_.chance(25)) checkMeasureMarks(curveIndex());
    }
}

void Sequence::checkState(const char* when) {
    try {
        if (gestureInProgress(s_)) fail("a gesture is still in progress");
        checkRoundTrip();
        checkHistoryId();
        checkCaches();
    } catch (Failed& f) {
        f.what = std::string(when) + ": " + f.what;
        throw;
    }
}

SequenceResult Sequence::run() {
    SequenceResult result;
    try {
        s_ = makeEditorState(randomDocument(in_, options_.maxCurves), "", glm::ivec2(kCanvasW, kCanvasH));
        {
            std::string kinds;
            for (const Curve& c : s_.doc.curves) kinds += " " + std::string(kindName(c.kind)) + "(" + std::to_string(c.points.size()) + ")";
            log_.push_back("document:" + kinds);
        }
        checkState("as opened");
        const std::string original = serializeDocument(s_.doc);
        for (int i = 0; i < options_.maxSteps && !in_.exhausted(); ++i) {
            const std::uint64_t before = s_.history.currentId();
            const Document docBefore = s_.doc;
            const std::uint64_t which = in_.below(kEditKinds);
            if (!step(which)) ++result.refused;
            ++result.steps;
            if (s_.history.currentId() != before) ++result.recorded;
            if (!(s_.doc == docBefore)) ++result.taken[which];
            if (options_.sabotage && i == 0 && !s_.doc.curves.empty() && !s_.doc.curves[0].points.empty()) {
                s_.doc.curves[0].points[0].x += 50;
                log_.push_back("sabotage: curve 0 point 0 moved behind the editor's back");
            }
            checkState("after the step");
        }
        // Undo every step: the original bytes; redo as many: the last ones; then the rest of the redo stack.
        const std::string last = serializeDocument(s_.doc);
        const size_t undoable = s_.history.undoCount();
        log_.push_back("undo all " + std::to_string(undoable));
        for (size_t i = 0; i < undoable; ++i) {
            log_.push_back("  undo " + s_.history.undoLabel());
            if (!undo(s_)) fail("undo " + std::to_string(i + 1) + " of " + std::to_string(undoable) + " refused");
            checkState("undoing all");
        }
        if (serializeDocument(s_.doc) != original) fail("undo of every step does not give back the original bytes");
        log_.push_back("redo as many");
        for (size_t i = 0; i < undoable; ++i) {
            if (!redo(s_)) fail("redo " + std::to_string(i + 1) + " of " + std::to_string(undoable) + " refused");
            checkState("redoing all");
        }
        if (serializeDocument(s_.doc) != last) fail("redo of every undone step does not give back the last bytes");
        log_.push_back("redo the rest");
        while (redo(s_)) checkState("redoing the rest");
    } catch (const Failed& f) {
        result.failure = f.what;
    } catch (const std::exception& e) {
        result.failure = std::string("an exception escaped the editor: ") + e.what();
    }
    if (result.failure) {
        std::string steps;
        for (size_t i = 0; i < log_.size(); ++i) steps += "\n  " + std::to_string(i) + ": " + log_[i];
        *result.failure += "\nsteps:" + steps;
    }
    return result;
}

}  // namespace

SequenceResult runEditSequence(EditChoices& in, const SequenceOptions& options) { return Sequence(in, options).run(); }

}  // namespace splinelab::test
