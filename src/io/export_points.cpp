// The point exporters: sampling or flattening each curve, then CSV, JSON or OBJ text with exact numbers.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <span>

#include "curves/arc_length.hpp"
#include "curves/patches.hpp"
#include "io/export.hpp"
#include "io/json_text.hpp"
#include "io/number_format.hpp"

namespace splinelab {
namespace {

bool anyCurve3D(const Document& doc) {
    for (const Curve& c : doc.curves)
        if (c.dim == 3) return true;
    return false;
}

// One line of text: control characters (a newline in a name) would break OBJ's line structure.
std::string oneLine(const std::string& s) {
    std::string r = s;
    for (char& ch : r)
        if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) ch = ' ';
    return r;
}

}  // namespace

std::optional<ExportFormat> exportFormatFromName(std::string_view name) {
    for (const auto& [formatName, format] : kExportFormatNames)
        if (name == formatName) return format;
    return std::nullopt;
}

double exportTolerance(const Document& doc, const ExportSampling& sampling) {
    return sampling.tolerance > 0 ? sampling.tolerance : defaultExportTolerance(effectiveView(doc));
}

double defaultExportTolerance(const Box2& view) {
    const double w = view.max.x - view.min.x, h = view.max.y - view.min.y;
    const double tol = std::sqrt(w * w + h * h) / kDefaultToleranceDivisor;
    return tol > 0 && std::isfinite(tol) ? tol : 1e-3;
}

namespace {

// The multiples of D below the length by more than 1e-9 of it: the rows before the end.
constexpr double kEndMerge = 1e-9;

}  // namespace

double arcLengthRows(double length, double spacing) {
    if (!(length > 0)) return 1;
    const double below = length * (1 - kEndMerge);
    double k = std::floor(below / spacing);  // the last multiple at or below `below`
    if (k * spacing >= below && k > 0) k -= 1;
    return k + 2;  // 0, D, ..., kD and the end
}

namespace {

// The exported points of one curve, handed to f in runs (samples are computed a run at a time, so a curve of
// 2,000,000 samples needs no 2,000,000-entry vector).
template <class F>
void forEachExportRun(const Curve& c, const ExportSampling& sampling, double tol, F&& f) {
    auto finish = [&](FlatVertex& fv) {
        // Every row states the curve at its t: flattening computes vertices from the Bezier pieces, which
        // agree with curveEval only to rounding, so the point is taken from curveEval itself.
        fv.p = curveEval(c, fv.t);
        if (c.dim != 3) fv.p.z = 0;
    };
    if (sampling.spacing > 0 || (sampling.arcLength && sampling.samples >= 2)) {
        if (c.points.empty() || curveProblem(c)) return;
        const ArcLength length(c);
        const double total = length.total();
        const Domain d = curveDomain(c);
        const std::size_t n = sampling.spacing > 0 ? static_cast<std::size_t>(arcLengthRows(total, sampling.spacing))
                                                   : static_cast<std::size_t>(sampling.samples);
        std::vector<FlatVertex> run;
        for (std::size_t first = 0; first < n; first += 4096) {
            run.clear();
            for (std::size_t i = first; i < std::min(n, first + 4096); ++i) {
                const double s = sampling.spacing > 0 ? static_cast<double>(i) * sampling.spacing
                                                      : total * static_cast<double>(i) / static_cast<double>(n - 1);
                const double t = i == 0 ? d.t0 : (i == n - 1 ? d.t1 : length.paramAt(s));
                run.push_back({Point(0.0), t});
                finish(run.back());
            }
            f(std::span<const FlatVertex>(run));
        }
        return;
    }
    if (sampling.samples >= 2) {
        if (c.points.empty()) return;
        const int n = sampling.samples;
        const Domain d = curveDomain(c);
        std::vector<FlatVertex> run;
        for (int first = 0; first < n; first += 4096) {
            run.clear();
            for (int i = first; i < std::min(n, first + 4096); ++i) {
                // sampleCurve's parameters, exactly.
                const double t = i == n - 1 ? d.t1 : d.t0 + (d.t1 - d.t0) * static_cast<double>(i) / (n - 1);
                run.push_back({Point(0.0), t});
                finish(run.back());
            }
            f(std::span<const FlatVertex>(run));
        }
        return;
    }
    if (curveProblem(c)) return;
    // flattenCurve's vertices, streamed patch by patch and handed on a few thousand at a time: never all at once.
    std::vector<FlatVertex> run;
    const CurvePatches patches(c);
    flattenPatches(patches, PatchFlattening{tol, AxisMap{}, std::nullopt}, [&](const FlatPatch& p) {
        for (FlatVertex fv : p.vertices.subspan(p.index == 0 ? 0 : 1)) {  // each joint once
            finish(fv);
            run.push_back(fv);
        }
        if (run.size() >= 4096 || p.index + 1 == patches.count()) {
            f(std::span<const FlatVertex>(run));
            run.clear();
        }
    });
}

// A CSV row is at most this long: the curve's index (20 digits at most) and four numbers, with separators.
inline constexpr std::size_t kMaxCsvRow = 20 + 4 * (1 + kMaxShortestChars) + 1;

// One row "index,t,x,y(,z)\n" written at p, which has room for kMaxCsvRow; returns its end.
char* writeCsvRow(char* p, std::string_view index, const FlatVertex& v, bool with3D) {
    p = std::copy(index.begin(), index.end(), p);
    *p++ = ',';
    p = writeShortest(p, v.t);
    *p++ = ',';
    p = writeShortest(p, v.p.x);
    *p++ = ',';
    p = writeShortest(p, v.p.y);
    if (with3D) {
        *p++ = ',';
        p = writeShortest(p, v.p.z);
    }
    *p++ = '\n';
    return p;
}

}  // namespace

std::vector<std::vector<FlatVertex>> exportPoints(const Document& doc, const ExportSampling& sampling) {
    std::vector<std::vector<FlatVertex>> all;
    all.reserve(doc.curves.size());
    const double tol = exportTolerance(doc, sampling);
    for (const Curve& c : doc.curves) {
        std::vector<FlatVertex> v;
        forEachExportRun(c, sampling, tol, [&](std::span<const FlatVertex> run) { v.insert(v.end(), run.begin(), run.end()); });
        all.push_back(std::move(v));
    }
    return all;
}

std::string exportCsv(const Document& doc, const std::vector<std::vector<FlatVertex>>& points) {
    const bool with3D = anyCurve3D(doc);
    std::string out = with3D ? "curve,t,x,y,z\n" : "curve,t,x,y\n";
    char row[kMaxCsvRow];
    for (std::size_t i = 0; i < points.size(); ++i) {
        const std::string index = std::to_string(i);
        for (const FlatVertex& v : points[i]) out.append(row, writeCsvRow(row, index, v, with3D));
    }
    return out;
}

std::string exportJson(const Document& doc, const std::vector<std::vector<FlatVertex>>& points) {
    std::string out = "{\"splinelab-export\": 1, \"curves\": [";
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Curve& c = doc.curves[i];
        out += i == 0 ? "\n" : ",\n";
        out += "  {\"index\": " + std::to_string(i) + ", \"name\": ";
        appendJsonString(out, c.name);
        out += ", \"kind\": \"";
        out += kindName(c.kind);
        out += "\", \"dim\": " + std::to_string(c.dim == 3 ? 3 : 2);
        out += c.closed ? ", \"closed\": true" : ", \"closed\": false";
        out += ",\n   \"t\": [";
        for (std::size_t k = 0; k < points[i].size(); ++k) {
            if (k) out += ", ";
            appendShortest(out, points[i][k].t);
        }
        out += "],\n   \"points\": [";
        for (std::size_t k = 0; k < points[i].size(); ++k) {
            const Point& p = points[i][k].p;
            out += k ? ", [" : "[";
            appendShortest(out, p.x);
            out += ", ";
            appendShortest(out, p.y);
            if (c.dim == 3) {
                out += ", ";
                appendShortest(out, p.z);
            }
            out += ']';
        }
        out += "]}";
    }
    out += points.empty() ? "]}\n" : "\n]}\n";
    return out;
}

std::string exportObj(const Document& doc, const std::vector<std::vector<FlatVertex>>& points) {
    std::string out = "# splinelab export: one line element per curve\n";
    std::size_t next = 1;  // OBJ indices are 1-based and global
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Curve& c = doc.curves[i];
        out += "o curve-" + std::to_string(i) + "\n";
        out += "# kind " + std::string(kindName(c.kind)) + (c.name.empty() ? "" : ", name " + oneLine(c.name)) + "\n";
        for (const FlatVertex& v : points[i]) {
            out += "v ";
            appendShortest(out, v.p.x);
            out += ' ';
            appendShortest(out, v.p.y);
            out += ' ';
            appendShortest(out, v.p.z);
            out += '\n';
        }
        if (points[i].size() >= 2) {
            out += 'l';
            for (std::size_t k = 0; k < points[i].size(); ++k) out += ' ' + std::to_string(next + k);
            out += '\n';
        }
        next += points[i].size();
    }
    return out;
}

std::string exportSamplingProblem(const Document& doc, ExportFormat format, const ExportSampling& sampling) {
    if ((sampling.spacing != 0 || sampling.arcLength) && format == ExportFormat::Svg)
        return std::string(sampling.spacing != 0 ? "--spacing" : "--arc-length") +
               " places points by arc length, and svg keeps the exact path: use csv, json or obj";
    if (sampling.spacing != 0)
        for (std::size_t i = 0; i < doc.curves.size(); ++i)
            if (arcLengthRows(curveLength(doc.curves[i]), sampling.spacing) > kMaxExportSamples)
                return "--spacing " + formatShortest(sampling.spacing) + " gives curve " + std::to_string(i) + " more than " +
                       std::to_string(kMaxExportSamples) + " points; use a larger spacing";
    return "";
}

bool streamExport(const Document& doc, ExportFormat format, const ExportSampling& sampling,
                  const std::function<bool(std::string_view)>& write) {
    if (format != ExportFormat::Csv) return write(exportDocument(doc, format, sampling));
    // Rows are formatted straight into one buffer, handed on when it holds a piece of about 1 MiB: no string
    // grows a number at a time.
    constexpr std::size_t kPiece = 1u << 20;
    const bool with3D = anyCurve3D(doc);
    const double tol = exportTolerance(doc, sampling);
    const std::unique_ptr<char[]> buffer(new char[kPiece + kMaxCsvRow]);
    const std::string_view header = with3D ? "curve,t,x,y,z\n" : "curve,t,x,y\n";
    char* end = std::copy(header.begin(), header.end(), buffer.get());
    char* const full = buffer.get() + kPiece;
    bool ok = true;
    for (std::size_t i = 0; i < doc.curves.size() && ok; ++i) {
        const std::string index = std::to_string(i);
        forEachExportRun(doc.curves[i], sampling, tol, [&](std::span<const FlatVertex> run) {
            if (!ok) return;  // the curve's further runs after a refused write
            for (const FlatVertex& v : run) {
                end = writeCsvRow(end, index, v, with3D);
                if (end >= full) {
                    ok = write(std::string_view(buffer.get(), static_cast<std::size_t>(end - buffer.get())));
                    end = buffer.get();
                    if (!ok) return;
                }
            }
        });
    }
    return ok && write(std::string_view(buffer.get(), static_cast<std::size_t>(end - buffer.get())));
}

std::string exportDocument(const Document& doc, ExportFormat format, const ExportSampling& sampling) {
    if (format == ExportFormat::Svg) return exportSvg(doc, sampling);
    const auto points = exportPoints(doc, sampling);
    switch (format) {
        case ExportFormat::Csv: return exportCsv(doc, points);
        case ExportFormat::Json: return exportJson(doc, points);
        case ExportFormat::Obj: return exportObj(doc, points);
        case ExportFormat::Svg: break;
    }
    return {};
}

WriteResult writeExportFile(const std::string& path, const Document& doc, ExportFormat format, const ExportSampling& sampling) {
    if (std::string problem = exportSamplingProblem(doc, format, sampling); !problem.empty()) return {false, problem};
    return writeFileAtomicStreamed(path, [&](const ByteSink& write) { return streamExport(doc, format, sampling, write); });
}

}  // namespace splinelab
