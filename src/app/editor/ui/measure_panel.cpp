// The Measure panel: measure's facts for the selected curve, rounded for reading, measured on the worker thread.
#include "editor/ui/measure_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "io/measure_report.hpp"
#include "io/number_format.hpp"
#include "editor/model/view.hpp"

namespace splinelab {

// ---------------------------------------------------------------------------------------------------------
// The rows
// ---------------------------------------------------------------------------------------------------------

namespace {

constexpr char kAxes[] = {'x', 'y', 'z'};
constexpr int kDigits = 6;  // significant digits of the scale a number is read against

// Rounding for reading: coordinates to 6 digits of the curve's size, so that noise far below it reads as 0.
struct Rounding {
    double size = 0;    // the bounding box's diagonal (the largest coordinate when the curve is a point)
    double domain = 0;  // t1 - t0
    int dim = 2;
    std::string point(const Point& p) const {
        std::string s = "(";
        for (int a = 0; a < dim; ++a) s += (a ? ", " : "") + formatForReading(p[a], size, kDigits);
        return s + ")";
    }
    std::string t(double v) const { return formatForReading(v, domain, kDigits); }
};

}  // namespace

std::vector<MeasureRow> measureRows(const Curve& c, const CurveMeasurements& m) {
    Rounding r;
    r.dim = c.dim == 3 ? 3 : 2;
    r.size = glm::length(m.bounds.max - m.bounds.min);
    if (!(r.size > 0)) r.size = std::max({std::abs(m.bounds.min.x), std::abs(m.bounds.min.y), std::abs(m.bounds.min.z)});
    r.domain = m.domain.t1 - m.domain.t0;
    using G = MeasureRow::Group;
    std::vector<MeasureRow> rows;
    rows.push_back({G::Summary, "length", formatForReading(m.length, m.length, kDigits), std::nullopt, Point(0.0)});
    rows.push_back({G::Summary, "bounds", r.point(m.bounds.min) + " to " + r.point(m.bounds.max), std::nullopt, Point(0.0)});
    rows.push_back({G::Summary, "domain", "t from " + r.t(m.domain.t0) + " to " + r.t(m.domain.t1), std::nullopt, Point(0.0)});
    for (const Extremum& e : m.extrema)
        rows.push_back({G::Extremum, std::string(1, kAxes[e.axis]) + (e.maximum ? " max" : " min"),
                        "t " + r.t(e.t) + "  " + r.point(e.point), e.t, e.point});
    for (const Inflection& f : m.inflections)
        rows.push_back({G::Inflection, "", "t " + r.t(f.t) + "  " + r.point(f.point), f.t, f.point});
    for (const JointContinuity& j : m.joints)
        rows.push_back({G::Joint, std::string(continuityName(j.parametric)) + " " + std::string(geometricName(j.geometric)),
                        "t " + r.t(j.t) + "  " + r.point(j.point), j.t, j.point});
    if (m.curvature)
        rows.push_back({G::Curvature, "max curvature",
                        formatForReading(m.curvature->curvature, m.curvature->curvature, kDigits) + " at t " + r.t(m.curvature->t),
                        m.curvature->t, curveEval(c, m.curvature->t)});
    else
        rows.push_back({G::Curvature, "max curvature", "unbounded (a cusp: the speed is zero)", std::nullopt, Point(0.0)});
    return rows;
}

// ---------------------------------------------------------------------------------------------------------
// The panel
// ---------------------------------------------------------------------------------------------------------

namespace {

// Clicking a place: the view centres on it and mu goes to its t (mu spans the whole domain, as the constructions read it).
void goTo(EditorState& s, const Curve& c, const MeasureRow& row) {
    panBy(s, s.view.canvas().centre() - s.view.worldToPixel(row.point));
    const Domain d = curveDomain(c);
    if (row.t && d.t1 > d.t0) s.focus.mu = std::clamp((*row.t - d.t0) / (d.t1 - d.t0), 0.0, 1.0);
}

// A group's rows in a scrolling list of at most 8 lines (a long chain has thousands of joints).
void rowList(EditorState& s, const Curve& c, const std::vector<MeasureRow>& rows, MeasureRow::Group group,
             const char* title) {
    std::vector<const MeasureRow*> shown;
    for (const MeasureRow& r : rows)
        if (r.group == group) shown.push_back(&r);
    ImGui::Text("%s: %zu", title, shown.size());
    if (shown.empty()) return;
    const int n = static_cast<int>(shown.size());
    ImGui::PushID(title);
    const float height = std::min(n, 8) * ImGui::GetTextLineHeightWithSpacing() + 2 * ImGui::GetStyle().WindowPadding.y;
    ImGui::BeginChild("rows", ImVec2(0, height), true);
    ImGuiListClipper clipper;
    clipper.Begin(n);
    while (clipper.Step())
        for (int k = clipper.DisplayStart; k < clipper.DisplayEnd; ++k) {
            const MeasureRow& r = *shown[static_cast<size_t>(k)];
            ImGui::PushID(k);
            const std::string line = r.label.empty() ? r.value : r.label + "  " + r.value;
            if (ImGui::Selectable(line.c_str())) goTo(s, c, r);
            ImGui::PopID();
        }
    ImGui::EndChild();
    ImGui::PopID();
}

}  // namespace

void measurePanel(EditorState& s, MeasureWorker& worker, MeasurePanelState& panel, bool headless) {
    if (!ImGui::CollapsingHeader("Measure")) return;
    Layers& L = s.style.layers;
    ImGui::Checkbox("bounds box", &L.bounds);
    ImGui::SameLine();
    ImGui::Checkbox("extrema", &L.extrema);
    ImGui::SameLine();
    ImGui::Checkbox("inflections", &L.inflections);
    const int ci = s.focus.selection.curve;
    if (ci < 0 || ci >= static_cast<int>(s.doc.curves.size())) {
        ImGui::TextDisabled("select a curve to measure it");
        return;
    }
    const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
    if (const auto problem = curveProblem(c)) {
        ImGui::TextWrapped("not measured: %s", problem->c_str());
        return;
    }
    // A frame waits a few ms at most (the window's budget); a long curve's facts follow a drag a little behind,
    // marked as such.
    const MeasureWorker::Answer a = worker.get(c, ci, headless);
    if (a.measured && (panel.curve != ci || panel.generation != a.generation)) {
        panel.rows = measureRows(a.measured->curve, a.measured->measurements);  // a stale version: its own rows
        panel.curve = ci;
        panel.generation = a.generation;
    }
    if (panel.curve != ci || !a.measured) {
        ImGui::TextDisabled("measuring...");
        return;
    }
    const std::vector<MeasureRow>& rows = panel.rows;
    for (const MeasureRow& r : rows)
        if (r.group == MeasureRow::Group::Summary) ImGui::TextWrapped("%s  %s", r.label.c_str(), r.value.c_str());
    rowList(s, c, rows, MeasureRow::Group::Extremum, "extrema");
    rowList(s, c, rows, MeasureRow::Group::Inflection, "inflections");
    rowList(s, c, rows, MeasureRow::Group::Joint, "joints");
    for (const MeasureRow& r : rows)
        if (r.group == MeasureRow::Group::Curvature) {
            const std::string line = r.label + "  " + r.value;
            if (r.t ? ImGui::Selectable(line.c_str()) : (ImGui::TextWrapped("%s", line.c_str()), false)) goTo(s, c, r);
        }
    if (!a.current) ImGui::TextDisabled("updating (measuring took %.0f ms)...", a.measured->seconds * 1e3);
}

}  // namespace splinelab
