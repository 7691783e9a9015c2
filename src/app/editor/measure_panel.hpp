// The Measure panel: what `splinelab measure` reports (measureCurve, one home) for the selected curve, rounded for
// reading, measured off the frame so that a drag of a long curve stays immediate.
#pragma once

#include <chrono>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "curves/measure.hpp"
#include "editor/editor_state.hpp"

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

// measureCurve of the curve last asked for, made on a worker thread: a 10^4-point curve takes about half a second
// to measure, which a frame cannot wait for.
class MeasureCache {
public:
    struct Answer {
        const CurveMeasurements* measurements = nullptr;  // of c, or of the version of it measured last (nullptr: none yet)
        const Curve* measured = nullptr;                  // that version
        int tag = -1;                                     // what get was told it was (the curve's index)
        bool current = false;                             // of c exactly
        double seconds = 0;                               // how long measuring them took
        unsigned generation = 0;                          // counts the measurements made: new ones, new number
    };
    // The measurements of c if made already, or within `wait`; otherwise the last ones made while c is measured in
    // the background (one job at a time: a curve that changed while it ran is measured when it ends). The tag is
    // kept with the measurements, to tell a stale version of the same curve from another curve.
    Answer get(const Curve& c, int tag, std::chrono::milliseconds wait);

private:
    struct Done {
        Curve curve;
        int tag = -1;
        CurveMeasurements measurements;
        double seconds = 0;
    };
    std::optional<Done> done_;
    std::future<Done> job_;
    unsigned generation_ = 0;
};

// What the panel keeps between frames.
struct MeasurePanelState {
    MeasureCache cache;
    int curve = -1;                // the curve whose measurements the rows show
    unsigned generation = 0;       // of those measurements
    std::vector<MeasureRow> rows;  // made once per measurement, not per frame (a long chain has thousands)
};

// The panel, under a collapsing header (closed by default: nothing is measured while it is): the selected curve's
// rows, the bounds, extrema and inflections layers' toggles. Headless (render --show ui) it waits for the
// measurements, so that a picture is the same every time.
void measurePanel(EditorState& s, MeasurePanelState& panel, bool headless);

}  // namespace splinelab
