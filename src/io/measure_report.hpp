// The report of `splinelab measure`: a document's curve measurements as JSON (for scripts) or text (for people).
#pragma once

#include <span>
#include <string>

#include "curves/measure.hpp"
#include "io/document.hpp"

namespace splinelab {

// {"splinelab_measure": 1, "curves": [{"index", "name", "kind", "domain", "length", "bounds", "extrema",
//  "inflections", "joints", "curvature"}]}: one line per curve, numbers in shortest round-trip form, points with
// the curve's dimension; "curvature" is null at a cusp. `which` lists the curves reported (document indices).
std::string measureReportJson(const Document& doc, std::span<const size_t> which);
// The same facts, one paragraph per curve.
std::string measureReportText(const Document& doc, std::span<const size_t> which);

}  // namespace splinelab
