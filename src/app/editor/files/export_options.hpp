// The Export dialog's choices, as the command line's options: the format and how points are placed.
#pragma once

#include <string>

#include "io/export.hpp"

namespace splinelab {

// One of the command line's samplings: no option (the tolerance from the view), --tolerance T, --samples N,
// --samples N --arc-length, --spacing D.
enum class ExportPlacement { DefaultTolerance, Tolerance, Samples, ArcLengthSamples, Spacing };

struct ExportOptions {
    ExportFormat format = ExportFormat::Csv;
    ExportPlacement placement = ExportPlacement::DefaultTolerance;
    int samples = 100;
    double tolerance = 0.01;
    double spacing = 1;
};

// The ExportSampling the command line builds from the same options (what runExport is handed).
inline ExportSampling exportSamplingOf(const ExportOptions& o) {
    ExportSampling s;
    switch (o.placement) {
        case ExportPlacement::DefaultTolerance: break;
        case ExportPlacement::Tolerance: s.tolerance = o.tolerance; break;
        case ExportPlacement::Samples: s.samples = o.samples; break;
        case ExportPlacement::ArcLengthSamples:
            s.samples = o.samples;
            s.arcLength = true;
            break;
        case ExportPlacement::Spacing: s.spacing = o.spacing; break;
    }
    return s;
}

// What the values themselves break of the command line's checks (N in [2, kMaxExportSamples], T > 0, D > 0), in its
// words; empty when they pass. exportSamplingProblem then checks them against the document and the format.
inline std::string exportOptionsProblem(const ExportOptions& o) {
    switch (o.placement) {
        case ExportPlacement::DefaultTolerance: return "";
        case ExportPlacement::Tolerance: return o.tolerance > 0 ? "" : "--tolerance: T > 0";
        case ExportPlacement::Samples:
        case ExportPlacement::ArcLengthSamples:
            return o.samples >= 2 && o.samples <= kMaxExportSamples
                       ? ""
                       : "--samples: N in [2, " + std::to_string(kMaxExportSamples) + "]";
        case ExportPlacement::Spacing: return o.spacing > 0 ? "" : "--spacing: D > 0";
    }
    return "";
}

}  // namespace splinelab
