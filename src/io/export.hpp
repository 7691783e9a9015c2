// The exporters of `splinelab export`: every curve of a document as points (CSV, JSON, OBJ) or as an SVG
// drawing whose paths are the curves' exact Bezier forms where they have one.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "curves/curve.hpp"
#include "io/atomic_file.hpp"
#include "io/document.hpp"

namespace splinelab {

enum class ExportFormat { Csv, Json, Svg, Obj };
// The formats by the names the command line gives them, in the order its help lists them.
inline constexpr std::pair<std::string_view, ExportFormat> kExportFormatNames[] = {
    {"csv", ExportFormat::Csv}, {"json", ExportFormat::Json}, {"svg", ExportFormat::Svg}, {"obj", ExportFormat::Obj}};
std::optional<ExportFormat> exportFormatFromName(std::string_view name);  // one of kExportFormatNames

// The tolerance used when none is asked for: the view's diagonal / 6000, which is about 0.25 px when the
// view fills a 1280x720 picture (whose diagonal is 1469 px), the width of invisible anti-aliased error.
inline constexpr double kDefaultToleranceDivisor = 6000;
double defaultExportTolerance(const Box2& view);

// How points are chosen: samples >= 2 evenly spaced parameters over the curve's domain (ends included),
// or, when samples == 0, the adaptive flattening within tolerance (> 0, world units). By arc length instead:
// spacing > 0 puts points at arc length 0, D, 2D, ... from the start and at the end (arcLengthRows), and
// arcLength with samples puts that many points equally spaced in arc length, ends included; each row's t is the
// parameter at that length (ArcLength::paramAt), so the arc length to it is k D within 1e-9 of the curve's length.
struct ExportSampling {
    int samples = 0;
    double tolerance = 0;
    double spacing = 0;      // > 0: by arc length, every `spacing` world units
    bool arcLength = false;  // with samples: equally spaced in arc length rather than in t
};
// The rows of a curve of this length at this spacing: 0, D, 2D, ... strictly below the length, and the end; a
// multiple of D within 1e-9 of the length is the end itself (not repeated). A zero-length curve has one row.
double arcLengthRows(double length, double spacing);  // a double: it may exceed any integer limit
// The tolerance an export flattens to: sampling.tolerance when > 0, else defaultExportTolerance of the document's
// view (effectiveView). The one place that decides it.
double exportTolerance(const Document& doc, const ExportSampling& sampling);

// The points of every curve in document order (hidden curves included: export is about the document).
// Every point is curveEval(curve, t) at its t exactly; a 2D curve's points get z = 0.
std::vector<std::vector<FlatVertex>> exportPoints(const Document& doc, const ExportSampling& sampling);

// "curve,t,x,y" (",z" when the document has a 3D curve), one row per point, numbers in shortest round-trip form.
std::string exportCsv(const Document& doc, const std::vector<std::vector<FlatVertex>>& points);
// {"splinelab-export": 1, "curves": [{"index", "name", "kind", "dim", "closed", "t": [...], "points": [[x, y(, z)], ...]}]}
std::string exportJson(const Document& doc, const std::vector<std::vector<FlatVertex>>& points);
// "v x y z" for every point, then one "l i j ..." (1-based) per curve, preceded by "o curve-<index>".
std::string exportObj(const Document& doc, const std::vector<std::vector<FlatVertex>>& points);

// One <path> per curve over viewBox effectiveView(doc), y flipped: svg_y = view.max.y - y, so the view's top
// edge is svg y = 0 and the viewBox is "min.x 0 width height". Pieces of degree 1, 2, 3 of curveBezierPieces
// become exact L, Q, C commands (a bspline's pieces of degree 1 and 2 elevated to C); a curve with a piece of
// higher degree, or a rational one (NURBS), becomes a polyline: sampleCurve's points when sampling.samples >= 2,
// else flattenCurve within sampling.tolerance (the default when 0). A closed curve's path ends with Z.
// 3D curves are projected on x, y. The picture's longer side is 1000 px.
std::string exportSvg(const Document& doc, const ExportSampling& sampling);

// The most points an export gives one curve: a bound on memory, far above any use.
inline constexpr int kMaxExportSamples = 10'000'000;
// What an export of doc in format refuses of sampling before anything is written, in the command line's words
// (its options name the choices; the editor's Export dialog offers the same): arc-length placement with svg, which
// keeps the exact path, and a spacing that would give a curve more than kMaxExportSamples points. Empty: none.
std::string exportSamplingProblem(const Document& doc, ExportFormat format, const ExportSampling& sampling);

// The whole export as text in the given format.
std::string exportDocument(const Document& doc, ExportFormat format, const ExportSampling& sampling);
// The same bytes handed to write piece by piece (CSV: about 1 MiB at a time, one curve's points at most in
// memory; the other formats: in one piece). False as soon as write returns false.
bool streamExport(const Document& doc, ExportFormat format, const ExportSampling& sampling,
                  const std::function<bool(std::string_view)>& write);
// The export written to path atomically (writeFileAtomicStreamed), piece by piece: what `splinelab export -o` and the
// editor's Export write. Checks exportSamplingProblem first; on any failure path is left as it was.
WriteResult writeExportFile(const std::string& path, const Document& doc, ExportFormat format, const ExportSampling& sampling);

}  // namespace splinelab
