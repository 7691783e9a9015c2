// The Measure panel: what `splinelab measure` reports (measureCurve, one home) for the selected curve, rounded for
// reading, measured off the frame (MeasureWorker) so that a drag of a long curve stays immediate.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "curves/measure.hpp"
#include "editor/model/editor_state.hpp"
#include "editor/readouts/measure_worker.hpp"

namespace splinelab {

// One line of the panel. Rows with a place (extrema, inflections, joints, the largest curvature) can be clicked: the
// view centres on the point and mu goes to its t.
struct MeasureRow {
    enum class Group { Summary, Extremum, Inflection, Joint, Curvature };
    Group group = Group::Summary;
    std::string label;  // "length", "x max", "C1 G1", ... (empty for an inflection: its list says what it is)
    std::string value;  // the numbers, rounded (formatForReading): coordinates to 6 digits of the curve's size, t to 6
                        // digits of the domain's length
    std::optional<double> t;
    Point point{0.0};
};
// The rows for curve c and its measurements m (measureCurve(c)): length, bounds, each extremum, inflection and joint,
// the largest curvature (or "unbounded" at a cusp).
std::vector<MeasureRow> measureRows(const Curve& c, const CurveMeasurements& m);

// What the panel keeps between frames.
struct MeasurePanelState {
    int curve = -1;                // the curve whose measurements the rows show
    unsigned generation = 0;       // of those measurements
    std::vector<MeasureRow> rows;  // made once per measurement, not per frame (a long chain has thousands)
};

// The panel, under a collapsing header (closed by default: nothing is measured while it is): the selected curve's
// rows, the bounds, extrema and inflections layers' toggles. The measurements come from the worker the layers use
// too; headless (render --show ui) it waits for them, so that a picture is the same every time.
void measurePanel(EditorState& s, MeasureWorker& worker, MeasurePanelState& panel, bool headless);

}  // namespace splinelab
