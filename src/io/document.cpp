// The splinelab document, JSON version 1: a loader that checks every rule before it builds anything, a
// stable exact writer, atomic saving, and the view that fits a document.
//
// [SECTION] Messages and places
// [SECTION] Reading numbers and points
// [SECTION] Checking one curve
// [SECTION] Checking the document
// [SECTION] Loading
// [SECTION] Saving
// [SECTION] The effective view
//
// Decisions the format leaves open, made here:
// - Unknown keys are ignored (a later minor addition can be read by this program); a "splinelab" version
//   newer than kDocumentVersion is refused, so nothing is silently dropped from a newer format.
// - Duplicate keys are refused (JSON leaves their meaning open).
// - "tangents" belongs to hermite curves, "degree", "knots" and "weights" to bspline, "alpha" to catmull-rom,
//   "end_tangents" to natural-cubic, and "closed": true to those four; on another kind each is refused (a
//   value that would be lost on saving is better reported than ignored). "closed": false is accepted on
//   every kind.
// - "knots": [] and "weights": [] are refused rather than read as the default (leave the key out for that).
// - Knots and weights are limited to 1e100 in magnitude like coordinates (weights also to at least 1e-100),
//   so that homogeneous points w P and knot differences stay finite.
// - "tangents": [null, null, ...] is read as no tangents at all (the saved document then has none).
// - "joints" (bezier-spline only): one handle mode per joint; all "corner" is read as none, and a curve whose joints
//   are all corners is written without the key, so documents from before the modes stay byte-identical.
// - Coordinates must be finite and at most 1e100 in magnitude, so that squared distances stay finite.
// - Files larger than 256 MiB and nesting deeper than 64 levels are refused before they are parsed.
#include "io/document.hpp"
#include "io/message_text.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <system_error>

#include <glm/common.hpp>

#include "curves/joint_modes.hpp"
#include "curves/kind_facts.hpp"
#include "io/atomic_file.hpp"
#include "io/bounded_json.hpp"
#include "io/number_format.hpp"

namespace splinelab {
namespace {

using nlohmann::json;

inline constexpr std::uintmax_t kMaxDocumentBytes = 256u << 20;  // 256 MiB
inline constexpr double kMaxCoordinate = 1e100;
inline constexpr double kMinWeight = 1e-100;

// The message of a number beyond the loader's range (readNumber, readNumbers, documentRangeProblem).
std::string outOfRange(double v, const char* what, bool lowerLimit) {
    return formatShortest(v) + " is out of range (" + what + " are limited to " + (lowerLimit ? "1e-100 .. " : "") +
           "1e100 in magnitude)";
}

//-----------------------------------------------------------------------------
// [SECTION] Messages and places
//-----------------------------------------------------------------------------

// A problem and the JSON path where it was found; the first one stops the check.
struct Problem {
    std::string place;
    std::string message;
};

std::string typeName(const json& j) {
    switch (j.type()) {
        case json::value_t::null: return "null";
        case json::value_t::object: return "an object";
        case json::value_t::array: return "an array";
        case json::value_t::string: return "a string";
        case json::value_t::boolean: return "a boolean";
        case json::value_t::number_integer:
        case json::value_t::number_unsigned:
        case json::value_t::number_float: return "a number";
        default: return "a value of another type";
    }
}

std::string kindList() {
    std::string s;
    for (CurveKind k : kAllKinds) {
        if (!s.empty()) s += ", ";
        s += kindName(k);
    }
    return s;
}

std::string at(const std::string& base, std::size_t i) { return base + "[" + std::to_string(i) + "]"; }
std::string member(const std::string& base, const char* key) { return base.empty() ? key : base + "." + key; }

//-----------------------------------------------------------------------------
// [SECTION] Reading numbers and points
//-----------------------------------------------------------------------------

// A JSON number as a double, checked finite and in range.
std::optional<Problem> readNumber(const json& j, const std::string& place, double& out) {
    if (!j.is_number()) return Problem{place, "expected a number, got " + typeName(j)};
    out = j.get<double>();
    if (!std::isfinite(out)) return Problem{place, "expected a finite number"};
    if (std::abs(out) > kMaxCoordinate)
        return Problem{place, outOfRange(out, "coordinates", false)};
    return std::nullopt;
}

// [x, y] or [x, y, z]; dim receives 2 or 3.
std::optional<Problem> readPoint(const json& j, const std::string& place, Point& out, int& dim) {
    if (!j.is_array() || (j.size() != 2 && j.size() != 3)) {
        std::string got = j.is_array() ? std::to_string(j.size()) + " numbers" : typeName(j);
        if (j.is_array() && j.size() == 1) got = "1 number";
        return Problem{place, "expected 2 or 3 numbers, got " + got};
    }
    double v[3] = {0, 0, 0};
    for (std::size_t k = 0; k < j.size(); ++k)
        if (auto p = readNumber(j[k], at(place, k), v[k])) return p;
    out = Point(v[0], v[1], v[2]);
    dim = static_cast<int>(j.size());
    return std::nullopt;
}

// An entry of a packed array (see parseBoundedJson): its numbers are JSON numbers already (finite), so only
// the range is left to check, in readNumber's words and places.
struct PackedView {
    const json::binary_t* bytes = nullptr;
    int dim = 0;
    std::size_t size() const { return bytes->size() / PackedPoints::kEntryBytes; }
    bool isNull(std::size_t i) const { return std::isnan(coord(i, 0)); }
    double coord(std::size_t i, std::size_t k) const {
        double v = 0;
        std::memcpy(&v, bytes->data() + i * PackedPoints::kEntryBytes + k * sizeof(double), sizeof v);
        return v;
    }
    // Entry i of the array at arrayPlace (its place is only spelled out for a message: a million points
    // would otherwise build a million strings).
    std::optional<Problem> read(std::size_t i, const std::string& arrayPlace, Point& out) const {
        double v[3] = {0, 0, 0};
        for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
            v[k] = coord(i, k);
            if (std::abs(v[k]) > kMaxCoordinate)
                return Problem{at(at(arrayPlace, i), k),
                               formatShortest(v[k]) + " is out of range (coordinates are limited to 1e100 in magnitude)"};
        }
        out = Point(v[0], v[1], v[2]);
        return std::nullopt;
    }
};

std::optional<PackedView> packedView(const json& j) {
    if (!j.is_binary()) return std::nullopt;
    const json::binary_t& b = j.get_binary();
    if (!b.has_subtype() || (b.subtype() != 2 && b.subtype() != 3) || b.size() % PackedPoints::kEntryBytes != 0)
        return std::nullopt;
    return PackedView{&b, static_cast<int>(b.subtype())};
}

std::optional<Problem> readBool(const json& obj, const char* key, const std::string& base, bool& out) {
    const auto it = obj.find(key);
    if (it == obj.end()) return std::nullopt;
    if (!it->is_boolean()) return Problem{member(base, key), "expected true or false, got " + typeName(*it)};
    out = it->get<bool>();
    return std::nullopt;
}

//-----------------------------------------------------------------------------
// [SECTION] Checking one curve
//-----------------------------------------------------------------------------

// The count rule of the kind (curveProblem is asked afterwards, as a second opinion).
std::optional<std::string> countProblem(CurveKind kind, std::size_t n) {
    const PointCount& count = kindFacts(kind).count;
    if (count.allows(n)) return std::nullopt;
    return std::string(count.rule) + ", got " + std::to_string(n);
}

// A key that one kind owns (kindFacts), present on another kind.
std::optional<Problem> refusedKey(const json& j, const char* key, const std::string& base, CurveKind kind,
                                  const std::string& kindText) {
    if (keyOwner(key) == kind || !j.contains(key)) return std::nullopt;
    return Problem{member(base, key), keyRefusal(key) + " (this one is " + kindText + ")"};
}

std::string jointModeList() {
    std::string s;
    for (JointMode m : kAllJointModes) {
        if (!s.empty()) s += ", ";
        s += jointModeName(m);
    }
    return s;
}

// "joints": one handle mode per joint of a bezier-spline (k + 1 for k patches); all corners is the same as none.
std::optional<Problem> readJointModes(const json& j, const std::string& base, const std::string& kindText, Curve& c) {
    const auto it = j.find("joints");
    if (it == j.end()) return std::nullopt;
    const std::string place = member(base, "joints");
    if (auto p = refusedKey(j, "joints", base, c.kind, kindText)) return p;
    if (!it->is_array())
        return Problem{place, "expected an array of joint modes (" + jointModeList() + "), got " + typeName(*it)};
    const std::size_t joints = (c.points.size() - 1) / 3 + 1;
    if (it->size() != joints)
        return Problem{place, "expected " + std::to_string(joints) + " modes (one per joint: k + 1 for " +
                                  std::to_string(joints - 1) + (joints == 2 ? " patch" : " patches") + "), got " +
                                  std::to_string(it->size())};
    c.jointModes.reserve(joints);
    for (std::size_t i = 0; i < it->size(); ++i) {
        const json& m = (*it)[i];
        if (!m.is_string())
            return Problem{at(place, i), "expected a joint mode (one of " + jointModeList() + "), got " + typeName(m)};
        const auto mode = jointModeFromName(m.get<std::string>());
        if (!mode)
            return Problem{at(place, i), "unknown joint mode \"" + printableInMessage(m.get<std::string>()) +
                                             "\" (expected one of " + jointModeList() + ")"};
        c.jointModes.push_back(*mode);
    }
    if (std::all_of(c.jointModes.begin(), c.jointModes.end(), [](JointMode m) { return m == JointMode::Corner; }))
        c.jointModes.clear();  // all corners: the same curve as no modes
    return std::nullopt;
}

// An array of numbers (knots, weights), each finite and within the limits of the format.
std::optional<Problem> readNumbers(const json& j, const std::string& place, const char* what, const std::string& leaveOut,
                                   double minPositive, std::vector<double>& out) {
    if (!j.is_array()) return Problem{place, std::string("expected an array of ") + what + ", got " + typeName(j)};
    if (j.empty()) return Problem{place, "an empty array; " + leaveOut};
    out.resize(j.size());
    for (std::size_t i = 0; i < j.size(); ++i) {
        const json& v = j[i];
        if (!v.is_number()) return Problem{at(place, i), "expected a number, got " + typeName(v)};
        out[i] = v.get<double>();
        const double a = std::abs(out[i]);
        if (!std::isfinite(out[i])) return Problem{at(place, i), "expected a finite number"};
        if (a > kMaxCoordinate || (a > 0 && a < minPositive)) return Problem{at(place, i), outOfRange(out[i], what, minPositive > 0)};
    }
    return std::nullopt;
}

// The keys of the spline families: "degree", "knots", "weights" (bspline), "alpha" (catmull-rom), "end_tangents"
// (natural-cubic). Their rules are the curve layer's (curveIssue); here only the types and the limits.
std::optional<Problem> readFamilyKeys(const json& j, const std::string& base, const std::string& kindText, Curve& c) {
    for (const char* key : {"degree", "knots", "weights", "alpha", "end_tangents"})
        if (auto p = refusedKey(j, key, base, c.kind, kindText)) return p;

    if (const auto it = j.find("degree"); it != j.end()) {
        const std::string place = member(base, "degree");
        const std::string expected = "expected an integer from 1 to " + std::to_string(kMaxBSplineDegree) + ", got ";
        if (!it->is_number()) return Problem{place, expected + typeName(*it)};
        const double d = it->get<double>();
        if (!(d == std::floor(d)) || d < 1 || d > kMaxBSplineDegree) return Problem{place, expected + formatShortest(d)};
        c.degree = static_cast<int>(d);
    }
    if (const auto it = j.find("knots"); it != j.end())
        if (auto p = readNumbers(*it, member(base, "knots"), "knots", "leave \"knots\" out for the clamped uniform default", 0,
                                 c.knots))
            return p;
    if (const auto it = j.find("weights"); it != j.end())
        if (auto p = readNumbers(*it, member(base, "weights"), "weights", "leave \"weights\" out for a non-rational bspline",
                                 kMinWeight, c.weights))
            return p;
    if (const auto it = j.find("alpha"); it != j.end()) {
        if (!it->is_number())
            return Problem{member(base, "alpha"), "expected a number in [0, 1] (0 uniform, 0.5 centripetal, 1 chordal), got " +
                                                      typeName(*it)};
        c.alpha = it->get<double>();
    }
    if (const auto it = j.find("end_tangents"); it != j.end()) {
        const std::string place = member(base, "end_tangents");
        if (!it->is_array() || it->size() != 2)
            return Problem{place, "expected a pair [start, end], each [x, y(, z)] or null, got " +
                                      (it->is_array() ? std::to_string(it->size()) + (it->size() == 1 ? " entry" : " entries") : typeName(*it))};
        for (std::size_t e = 0; e < 2; ++e) {
            const json& t = (*it)[e];
            if (t.is_null()) continue;
            Point v;
            int dim = 0;
            if (auto prob = readPoint(t, at(place, e), v, dim)) return prob;
            if (dim != c.dim)
                return Problem{at(place, e), "expected " + std::to_string(c.dim) + " numbers (the curve is " +
                                                 std::to_string(c.dim) + "D), got " + std::to_string(dim)};
            c.endTangents[e] = v;
        }
    }
    return std::nullopt;
}

// The curve layer's verdict on the whole curve, its place (e.g. "knots[3]") inside the curve's.
std::optional<Problem> curveCheck(const Curve& c, const std::string& base) {
    const auto issue = curveIssue(c);
    if (!issue) return std::nullopt;
    return Problem{issue->place.empty() ? base : member(base, issue->place.c_str()), issue->message};
}

std::optional<Problem> readCurve(const json& j, const std::string& base, Curve& c) {
    if (!j.is_object()) return Problem{base, "expected a curve (an object), got " + typeName(j)};

    if (const auto it = j.find("name"); it != j.end()) {
        if (!it->is_string()) return Problem{member(base, "name"), "expected a string, got " + typeName(*it)};
        c.name = it->get<std::string>();
    }

    const auto kindIt = j.find("kind");
    if (kindIt == j.end()) return Problem{member(base, "kind"), "missing (one of " + kindList() + ")"};
    if (!kindIt->is_string())
        return Problem{member(base, "kind"), "expected a string (one of " + kindList() + "), got " + typeName(*kindIt)};
    const std::string kindText = kindIt->get<std::string>();
    const auto kind = kindFromName(kindText);
    if (!kind) return Problem{member(base, "kind"), "unknown kind \"" + printableInMessage(kindText) + "\" (expected one of " + kindList() + ")"};
    c.kind = *kind;

    const std::string pointsPlace = member(base, "points");
    const auto pointsIt = j.find("points");
    if (pointsIt == j.end()) return Problem{pointsPlace, "missing (an array of [x, y] or [x, y, z])"};
    if (const auto packed = packedView(*pointsIt)) {  // every entry 2 or every entry 3 numbers
        c.points.resize(packed->size());
        c.dim = packed->dim;
        for (std::size_t i = 0; i < packed->size(); ++i)
            if (auto prob = packed->read(i, pointsPlace, c.points[i])) return prob;
    } else if (!pointsIt->is_array()) {
        return Problem{pointsPlace, "expected an array of points, got " + typeName(*pointsIt)};
    }
    static const json kNoEntries = json::array();
    const json& pts = pointsIt->is_array() ? *pointsIt : kNoEntries;
    if (pointsIt->is_array()) c.points.reserve(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
        Point p;
        int dim = 0;
        if (auto prob = readPoint(pts[i], at(pointsPlace, i), p, dim)) return prob;
        if (i == 0) {
            c.dim = dim;
        } else if (dim != c.dim) {
            return Problem{at(pointsPlace, i), std::to_string(dim) + "D point in a curve whose first point is " +
                                                   std::to_string(c.dim) + "D (all points of a curve have 2 or all 3 numbers)"};
        }
        c.points.push_back(p);
    }
    if (auto prob = countProblem(c.kind, c.points.size())) return Problem{pointsPlace, *prob};

    if (c.kind == CurveKind::Parabola) {  // y = f(x): the loader's words for the rules curveProblem also checks
        if (c.dim != 2) return Problem{pointsPlace, "a parabola y = f(x) is 2D; its points need 2 numbers, not 3"};
        for (std::size_t a = 0; a < 3; ++a)
            for (std::size_t b = a + 1; b < 3; ++b)
                if (c.points[a].x == c.points[b].x)
                    return Problem{at(pointsPlace, b), "a parabola needs 3 distinct x; points[" + std::to_string(a) +
                                                           "] and points[" + std::to_string(b) + "] both have x = " +
                                                           formatShortest(c.points[a].x)};
    }

    if (auto prob = readBool(j, "closed", base, c.closed)) return prob;
    if (c.closed && !kindFacts(c.kind).closable)
        return Problem{member(base, "closed"),
                       "only " + closableKindList() + " curves can be closed (this one is " + kindText + ")"};
    if (auto prob = readBool(j, "hidden", base, c.hidden)) return prob;
    if (auto prob = readJointModes(j, base, kindText, c)) return prob;
    if (auto prob = readFamilyKeys(j, base, kindText, c)) return prob;

    if (const auto it = j.find("tangents"); it != j.end()) {
        const std::string tPlace = member(base, "tangents");
        if (auto p = refusedKey(j, "tangents", base, c.kind, kindText)) return p;
        if (const auto packed = packedView(*it)) {
            if (packed->size() != c.points.size())
                return Problem{tPlace, "expected " + std::to_string(c.points.size()) + " entries (one per knot, null for the default), got " +
                                           std::to_string(packed->size())};
            bool anyGiven = false;
            c.tangents.assign(c.points.size(), std::nullopt);
            for (std::size_t i = 0; i < packed->size(); ++i) {
                if (packed->isNull(i)) continue;
                if (packed->dim != c.dim)
                    return Problem{at(tPlace, i), "expected " + std::to_string(c.dim) + " numbers (the curve is " +
                                                      std::to_string(c.dim) + "D), got " + std::to_string(packed->dim)};
                Point v;
                if (auto prob = packed->read(i, tPlace, v)) return prob;
                c.tangents[i] = v;
                anyGiven = true;
            }
            if (!anyGiven) c.tangents.clear();
            return curveCheck(c, base);
        }
        if (!it->is_array())
            return Problem{tPlace, "expected an array with one tangent (or null) per knot, got " + typeName(*it)};
        if (it->size() != c.points.size())
            return Problem{tPlace, "expected " + std::to_string(c.points.size()) + " entries (one per knot, null for the default), got " +
                                       std::to_string(it->size())};
        bool anyGiven = false;
        c.tangents.assign(c.points.size(), std::nullopt);
        for (std::size_t i = 0; i < it->size(); ++i) {
            const json& t = (*it)[i];
            if (t.is_null()) continue;
            Point v;
            int dim = 0;
            if (auto prob = readPoint(t, at(tPlace, i), v, dim)) return prob;
            if (dim != c.dim)
                return Problem{at(tPlace, i), "expected " + std::to_string(c.dim) + " numbers (the curve is " +
                                                  std::to_string(c.dim) + "D), got " + std::to_string(dim)};
            c.tangents[i] = v;
            anyGiven = true;
        }
        if (!anyGiven) c.tangents.clear();  // all default: the same curve as no tangents
    }

    return curveCheck(c, base);
}

//-----------------------------------------------------------------------------
// [SECTION] Checking the document
//-----------------------------------------------------------------------------

std::optional<Problem> readView(const json& j, Box2& view) {
    if (!j.is_object()) return Problem{"view", "expected an object {\"min\": [x, y], \"max\": [x, y]}, got " + typeName(j)};
    glm::dvec2 corner[2];
    const char* keys[2] = {"min", "max"};
    for (int k = 0; k < 2; ++k) {
        const std::string place = std::string("view.") + keys[k];
        const auto it = j.find(keys[k]);
        if (it == j.end()) return Problem{place, "missing (expected [x, y])"};
        if (!it->is_array() || it->size() != 2)
            return Problem{place, "expected 2 numbers [x, y], got " +
                                      (it->is_array() ? std::to_string(it->size()) + " numbers" : typeName(*it))};
        for (std::size_t a = 0; a < 2; ++a)
            if (auto prob = readNumber((*it)[a], at(place, a), corner[k][static_cast<int>(a)])) return prob;
    }
    if (!(corner[0].x < corner[1].x) || !(corner[0].y < corner[1].y))
        return Problem{"view", "min must be below and left of max (y up), got min [" + formatShortest(corner[0].x) + ", " +
                                   formatShortest(corner[0].y) + "] and max [" + formatShortest(corner[1].x) + ", " +
                                   formatShortest(corner[1].y) + "]"};
    view.min = corner[0];
    view.max = corner[1];
    return std::nullopt;
}

std::optional<Problem> readDocument(const json& j, Document& doc) {
    if (!j.is_object())
        return Problem{"", "expected a splinelab document (a JSON object with \"splinelab\" and \"curves\"), got " + typeName(j)};

    const auto vIt = j.find("splinelab");
    if (vIt == j.end()) return Problem{"splinelab", "missing (the format version, 1; is this a splinelab document?)"};
    double version = 0;
    if (!vIt->is_number() || !std::isfinite(version = vIt->get<double>()) || version != std::floor(version))
        return Problem{"splinelab", "expected the format version as a whole number (1), got " +
                                        (vIt->is_number() ? vIt->dump() : typeName(*vIt))};
    if (version > kDocumentVersion)
        return Problem{"splinelab", "version " + vIt->dump() + " is newer than this program reads (" +
                                        std::to_string(kDocumentVersion) + ")"};
    if (version < 1) return Problem{"splinelab", "version " + vIt->dump() + " does not exist (this program reads 1)"};

    if (const auto it = j.find("view"); it != j.end()) {
        Box2 view;
        if (auto prob = readView(*it, view)) return prob;
        doc.view = view;
    }

    const auto cIt = j.find("curves");
    if (cIt == j.end()) return Problem{"curves", "missing (an array of curves, possibly empty)"};
    if (!cIt->is_array()) return Problem{"curves", "expected an array of curves, got " + typeName(*cIt)};
    doc.curves.reserve(cIt->size());
    for (std::size_t i = 0; i < cIt->size(); ++i) {
        Curve c;
        if (auto prob = readCurve((*cIt)[i], at("curves", i), c)) return prob;
        doc.curves.push_back(std::move(c));
    }
    return std::nullopt;
}

LoadResult failed(std::string_view source, const std::string& placeAndMessage) {
    LoadResult r;
    r.error = std::string(source) + ": " + placeAndMessage;
    return r;
}

// Saving's helpers.
void appendNumber(std::string& out, double v) {
    // -0 as 0: JSON's "-0" is read as the integer 0 (nlohmann's rule, which the loader follows), so "-0" would load
    // as 0 and save as other bytes; the two are the same coordinate.
    if (v == 0) out += '0';
    else if (std::isfinite(v)) appendShortest(out, v);
    else out += "null";  // not representable in JSON; the loader refuses it, saveDocumentAtomic refuses earlier
}

void appendPoint(std::string& out, const Point& p, int dim) {
    out += '[';
    appendNumber(out, p.x);
    out += ", ";
    appendNumber(out, p.y);
    if (dim == 3) {
        out += ", ";
        appendNumber(out, p.z);
    }
    out += ']';
}

// ",\n     \"key\": [v, ...]" when there are values (knots, weights).
void appendNumbers(std::string& out, const char* key, const std::vector<double>& values) {
    if (values.empty()) return;
    out += ",\n     \"";
    out += key;
    out += "\": [";
    for (std::size_t k = 0; k < values.size(); ++k) {
        if (k) out += ", ";
        appendNumber(out, values[k]);
    }
    out += "]";
}

void appendString(std::string& out, const std::string& s) {
    // nlohmann escapes quotes, backslashes and control characters; invalid UTF-8 becomes U+FFFD.
    out += json(s).dump(-1, ' ', false, json::error_handler_t::replace);
}

std::optional<std::string> unsaveableProblem(const Document& doc) {
    if (doc.view && !(std::isfinite(doc.view->min.x) && std::isfinite(doc.view->min.y) && std::isfinite(doc.view->max.x) &&
                      std::isfinite(doc.view->max.y)))
        return "the view has a number that is not finite";
    for (std::size_t i = 0; i < doc.curves.size(); ++i) {
        const Curve& c = doc.curves[i];
        for (const Point& p : c.points)
            if (!isFinitePoint(p)) return "curve " + std::to_string(i) + " has a point that is not finite";
        for (const auto& t : c.tangents)
            if (t && !isFinitePoint(*t)) return "curve " + std::to_string(i) + " has a tangent that is not finite";
        for (const auto& t : c.endTangents)
            if (t && !isFinitePoint(*t)) return "curve " + std::to_string(i) + " has an end tangent that is not finite";
        for (const double u : c.knots)
            if (!std::isfinite(u)) return "curve " + std::to_string(i) + " has a knot that is not finite";
        for (const double w : c.weights)
            if (!std::isfinite(w)) return "curve " + std::to_string(i) + " has a weight that is not finite";
        if (!std::isfinite(c.alpha)) return "curve " + std::to_string(i) + " has an alpha that is not finite";
    }
    return std::nullopt;
}

}  // namespace

//-----------------------------------------------------------------------------
// [SECTION] Loading
//-----------------------------------------------------------------------------

LoadResult parseDocument(std::string_view text, std::string_view sourceName) {
    try {
        if (text.size() > kMaxDocumentBytes)
            return failed(sourceName, "the document is larger than 256 MiB");
        if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
            return failed(sourceName, "the file is empty (expected a splinelab JSON document)");
        BoundedJsonResult parsed = parseBoundedJson(text, kMaxJsonDepth, /*packPoints=*/true);
        if (!parsed.value) return failed(sourceName, parsed.error);
        Document doc;
        if (auto prob = readDocument(*parsed.value, doc))
            return failed(sourceName, prob->place.empty() ? prob->message : prob->place + ": " + prob->message);
        LoadResult r;
        r.document = std::move(doc);
        return r;
    } catch (const std::exception& e) {  // bad_alloc and the like: still a value
        return failed(sourceName, std::string("cannot load: ") + e.what());
    }
}

LoadResult loadDocument(const std::string& path) {
    try {
        std::error_code ec;
        const auto status = std::filesystem::status(path, ec);
        if (ec || !std::filesystem::exists(status)) return failed(path, "cannot open: no such file");
        if (std::filesystem::is_directory(status)) return failed(path, "cannot open: it is a folder, not a document");
        if (std::filesystem::is_regular_file(status)) {
            const auto size = std::filesystem::file_size(path, ec);
            if (!ec && size > kMaxDocumentBytes)
                return failed(path, "the file is " + std::to_string(size >> 20) + " MiB, larger than the 256 MiB a document may be");
        }
        std::FILE* f = std::fopen(path.c_str(), "rb");
        if (!f) return failed(path, std::string("cannot open: ") + std::strerror(errno));
        std::string text;
        if (std::error_code sizeError; std::filesystem::is_regular_file(status)) {
            const auto size = std::filesystem::file_size(path, sizeError);
            if (!sizeError) text.reserve(static_cast<std::size_t>(size) + 1);  // one allocation, not a doubling chain
        }
        char buf[1 << 16];
        std::size_t n = 0;
        while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
            text.append(buf, n);
            if (text.size() > kMaxDocumentBytes) {  // a pipe or a file that grew: stop reading early
                std::fclose(f);
                return failed(path, "the document is larger than 256 MiB");
            }
        }
        const bool readError = std::ferror(f) != 0;
        const int err = errno;
        std::fclose(f);
        if (readError) return failed(path, std::string("cannot read: ") + std::strerror(err));
        return parseDocument(text, path);
    } catch (const std::exception& e) {
        return failed(path, std::string("cannot load: ") + e.what());
    }
}

EditLoadResult loadDocumentOrStartNew(const std::string& path) {
    EditLoadResult r;
    try {
        std::error_code ec;
        const auto link = std::filesystem::symlink_status(path, ec);
        if (ec && ec != std::errc::no_such_file_or_directory) {
            r.loaded = failed(path, "cannot open: " + ec.message());
            return r;
        }
        if (std::filesystem::exists(link)) {  // something is there (a dangling link too): loading says what
            r.loaded = loadDocument(path);
            return r;
        }
        std::filesystem::path folder = std::filesystem::path(path).parent_path();
        if (folder.empty()) folder = ".";
        const auto fs = std::filesystem::status(folder, ec);
        if (ec || !std::filesystem::exists(fs)) {
            r.loaded = failed(path, "cannot start a new document: no folder " + folder.string());
            return r;
        }
        if (!std::filesystem::is_directory(fs)) {
            r.loaded = failed(path, "cannot start a new document: " + folder.string() + " is not a folder");
            return r;
        }
        r.loaded.document = Document{};
        r.isNew = true;
    } catch (const std::exception& e) {
        r.loaded = failed(path, std::string("cannot open: ") + e.what());
    }
    return r;
}

//-----------------------------------------------------------------------------
// [SECTION] Saving
//-----------------------------------------------------------------------------

std::string serializeDocument(const Document& doc) {
    std::string out;
    out += "{\n  \"splinelab\": ";
    out += std::to_string(kDocumentVersion);
    if (doc.view) {
        out += ",\n  \"view\": {\"min\": ";
        appendPoint(out, Point(doc.view->min, 0), 2);
        out += ", \"max\": ";
        appendPoint(out, Point(doc.view->max, 0), 2);
        out += "}";
    }
    out += ",\n  \"curves\": [";
    for (std::size_t i = 0; i < doc.curves.size(); ++i) {
        const Curve& c = doc.curves[i];
        const int dim = c.dim == 3 ? 3 : 2;
        out += i == 0 ? "\n" : ",\n";
        out += "    {";
        if (!c.name.empty()) {
            out += "\"name\": ";
            appendString(out, c.name);
            out += ", ";
        }
        out += "\"kind\": \"";
        out += kindName(c.kind);
        out += "\"";
        // The number-valued keys are written by the kind that owns them, defaults included.
        if (keyOwner("degree") == c.kind) out += ", \"degree\": " + std::to_string(c.degree);
        if (keyOwner("alpha") == c.kind) {
            out += ", \"alpha\": ";
            appendNumber(out, c.alpha);
        }
        if (kindFacts(c.kind).closable) out += c.closed ? ", \"closed\": true" : ", \"closed\": false";
        if (c.hidden) out += ", \"hidden\": true";
        out += ",\n     \"points\": [";
        for (std::size_t k = 0; k < c.points.size(); ++k) {
            if (k) out += ", ";
            appendPoint(out, c.points[k], dim);
        }
        out += "]";
        // All corners (or none) is written as nothing: documents from before the modes stay byte-identical.
        if (std::any_of(c.jointModes.begin(), c.jointModes.end(), [](JointMode m) { return m != JointMode::Corner; })) {
            out += ",\n     \"joints\": [";
            for (std::size_t k = 0; k < c.jointModes.size(); ++k) {
                if (k) out += ", ";
                out += '"';
                out += jointModeName(c.jointModes[k]);
                out += '"';
            }
            out += "]";
        }
        const bool anyTangent = std::any_of(c.tangents.begin(), c.tangents.end(), [](const auto& t) { return t.has_value(); });
        if (anyTangent) {
            out += ",\n     \"tangents\": [";
            for (std::size_t k = 0; k < c.tangents.size(); ++k) {
                if (k) out += ", ";
                if (c.tangents[k]) appendPoint(out, *c.tangents[k], dim);
                else out += "null";
            }
            out += "]";
        }
        appendNumbers(out, "knots", c.knots);
        appendNumbers(out, "weights", c.weights);
        if (c.endTangents[0] || c.endTangents[1]) {
            out += ",\n     \"end_tangents\": [";
            for (std::size_t e = 0; e < 2; ++e) {
                if (e) out += ", ";
                if (c.endTangents[e]) appendPoint(out, *c.endTangents[e], dim);
                else out += "null";
            }
            out += "]";
        }
        out += "}";
    }
    out += doc.curves.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return out;
}

SaveResult saveDocumentAtomic(const Document& doc, const std::string& path) {
    SaveResult r;
    try {
        if (auto prob = unsaveableProblem(doc)) {
            r.error = "cannot save " + path + ": " + *prob;
            return r;
        }
        const WriteResult w = writeFileAtomic(path, serializeDocument(doc));
        r.ok = w.ok;
        r.error = w.error;
    } catch (const std::exception& e) {
        r.error = "cannot save " + path + ": " + e.what();
    }
    return r;
}

//-----------------------------------------------------------------------------
// [SECTION] The effective view
//-----------------------------------------------------------------------------

// All points fitted with a margin of 10% of the larger extent on every side. A document whose points are
// all on one spot gets a square of half-width max(1, 1e-3 |coordinate|) around it (the relative part keeps
// the box non-empty in floating point far from the origin); one with no points at all gets [-1, 1]^2.
Box2 effectiveView(const Document& doc) {
    if (doc.view) return *doc.view;
    glm::dvec2 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    bool any = false;
    for (const Curve& c : doc.curves)
        for (const Point& p : c.points) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
            lo = glm::min(lo, glm::dvec2(p.x, p.y));
            hi = glm::max(hi, glm::dvec2(p.x, p.y));
            any = true;
        }
    if (!any) return Box2{{-1, -1}, {1, 1}};
    const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
    double margin = 0.1 * extent;
    if (!(extent > 0)) {
        const double magnitude = std::max({std::abs(lo.x), std::abs(lo.y), std::abs(hi.x), std::abs(hi.y)});
        margin = std::max(1.0, 1e-3 * magnitude);
    }
    return Box2{lo - margin, hi + margin};
}

std::optional<std::string> documentRangeProblem(const Curve& c) {
    auto place = [](const char* what, size_t i) { return std::string(what) + "[" + std::to_string(i) + "]: "; };
    auto beyond = [](const Point& p) -> std::optional<double> {
        for (int a = 0; a < 3; ++a)
            if (std::abs(p[a]) > kMaxCoordinate) return p[a];
        return std::nullopt;
    };
    for (size_t i = 0; i < c.points.size(); ++i)
        if (auto v = beyond(c.points[i])) return place("points", i) + outOfRange(*v, "coordinates", false);
    for (size_t i = 0; i < c.tangents.size(); ++i)
        if (auto v = c.tangents[i] ? beyond(*c.tangents[i]) : std::nullopt) return place("tangents", i) + outOfRange(*v, "coordinates", false);
    for (size_t i = 0; i < c.endTangents.size(); ++i)
        if (auto v = c.endTangents[i] ? beyond(*c.endTangents[i]) : std::nullopt)
            return place("end_tangents", i) + outOfRange(*v, "coordinates", false);
    for (size_t i = 0; i < c.knots.size(); ++i)
        if (std::abs(c.knots[i]) > kMaxCoordinate) return place("knots", i) + outOfRange(c.knots[i], "knots", false);
    for (size_t i = 0; i < c.weights.size(); ++i)
        if (std::abs(c.weights[i]) > kMaxCoordinate || std::abs(c.weights[i]) < kMinWeight)
            return place("weights", i) + outOfRange(c.weights[i], "weights", true);
    return std::nullopt;
}

std::optional<size_t> findCurve(const Document& doc, std::string_view which) {
    for (size_t i = 0; i < doc.curves.size(); ++i)
        if (doc.curves[i].name == which) return i;
    size_t index = 0;
    const auto [end, ec] = std::from_chars(which.data(), which.data() + which.size(), index);
    if (ec == std::errc() && end == which.data() + which.size() && index < doc.curves.size()) return index;
    return std::nullopt;
}

namespace {

bool allDigits(std::string_view s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
}

}  // namespace

std::string pointPickFormError(std::string_view text) {
    const size_t colon = text.rfind(':');
    if (colon == std::string_view::npos || colon == 0 || !allDigits(text.substr(colon + 1)))
        return "expected CURVE:POINT (a curve's name or index, then a point's index from 0, e.g. 0:6), got '" +
               printableInMessage(text) + "'";
    return {};
}

PointPick pickPoint(const Document& doc, std::string_view text) {
    PointPick pick;
    if (std::string e = pointPickFormError(text); !e.empty()) {
        pick.error = std::move(e);
        return pick;
    }
    const size_t colon = text.rfind(':');
    const std::string_view curveText = text.substr(0, colon), pointText = text.substr(colon + 1);
    const std::optional<size_t> curve = findCurve(doc, curveText);
    const size_t n = doc.curves.size();
    if (!curve) {
        pick.error = "no curve has the name '" + printableInMessage(curveText) + "'" +
                     (n == 0 ? std::string(", and the document has no curves")
                             : ", and it is not an index from 0 to " + std::to_string(n - 1));
        return pick;
    }
    const Curve& c = doc.curves[*curve];
    size_t point = 0;
    const auto [end, ec] = std::from_chars(pointText.data(), pointText.data() + pointText.size(), point);
    if (ec != std::errc() || end != pointText.data() + pointText.size() || point >= c.points.size()) {
        pick.error = "curve " + std::to_string(*curve) + " ('" + printableInMessage(c.name) + "') has " +
                     std::to_string(c.points.size()) + " points: " + printableInMessage(pointText) +
                     (c.points.empty() ? std::string(" is not one of them")
                                       : " is not an index from 0 to " + std::to_string(c.points.size() - 1));
        return pick;
    }
    pick.curve = *curve;
    pick.point = point;
    return pick;
}

}  // namespace splinelab
