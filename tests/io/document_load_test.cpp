// Loading documents: every message of the loader with its place, and what a valid document builds.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include "io/document.hpp"
#include "io_test_support.hpp"

using namespace splinelab;
using namespace splinelab::iotest;

namespace {

// A document of version 1 around the given curves array text.
std::string docWith(const std::string& curves) { return "{\"splinelab\": 1, \"curves\": [" + curves + "]}"; }
std::string oneCurve(const std::string& members) { return docWith("{" + members + "}"); }

struct BadDocument {
    const char* name;
    std::string text;
    std::string expected;  // the message starts with this (source, place, and the beginning of the message)
};

std::vector<BadDocument> badDocuments() {
    const std::string bspline = "\"kind\": \"bspline\", \"points\": [[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]]";
    const std::string natural = "\"kind\": \"natural-cubic\", \"points\": [[0, 0], [1, 1], [2, 0]]";
    const std::string kinds = "bezier, bezier-spline, hermite, quadratic, parabola, polynomial, bspline, natural-cubic, catmull-rom";
    return {
        // The file and the JSON
        {"Empty", "", "doc.json: the file is empty (expected a splinelab JSON document)"},
        {"OnlyWhitespace", " \n\t\r\n", "doc.json: the file is empty"},
        {"NotJson", "{\"splinelab\": 1,\n \"curves\": [}", "doc.json: line 2, column 13: not valid JSON: syntax error"},
        {"NotJsonAtAll", "hello", "doc.json: line 1, column 1: not valid JSON"},
        {"TrailingComma", "{\"splinelab\": 1, \"curves\": [],}", "doc.json: line 1, column 31: not valid JSON"},
        {"Comment", "// doc\n{\"splinelab\": 1, \"curves\": []}", "doc.json: line 1, column 1: not valid JSON"},
        {"TrailingText", "{\"splinelab\": 1, \"curves\": []} x", "doc.json: line 1, column 32: not valid JSON"},
        {"Truncated", "{\"splinelab\": 1, \"curves\": [", "doc.json: line 1, column 29: not valid JSON"},
        {"InvalidUtf8", oneCurve("\"name\": \"\xff\", \"kind\": \"bezier\", \"points\": [[0, 0], [1, 1]]"),
         "doc.json: line 1, column 39: not valid JSON"},
        {"DeepNesting", std::string(100000, '['), "doc.json: line 1, column 65: nested deeper than 64 levels"},
        {"DeepNestingInUnknownKey", "{\"splinelab\": 1, \"curves\": [], \"x\": " + std::string(70, '[') + std::string(70, ']') + "}",
         "doc.json: line 1, column 100: nested deeper than 64 levels"},
        {"DuplicateKey", oneCurve("\"kind\": \"bezier\", \"points\": [[0, 0], [1, 1]], \"points\": [[0, 0], [1, 1]]"),
         "doc.json: curves[0]: duplicate key \"points\""},
        {"TopLevelArray", "[]", "doc.json: expected a splinelab document (a JSON object with \"splinelab\" and \"curves\"), got an array"},
        {"TopLevelString", "\"splinelab\"", "doc.json: expected a splinelab document"},
        // The version
        {"MissingVersion", "{\"curves\": []}", "doc.json: splinelab: missing (the format version, 1;"},
        {"VersionString", "{\"splinelab\": \"1\", \"curves\": []}", "doc.json: splinelab: expected the format version as a whole number (1), got a string"},
        {"VersionFraction", "{\"splinelab\": 1.5, \"curves\": []}", "doc.json: splinelab: expected the format version as a whole number (1), got 1.5"},
        {"VersionNewer", "{\"splinelab\": 2, \"curves\": []}", "doc.json: splinelab: version 2 is newer than this program reads (1)"},
        {"VersionZero", "{\"splinelab\": 0, \"curves\": []}", "doc.json: splinelab: version 0 does not exist (this program reads 1)"},
        // The curves array
        {"MissingCurves", "{\"splinelab\": 1}", "doc.json: curves: missing (an array of curves, possibly empty)"},
        {"CurvesObject", "{\"splinelab\": 1, \"curves\": {}}", "doc.json: curves: expected an array of curves, got an object"},
        {"CurveNotObject", docWith("{\"kind\": \"bezier\", \"points\": [[0, 0], [1, 1]]}, 7"),
         "doc.json: curves[1]: expected a curve (an object), got a number"},
        // Kind and name
        {"MissingKind", oneCurve("\"points\": [[0, 0], [1, 1]]"), "doc.json: curves[0].kind: missing (one of " + kinds + ")"},
        {"KindNotString", oneCurve("\"kind\": 3, \"points\": [[0, 0], [1, 1]]"),
         "doc.json: curves[0].kind: expected a string (one of " + kinds + "), got a number"},
        {"UnknownKind", oneCurve("\"kind\": \"spline\", \"points\": [[0, 0], [1, 1]]"),
         "doc.json: curves[0].kind: unknown kind \"spline\" (expected one of " + kinds + ")"},
        {"KindWrongCase", oneCurve("\"kind\": \"Bezier\", \"points\": [[0, 0], [1, 1]]"), "doc.json: curves[0].kind: unknown kind \"Bezier\""},
        {"NameNotString", oneCurve("\"name\": 5, \"kind\": \"bezier\", \"points\": [[0, 0], [1, 1]]"),
         "doc.json: curves[0].name: expected a string, got a number"},
        // Points
        {"MissingPoints", oneCurve("\"kind\": \"bezier\""), "doc.json: curves[0].points: missing"},
        {"PointsNotArray", oneCurve("\"kind\": \"bezier\", \"points\": \"0 0 1 1\""),
         "doc.json: curves[0].points: expected an array of points, got a string"},
        {"PointOneNumber",
         docWith("{\"kind\": \"bezier\", \"points\": [[0, 0], [1, 1]]}, {\"kind\": \"bezier\", \"points\": [[0, 0], [1, 1]]},"
                 "{\"kind\": \"bezier\", \"points\": [[0, 0], [1], [2, 2]]}"),
         "doc.json: curves[2].points[1]: expected 2 or 3 numbers, got 1 number"},
        {"PointFourNumbers", oneCurve("\"kind\": \"bezier\", \"points\": [[0, 0, 0, 0], [1, 1]]"),
         "doc.json: curves[0].points[0]: expected 2 or 3 numbers, got 4 numbers"},
        {"PointEmpty", oneCurve("\"kind\": \"bezier\", \"points\": [[], [1, 1]]"), "doc.json: curves[0].points[0]: expected 2 or 3 numbers, got 0 numbers"},
        {"PointObject", oneCurve("\"kind\": \"bezier\", \"points\": [{\"x\": 0, \"y\": 0}, [1, 1]]"),
         "doc.json: curves[0].points[0]: expected 2 or 3 numbers, got an object"},
        {"CoordinateString", oneCurve("\"kind\": \"bezier\", \"points\": [[0, 0], [1, \"1\"]]"),
         "doc.json: curves[0].points[1][1]: expected a number, got a string"},
        {"CoordinateNull", oneCurve("\"kind\": \"bezier\", \"points\": [[0, null], [1, 1]]"),
         "doc.json: curves[0].points[0][1]: expected a number, got null"},
        {"CoordinateBool", oneCurve("\"kind\": \"bezier\", \"points\": [[true, 0], [1, 1]]"),
         "doc.json: curves[0].points[0][0]: expected a number, got a boolean"},
        {"CoordinateOverflows", "{\"splinelab\": 1, \"curves\": [{\"kind\": \"bezier\",\n \"points\": [[0, 0], [1e999, 1]]}]}",
         "doc.json: curves[0].points[1][0]: 1e999 is out of range for a number (line 2, column 22)"},
        {"CoordinateOverflowsNegative", oneCurve("\"kind\": \"bezier\", \"points\": [[0, -1e400], [1, 1]]"),
         "doc.json: curves[0].points[0][1]: -1e400 is out of range for a number"},
        {"CoordinateTooLarge", oneCurve("\"kind\": \"bezier\", \"points\": [[0, 1e200], [1, 1]]"),
         "doc.json: curves[0].points[0][1]: 1e+200 is out of range (coordinates are limited to 1e100 in magnitude)"},
        {"MixedDimensions", oneCurve("\"kind\": \"bezier\", \"points\": [[0, 0], [1, 1], [2, 2, 2]]"),
         "doc.json: curves[0].points[2]: 3D point in a curve whose first point is 2D"},
        {"MixedDimensions3Then2", oneCurve("\"kind\": \"polynomial\", \"points\": [[0, 0, 1], [1, 1]]"),
         "doc.json: curves[0].points[1]: 2D point in a curve whose first point is 3D"},
        // Counts per kind
        {"BezierOnePoint", oneCurve("\"kind\": \"bezier\", \"points\": [[0, 0]]"),
         "doc.json: curves[0].points: a bezier needs at least 2 control points, got 1"},
        {"BezierNoPoints", oneCurve("\"kind\": \"bezier\", \"points\": []"), "doc.json: curves[0].points: a bezier needs at least 2 control points, got 0"},
        {"BezierSpline5", oneCurve("\"kind\": \"bezier-spline\", \"points\": [[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]]"),
         "doc.json: curves[0].points: a bezier-spline needs 3k+1 points (4, 7, 10, ...), got 5"},
        {"BezierSpline1", oneCurve("\"kind\": \"bezier-spline\", \"points\": [[0, 0]]"), "doc.json: curves[0].points: a bezier-spline needs 3k+1 points"},
        {"HermiteOneKnot", oneCurve("\"kind\": \"hermite\", \"points\": [[0, 0]]"),
         "doc.json: curves[0].points: a hermite curve needs at least 2 knots, got 1"},
        {"QuadraticFour", oneCurve("\"kind\": \"quadratic\", \"points\": [[0, 0], [1, 1], [2, 0], [3, 3]]"),
         "doc.json: curves[0].points: a quadratic needs exactly 3 points, got 4"},
        {"ParabolaTwo", oneCurve("\"kind\": \"parabola\", \"points\": [[0, 0], [1, 1]]"), "doc.json: curves[0].points: a parabola needs exactly 3 points, got 2"},
        {"PolynomialOne", oneCurve("\"kind\": \"polynomial\", \"points\": [[0, 0]]"), "doc.json: curves[0].points: a polynomial needs at least 2 knots, got 1"},
        // Parabola
        {"Parabola3D", oneCurve("\"kind\": \"parabola\", \"points\": [[0, 0, 0], [1, 1, 0], [2, 0, 0]]"),
         "doc.json: curves[0].points: a parabola y = f(x) is 2D; its points need 2 numbers, not 3"},
        {"ParabolaEqualX", oneCurve("\"kind\": \"parabola\", \"points\": [[1, 0], [2, 1], [1, 3]]"),
         "doc.json: curves[0].points[2]: a parabola needs 3 distinct x; points[0] and points[2] both have x = 1"},
        {"ParabolaEqualXNegativeZero", oneCurve("\"kind\": \"parabola\", \"points\": [[0, 0], [-0.0, 1], [1, 3]]"),
         "doc.json: curves[0].points[1]: a parabola needs 3 distinct x; points[0] and points[1] both have x = 0"},
        // Flags
        {"ClosedNotBool", oneCurve("\"kind\": \"hermite\", \"points\": [[0, 0], [1, 1]], \"closed\": \"yes\""),
         "doc.json: curves[0].closed: expected true or false, got a string"},
        {"ClosedBezier", oneCurve("\"kind\": \"bezier\", \"points\": [[0, 0], [1, 1]], \"closed\": true"),
         "doc.json: curves[0].closed: only hermite, bspline, natural-cubic and catmull-rom curves can be closed (this one is bezier)"},
        {"HiddenNotBool", oneCurve("\"kind\": \"bezier\", \"points\": [[0, 0], [1, 1]], \"hidden\": 1"),
         "doc.json: curves[0].hidden: expected true or false, got a number"},
        // Tangents
        {"TangentsOnBezier", oneCurve("\"kind\": \"bezier\", \"points\": [[0, 0], [1, 1]], \"tangents\": [[1, 0], [1, 0]]"),
         "doc.json: curves[0].tangents: only hermite curves have tangents (this one is bezier)"},
        {"TangentsNotArray", oneCurve("\"kind\": \"hermite\", \"points\": [[0, 0], [1, 1]], \"tangents\": {}"),
         "doc.json: curves[0].tangents: expected an array with one tangent (or null) per knot, got an object"},
        {"TangentsCount", oneCurve("\"kind\": \"hermite\", \"points\": [[0, 0], [1, 1], [2, 0]], \"tangents\": [[1, 0], null]"),
         "doc.json: curves[0].tangents: expected 3 entries (one per knot, null for the default), got 2"},
        {"TangentDimension", oneCurve("\"kind\": \"hermite\", \"points\": [[0, 0], [1, 1]], \"tangents\": [null, [1, 0, 0]]"),
         "doc.json: curves[0].tangents[1]: expected 2 numbers (the curve is 2D), got 3"},
        {"TangentDimension3D", oneCurve("\"kind\": \"hermite\", \"points\": [[0, 0, 0], [1, 1, 1]], \"tangents\": [[1, 0], null]"),
         "doc.json: curves[0].tangents[0]: expected 3 numbers (the curve is 3D), got 2"},
        {"TangentMalformed", oneCurve("\"kind\": \"hermite\", \"points\": [[0, 0], [1, 1]], \"tangents\": [[1], null]"),
         "doc.json: curves[0].tangents[0]: expected 2 or 3 numbers, got 1 number"},
        {"TangentNotNumber", oneCurve("\"kind\": \"hermite\", \"points\": [[0, 0], [1, 1]], \"tangents\": [[1, \"0\"], null]"),
         "doc.json: curves[0].tangents[0][1]: expected a number, got a string"},
        {"TangentOverflows", oneCurve("\"kind\": \"hermite\", \"points\": [[0, 0], [1, 1]], \"tangents\": [null, [1e999, 0]]"),
         "doc.json: curves[0].tangents[1][0]: 1e999 is out of range for a number"},
        // Joint modes (bezier-spline)
        {"JointsOnHermite", oneCurve("\"kind\": \"hermite\", \"points\": [[0, 0], [1, 1]], \"joints\": [\"smooth\", \"smooth\"]"),
         "doc.json: curves[0].joints: only bezier-spline curves have joint modes (this one is hermite)"},
        {"JointsNotArray", oneCurve("\"kind\": \"bezier-spline\", \"points\": [[0, 0], [1, 1], [2, 1], [3, 0]], \"joints\": \"smooth\""),
         "doc.json: curves[0].joints: expected an array of joint modes (corner, smooth, symmetric, auto), got a string"},
        {"JointsCount", oneCurve("\"kind\": \"bezier-spline\", \"points\": [[0, 0], [1, 1], [2, 1], [3, 0], [4, 1], [5, 1], [6, 0]], "
                                 "\"joints\": [\"corner\", \"smooth\"]"),
         "doc.json: curves[0].joints: expected 3 modes (one per joint: k + 1 for 2 patches), got 2"},
        {"JointModeUnknown", oneCurve("\"kind\": \"bezier-spline\", \"points\": [[0, 0], [1, 1], [2, 1], [3, 0]], \"joints\": [\"corner\", \"smoth\"]"),
         "doc.json: curves[0].joints[1]: unknown joint mode \"smoth\" (expected one of corner, smooth, symmetric, auto)"},
        {"JointModeNotString", oneCurve("\"kind\": \"bezier-spline\", \"points\": [[0, 0], [1, 1], [2, 1], [3, 0]], \"joints\": [1, null]"),
         "doc.json: curves[0].joints[0]: expected a joint mode (one of corner, smooth, symmetric, auto), got a number"},
        // View
        {"ViewNotObject", "{\"splinelab\": 1, \"view\": [0, 0, 1, 1], \"curves\": []}",
         "doc.json: view: expected an object {\"min\": [x, y], \"max\": [x, y]}, got an array"},
        {"ViewMissingMin", "{\"splinelab\": 1, \"view\": {\"max\": [1, 1]}, \"curves\": []}", "doc.json: view.min: missing (expected [x, y])"},
        {"ViewMissingMax", "{\"splinelab\": 1, \"view\": {\"min\": [1, 1]}, \"curves\": []}", "doc.json: view.max: missing (expected [x, y])"},
        {"ViewThreeNumbers", "{\"splinelab\": 1, \"view\": {\"min\": [0, 0], \"max\": [1, 1, 1]}, \"curves\": []}",
         "doc.json: view.max: expected 2 numbers [x, y], got 3 numbers"},
        {"ViewString", "{\"splinelab\": 1, \"view\": {\"min\": [0, \"0\"], \"max\": [1, 1]}, \"curves\": []}",
         "doc.json: view.min[1]: expected a number, got a string"},
        {"ViewInvertedX", "{\"splinelab\": 1, \"view\": {\"min\": [10, 0], \"max\": [0, 10]}, \"curves\": []}",
         "doc.json: view: min must be below and left of max (y up), got min [10, 0] and max [0, 10]"},
        {"ViewInvertedY", "{\"splinelab\": 1, \"view\": {\"min\": [0, 10], \"max\": [10, 0]}, \"curves\": []}",
         "doc.json: view: min must be below and left of max (y up)"},
        {"ViewEmpty", "{\"splinelab\": 1, \"view\": {\"min\": [0, 5], \"max\": [10, 5]}, \"curves\": []}",
         "doc.json: view: min must be below and left of max (y up), got min [0, 5] and max [10, 5]"},
        {"ViewOverflow", "{\"splinelab\": 1, \"view\": {\"min\": [0, 0], \"max\": [1e999, 1]}, \"curves\": []}",
         "doc.json: view.max[0]: 1e999 is out of range for a number"},
        // The spline families (issue 12): bspline's degree, knots and weights
        {"DegreeFraction", oneCurve(bspline + ", \"degree\": 2.5"), "doc.json: curves[0].degree: expected an integer from 1 to 20, got 2.5"},
        {"DegreeZero", oneCurve(bspline + ", \"degree\": 0"), "doc.json: curves[0].degree: expected an integer from 1 to 20, got 0"},
        {"DegreeNegative", oneCurve(bspline + ", \"degree\": -3"), "doc.json: curves[0].degree: expected an integer from 1 to 20, got -3"},
        {"DegreeTooHigh", oneCurve(bspline + ", \"degree\": 21"), "doc.json: curves[0].degree: expected an integer from 1 to 20, got 21"},
        {"DegreeHuge", oneCurve(bspline + ", \"degree\": 1e300"), "doc.json: curves[0].degree: expected an integer from 1 to 20, got 1e+300"},
        {"DegreeString", oneCurve(bspline + ", \"degree\": \"3\""), "doc.json: curves[0].degree: expected an integer from 1 to 20, got a string"},
        {"BSplineOnePoint", oneCurve("\"kind\": \"bspline\", \"points\": [[0, 0]]"),
         "doc.json: curves[0].points: a bspline needs at least 2 control points (degree + 1), got 1"},
        {"BSplineTooFewForDegree", oneCurve("\"kind\": \"bspline\", \"points\": [[0, 0], [1, 1], [2, 0]]"),
         "doc.json: curves[0].points: a bspline of degree 3 needs at least 4 control points (degree + 1), got 3"},
        {"BSplineTooFewForDegree5", oneCurve(bspline + ", \"degree\": 5"),
         "doc.json: curves[0].points: a bspline of degree 5 needs at least 6 control points (degree + 1), got 5"},
        {"KnotsWrongLength", oneCurve(bspline + ", \"knots\": [0, 0, 0, 0, 1, 2, 2, 2]"),
         "doc.json: curves[0].knots: expected 9 values (points + degree + 1), got 8"},
        {"KnotsDecrease", oneCurve(bspline + ", \"knots\": [0, 0, 0, 1, 0.5, 2, 2, 2, 2]"),
         "doc.json: curves[0].knots[4]: decreases: 0.5 after 1 (knots are non-decreasing)"},
        {"KnotOverflows", oneCurve(bspline + ", \"knots\": [0, 0, 0, 0, 1e999, 2, 2, 2, 2]"),
         "doc.json: curves[0].knots[4]: 1e999 is out of range for a number"},
        {"KnotTooLarge", oneCurve(bspline + ", \"knots\": [0, 0, 0, 0, 1, 2, 2, 2, 1e101]"),
         "doc.json: curves[0].knots[8]: 1e+101 is out of range (knots are limited to 1e100 in magnitude)"},
        {"KnotString", oneCurve(bspline + ", \"knots\": [0, 0, 0, 0, \"1\", 2, 2, 2, 2]"),
         "doc.json: curves[0].knots[4]: expected a number, got a string"},
        {"KnotsNotArray", oneCurve(bspline + ", \"knots\": 3"), "doc.json: curves[0].knots: expected an array of knots, got a number"},
        {"KnotsEmpty", oneCurve(bspline + ", \"knots\": []"),
         "doc.json: curves[0].knots: an empty array; leave \"knots\" out for the clamped uniform default"},
        {"KnotsEndRepeatedFiveTimes", oneCurve(bspline + ", \"knots\": [0, 0, 0, 0, 1, 1, 1, 1, 1]"),
         "doc.json: curves[0].knots[4]: the end value 1 is repeated 5 times; at most degree + 1 (4)"},
        {"KnotsInteriorTooRepeated", oneCurve(bspline + ", \"degree\": 2, \"knots\": [0, 0, 0, 1, 1, 1, 3, 3]"),
         "doc.json: curves[0].knots[3]: the interior knot 1 is repeated 3 times; at most the degree (2)"},
        {"KnotsEndTooRepeated", oneCurve(bspline + ", \"degree\": 1, \"knots\": [0, 0, 0, 1, 2, 3, 3]"),
         "doc.json: curves[0].knots[0]: the end value 0 is repeated 3 times; at most degree + 1 (2)"},
        {"KnotsEmptyDomain", oneCurve(bspline + ", \"degree\": 1, \"knots\": [0, 1, 1, 1, 1, 1, 2]"),
         "doc.json: curves[0].knots: the domain [knots[1], knots[5]] is empty: both are 1"},
        {"KnotsOnClosed", oneCurve(bspline + ", \"closed\": true, \"knots\": [0, 0, 0, 0, 1, 2, 2, 2, 2]"),
         "doc.json: curves[0].knots: a closed bspline is periodic uniform: knots are not allowed"},
        {"WeightZero", oneCurve(bspline + ", \"weights\": [1, 1, 0, 1, 1]"), "doc.json: curves[0].weights[2]: expected a positive weight, got 0"},
        {"WeightNegative", oneCurve(bspline + ", \"weights\": [1, -0.5, 1, 1, 1]"),
         "doc.json: curves[0].weights[1]: expected a positive weight, got -0.5"},
        {"WeightsCount", oneCurve(bspline + ", \"weights\": [1, 1, 1]"),
         "doc.json: curves[0].weights: expected one per control point (5), got 3"},
        {"WeightTooSmall", oneCurve(bspline + ", \"weights\": [1, 1, 1e-200, 1, 1]"),
         "doc.json: curves[0].weights[2]: 1e-200 is out of range (weights are limited to 1e-100 .. 1e100 in magnitude)"},
        {"WeightNull", oneCurve(bspline + ", \"weights\": [1, 1, null, 1, 1]"), "doc.json: curves[0].weights[2]: expected a number, got null"},
        {"WeightsEmpty", oneCurve(bspline + ", \"weights\": []"),
         "doc.json: curves[0].weights: an empty array; leave \"weights\" out for a non-rational bspline"},
        // catmull-rom's alpha, natural-cubic's end tangents, closed families
        {"AlphaAboveOne", oneCurve("\"kind\": \"catmull-rom\", \"points\": [[0, 0], [1, 1]], \"alpha\": 1.5"),
         "doc.json: curves[0].alpha: expected a number in [0, 1] (0 uniform, 0.5 centripetal, 1 chordal), got 1.5"},
        {"AlphaNegative", oneCurve("\"kind\": \"catmull-rom\", \"points\": [[0, 0], [1, 1]], \"alpha\": -0.25"),
         "doc.json: curves[0].alpha: expected a number in [0, 1] (0 uniform, 0.5 centripetal, 1 chordal), got -0.25"},
        {"AlphaString", oneCurve("\"kind\": \"catmull-rom\", \"points\": [[0, 0], [1, 1]], \"alpha\": \"centripetal\""),
         "doc.json: curves[0].alpha: expected a number in [0, 1] (0 uniform, 0.5 centripetal, 1 chordal), got a string"},
        {"CatmullRomOneKnot", oneCurve("\"kind\": \"catmull-rom\", \"points\": [[0, 0]]"),
         "doc.json: curves[0].points: a catmull-rom needs at least 2 knots, got 1"},
        {"CatmullRomClosedTwo", oneCurve("\"kind\": \"catmull-rom\", \"points\": [[0, 0], [1, 1]], \"closed\": true"),
         "doc.json: curves[0].points: a closed catmull-rom needs at least 3 knots, got 2"},
        {"NaturalCubicOneKnot", oneCurve("\"kind\": \"natural-cubic\", \"points\": [[0, 0]]"),
         "doc.json: curves[0].points: a natural-cubic needs at least 2 knots, got 1"},
        {"NaturalCubicClosedTwo", oneCurve("\"kind\": \"natural-cubic\", \"points\": [[0, 0], [1, 1]], \"closed\": true"),
         "doc.json: curves[0].points: a closed natural-cubic needs at least 3 knots, got 2"},
        {"EndTangentsNotPair", oneCurve(natural + ", \"end_tangents\": [[1, 0]]"),
         "doc.json: curves[0].end_tangents: expected a pair [start, end], each [x, y(, z)] or null, got 1 entry"},
        {"EndTangentsObject", oneCurve(natural + ", \"end_tangents\": {}"),
         "doc.json: curves[0].end_tangents: expected a pair [start, end], each [x, y(, z)] or null, got an object"},
        {"EndTangentDimension", oneCurve(natural + ", \"end_tangents\": [null, [1, 0, 0]]"),
         "doc.json: curves[0].end_tangents[1]: expected 2 numbers (the curve is 2D), got 3"},
        {"EndTangentMalformed", oneCurve(natural + ", \"end_tangents\": [[1, \"0\"], null]"),
         "doc.json: curves[0].end_tangents[0][1]: expected a number, got a string"},
        {"EndTangentsOnClosed", oneCurve(natural + ", \"closed\": true, \"end_tangents\": [[1, 0], null]"),
         "doc.json: curves[0].end_tangents: a closed natural-cubic has no ends"},
        // Keys on a kind that does not take them
        {"DegreeOnHermite", oneCurve("\"kind\": \"hermite\", \"points\": [[0, 0], [1, 1]], \"degree\": 3"),
         "doc.json: curves[0].degree: only bspline curves have a degree (this one is hermite)"},
        {"KnotsOnBezier", oneCurve("\"kind\": \"bezier\", \"points\": [[0, 0], [1, 1]], \"knots\": [0, 0, 1, 1]"),
         "doc.json: curves[0].knots: only bspline curves have knots (this one is bezier)"},
        {"WeightsOnNaturalCubic", oneCurve(natural + ", \"weights\": [1, 1, 1]"),
         "doc.json: curves[0].weights: only bspline curves have weights (this one is natural-cubic)"},
        {"AlphaOnBSpline", oneCurve(bspline + ", \"alpha\": 0.5"), "doc.json: curves[0].alpha: only catmull-rom curves have alpha (this one is bspline)"},
        {"EndTangentsOnCatmullRom", oneCurve("\"kind\": \"catmull-rom\", \"points\": [[0, 0], [1, 1]], \"end_tangents\": [null, null]"),
         "doc.json: curves[0].end_tangents: only natural-cubic curves have end tangents (this one is catmull-rom)"},
        {"TangentsOnCatmullRom", oneCurve("\"kind\": \"catmull-rom\", \"points\": [[0, 0], [1, 1]], \"tangents\": [null, null]"),
         "doc.json: curves[0].tangents: only hermite curves have tangents (this one is catmull-rom)"},
        {"ClosedQuadratic", oneCurve("\"kind\": \"quadratic\", \"points\": [[0, 0], [1, 1], [2, 0]], \"closed\": true"),
         "doc.json: curves[0].closed: only hermite, bspline, natural-cubic and catmull-rom curves can be closed (this one is quadratic)"},
        // The first problem is the one reported: a later curve's problem does not hide an earlier one.
        {"FirstProblemWins", docWith("{\"kind\": \"quadratic\", \"points\": [[0, 0], [1, 1]]}, {\"kind\": \"nope\", \"points\": []}"),
         "doc.json: curves[0].points: a quadratic needs exactly 3 points, got 2"},
    };
}

class LoaderMessage : public ::testing::TestWithParam<BadDocument> {};

TEST_P(LoaderMessage, NamesTheProblemAndItsPlace) {
    const BadDocument& bad = GetParam();
    const LoadResult r = parseDocument(bad.text, "doc.json");
    EXPECT_FALSE(r.document.has_value());
    EXPECT_EQ(r.error.substr(0, bad.expected.size()), bad.expected) << "full message: " << r.error;
    EXPECT_EQ(r.error.find('\n'), std::string::npos) << "one line: " << r.error;
}

INSTANTIATE_TEST_SUITE_P(EveryMessage, LoaderMessage, ::testing::ValuesIn(badDocuments()),
                         [](const ::testing::TestParamInfo<BadDocument>& info) { return std::string(info.param.name); });

TEST(LoadDocument, ParabolaWhoseCoefficientsOverflowIsRefusedByTheCurveCheck) {
    // Distinct x, but so close that a2 = O(1 / dx^2) overflows: the curve layer's check names the curve.
    const LoadResult r = parseDocument(oneCurve("\"kind\": \"parabola\", \"points\": [[0, 0], [1e-300, 1], [2e-300, 0]]"), "doc.json");
    EXPECT_FALSE(r.document);
    EXPECT_EQ(r.error.rfind("doc.json: curves[0]: ", 0), 0u) << r.error;
}

TEST(LoadDocument, MissingFile) {
    ScratchDir dir;
    const std::string path = (dir / "absent.json").string();
    const LoadResult r = loadDocument(path);
    EXPECT_FALSE(r.document);
    EXPECT_EQ(r.error, path + ": cannot open: no such file");
}

TEST(LoadDocument, Folder) {
    ScratchDir dir;
    const LoadResult r = loadDocument(dir.path().string());
    EXPECT_FALSE(r.document);
    EXPECT_EQ(r.error, dir.path().string() + ": cannot open: it is a folder, not a document");
}

TEST(LoadDocument, FileOver256MiBIsRefusedBeforeReading) {
    ScratchDir dir;
    const auto path = dir / "huge.json";
    const int fd = ::open(path.c_str(), O_CREAT | O_WRONLY, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::ftruncate(fd, (257LL << 20)), 0);  // sparse: takes no space
    ::close(fd);
    const LoadResult r = loadDocument(path.string());
    EXPECT_FALSE(r.document);
    EXPECT_EQ(r.error, path.string() + ": the file is 257 MiB, larger than the 256 MiB a document may be");
}

TEST(LoadDocument, UsesThePathAsTheSource) {
    ScratchDir dir;
    const auto path = dir / "bad.json";
    writeText(path, "{\"splinelab\": 2, \"curves\": []}");
    EXPECT_EQ(loadDocument(path.string()).error, path.string() + ": splinelab: version 2 is newer than this program reads (1)");
}

TEST(LoadDocument, ReadsEveryField) {
    const std::string text = R"({
      "splinelab": 1,
      "view": {"min": [-10, -5.5], "max": [800, 600]},
      "comment": "unknown keys are ignored",
      "curves": [
        {"name": "S-curve \u00e9", "kind": "hermite", "points": [[100, 100], [300, 420], [500, 100]],
         "tangents": [[50, 0], null, [0, -1e-3]], "closed": true, "hidden": true, "colour": "red"},
        {"kind": "bezier", "points": [[0, 0, 1], [1, 2, 3]], "closed": false},
        {"kind": "hermite", "points": [[0, 0], [1, 1]], "tangents": [null, null]},
        {"kind": "parabola", "points": [[2, 4], [-1, 1], [0, 0]]},
        {"kind": "bezier-spline", "points": [[0, 0], [1, 1], [2, 1], [3, 0], [4, -1], [5, -1], [6, 0]]},
        {"kind": "quadratic", "points": [[0, 0], [1, 1], [2, 0]]},
        {"kind": "polynomial", "points": [[0, 0], [18446744073709551615, -9223372036854775808]]}
      ]
    })";
    const LoadResult r = parseDocument(text, "doc.json");
    ASSERT_TRUE(r.document) << r.error;
    EXPECT_TRUE(r.error.empty());
    const Document& d = *r.document;
    ASSERT_TRUE(d.view);
    EXPECT_EQ(d.view->min, glm::dvec2(-10, -5.5));
    EXPECT_EQ(d.view->max, glm::dvec2(800, 600));
    ASSERT_EQ(d.curves.size(), 7u);

    const Curve& h = d.curves[0];
    EXPECT_EQ(h.name, "S-curve \xC3\xA9");
    EXPECT_EQ(h.kind, CurveKind::Hermite);
    EXPECT_EQ(h.dim, 2);
    EXPECT_EQ(h.points, (std::vector<Point>{Point(100, 100, 0), Point(300, 420, 0), Point(500, 100, 0)}));
    ASSERT_EQ(h.tangents.size(), 3u);
    EXPECT_EQ(h.tangents[0], Point(50, 0, 0));
    EXPECT_FALSE(h.tangents[1]);
    EXPECT_EQ(h.tangents[2], Point(0, -1e-3, 0));
    EXPECT_TRUE(h.closed);
    EXPECT_TRUE(h.hidden);

    EXPECT_EQ(d.curves[1].dim, 3);
    EXPECT_EQ(d.curves[1].points[1], Point(1, 2, 3));
    EXPECT_FALSE(d.curves[1].closed);
    EXPECT_TRUE(d.curves[1].name.empty());
    EXPECT_TRUE(d.curves[2].tangents.empty()) << "all-null tangents are the default, stored as none";
    EXPECT_EQ(d.curves[3].kind, CurveKind::Parabola);
    EXPECT_EQ(d.curves[4].kind, CurveKind::BezierSpline);
    EXPECT_EQ(d.curves[5].kind, CurveKind::Quadratic);
    EXPECT_EQ(d.curves[6].points[1], Point(18446744073709551615.0, -9223372036854775808.0, 0)) << "integers of any size";
}

TEST(LoadDocument, EmptyCurvesAndNoView) {
    const LoadResult r = parseDocument("{\"splinelab\": 1, \"curves\": []}", "x");
    ASSERT_TRUE(r.document) << r.error;
    EXPECT_FALSE(r.document->view);
    EXPECT_TRUE(r.document->curves.empty());
}

TEST(LoadDocument, ByteOrderMarkAndVersionOnePointZero) {
    const LoadResult r = parseDocument("\xEF\xBB\xBF{\"splinelab\": 1.0, \"curves\": []}", "x");
    EXPECT_TRUE(r.document) << r.error;
}

TEST(LoadDocument, NestingUpTo64LevelsIsFine) {
    // 64 levels in all: the document object, then 63 nested arrays under an unknown key.
    const std::string text = "{\"splinelab\": 1, \"curves\": [], \"x\": " + std::string(63, '[') + std::string(63, ']') + "}";
    EXPECT_TRUE(parseDocument(text, "x").document);
}

}  // namespace

namespace {

// Issue 12's keys, read into the curve as written (defaults where a key is left out).
TEST(LoadDocument, ReadsTheSplineFamiliesKeys) {
    const std::string text = R"({"splinelab": 1, "curves": [
      {"kind": "bspline", "points": [[0, 0], [1, 2], [3, 2], [4, 0]]},
      {"name": "nurbs", "kind": "bspline", "degree": 2.0, "points": [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0]],
       "knots": [0, 0, 0, 0.5, 0.5, 1, 1, 1], "weights": [1, 0.7071067811865476, 1, 0.7071067811865476, 1]},
      {"kind": "bspline", "degree": 1, "closed": true, "points": [[0, 0, 1], [1, 0, 2], [1, 1, 3]], "weights": [1, 2, 3]},
      {"kind": "natural-cubic", "points": [[0, 0], [1, 1], [2, 0]], "end_tangents": [[1, 0], null]},
      {"kind": "natural-cubic", "points": [[0, 0], [1, 1], [2, 0]], "end_tangents": [null, null], "closed": false},
      {"kind": "natural-cubic", "points": [[0, 0, 0], [1, 1, 1], [2, 0, 2]], "closed": true},
      {"kind": "catmull-rom", "points": [[0, 0], [1, 1], [2, 0]]},
      {"kind": "catmull-rom", "points": [[0, 0], [1, 1], [2, 0]], "alpha": 0, "closed": true},
      {"kind": "catmull-rom", "points": [[0, 0], [0, 0], [2, 0]], "alpha": 1}
    ]})";
    const LoadResult r = parseDocument(text, "doc.json");
    ASSERT_TRUE(r.document) << r.error;
    const std::vector<Curve>& c = r.document->curves;
    ASSERT_EQ(c.size(), 9u);
    EXPECT_EQ(c[0].kind, CurveKind::BSpline);
    EXPECT_EQ(c[0].degree, 3) << "the default degree";
    EXPECT_TRUE(c[0].knots.empty());
    EXPECT_TRUE(c[0].weights.empty());
    EXPECT_FALSE(c[0].closed);
    EXPECT_EQ(c[1].degree, 2);
    EXPECT_EQ(c[1].knots, (std::vector<double>{0, 0, 0, 0.5, 0.5, 1, 1, 1}));
    EXPECT_EQ(c[1].weights, (std::vector<double>{1, 0.7071067811865476, 1, 0.7071067811865476, 1}));
    EXPECT_EQ(c[2].degree, 1);
    EXPECT_TRUE(c[2].closed);
    EXPECT_EQ(c[2].dim, 3);
    EXPECT_EQ(c[2].weights, (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(c[3].kind, CurveKind::NaturalCubic);
    EXPECT_EQ(c[3].endTangents[0], Point(1, 0, 0));
    EXPECT_FALSE(c[3].endTangents[1]);
    EXPECT_FALSE(c[4].endTangents[0] || c[4].endTangents[1]) << "[null, null] is the natural spline";
    EXPECT_TRUE(c[5].closed);
    EXPECT_EQ(c[6].kind, CurveKind::CatmullRom);
    EXPECT_EQ(c[6].alpha, 0.5) << "centripetal by default";
    EXPECT_EQ(c[7].alpha, 0.0);
    EXPECT_TRUE(c[7].closed);
    EXPECT_EQ(c[8].alpha, 1.0) << "coincident knots are a defined curve, not an error";
}

}  // namespace
