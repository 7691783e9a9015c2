// The sidebar's mu panel: the slider and Play, then per kind what makes the point at mu (mu_readout.hpp): the
// basis plotted with its values at mu, the weighed points, the coefficients; a bspline's knot ruler and knot table.
//
// [SECTION] Small helpers: numbers, colours, a plot frame
// [SECTION] Bernstein, Hermite, Lagrange
// [SECTION] Quadratic and parabola coefficients
// [SECTION] B-spline basis, knot ruler and knot table
// [SECTION] Entry point
#include "editor/ui/mu_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "curves/bezier.hpp"
#include "curves/bspline.hpp"
#include "curves/hermite.hpp"
#include "curves/interpolate.hpp"
#include "curves/kind_facts.hpp"
#include "io/number_format.hpp"
#include "editor/edits/edits.hpp"

namespace splinelab {

namespace {

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Small helpers: numbers, colours, a plot frame
// ---------------------------------------------------------------------------------------------------------

constexpr int kValueDigits = 5;     // significant digits of a basis value in [0, 1]: 0.1406
constexpr int kCoordDigits = 5;     // of a coordinate, relative to the curve's size
constexpr float kPlotHeightEm = 6.875f;  // in ems (the font's size): 110 px at the default 16 px, scale 1
constexpr int kMaxPlotted = 64;     // basis functions drawn; beyond, the values alone
constexpr size_t kTableRows = 8;    // rows shown before a table scrolls

std::string value(double v) { return formatForReading(v, 1.0, kValueDigits); }

std::string pointText(const Point& p, int dim, double scale) {
    std::string s = '(' + formatForReading(p.x, scale, kCoordDigits) + ", " + formatForReading(p.y, scale, kCoordDigits);
    if (dim == 3) s += ", " + formatForReading(p.z, scale, kCoordDigits);
    return s + ")";
}

ImU32 basisColour(size_t i, size_t count, float alpha = 1.0f) {
    const float hue = count > 0 ? static_cast<float>(i % 12) / static_cast<float>(std::min<size_t>(count, 12)) : 0.0f;
    float r, g, b;
    ImGui::ColorConvertHSVtoRGB(hue, 0.75f, 0.8f, r, g, b);
    return ImGui::GetColorU32(ImVec4(r, g, b, alpha));
}

// A rectangle of the sidebar's width mapping [x0, x1] x [y0, y1], with its border and the lines y = 0 and y = 1.
struct PlotFrame {
    ImVec2 origin, size;
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
    ImVec2 at(double x, double y) const {
        const double u = x1 > x0 ? (x - x0) / (x1 - x0) : 0.5, v = y1 > y0 ? (y - y0) / (y1 - y0) : 0.5;
        return ImVec2(origin.x + 4 + static_cast<float>(u) * (size.x - 8), origin.y + size.y - 4 - static_cast<float>(v) * (size.y - 8));
    }
    double xAt(float px) const { return x0 + (x1 - x0) * (static_cast<double>(px) - origin.x - 4) / std::max(1.0f, size.x - 8); }
};

PlotFrame plotFrame(const char* id, double x0, double x1, double y0, double y1) {
    PlotFrame f;
    f.size = ImVec2(std::max(40.0f, ImGui::GetContentRegionAvail().x), kPlotHeightEm * ImGui::GetFontSize());
    f.origin = ImGui::GetCursorScreenPos();
    f.x0 = x0, f.x1 = x1, f.y0 = y0, f.y1 = y1;
    ImGui::InvisibleButton(id, f.size);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRect(f.origin, ImVec2(f.origin.x + f.size.x, f.origin.y + f.size.y), ImGui::GetColorU32(ImGuiCol_Border));
    const ImU32 faint = ImGui::GetColorU32(ImGuiCol_Border, 0.6f);
    for (double y : {0.0, 1.0})
        if (y >= y0 && y <= y1) dl->AddLine(f.at(x0, y), f.at(x1, y), faint);
    return f;
}

void muLine(const PlotFrame& f, double x) {
    ImGui::GetWindowDrawList()->AddLine(f.at(x, f.y0), f.at(x, f.y1), ImGui::GetColorU32(ImGuiCol_Text), 1.0f);
}

// Plots count functions of x on [0, 1] (values(x) gives all of them) with a dot at mu on each.
template <class Values>
void plotBasis(const char* id, size_t count, double mu, double y0, double y1, Values&& values) {
    const PlotFrame f = plotFrame(id, 0, 1, y0, y1);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->PushClipRect(f.origin, ImVec2(f.origin.x + f.size.x, f.origin.y + f.size.y), true);
    constexpr int kSamples = 96;
    std::vector<std::vector<ImVec2>> lines(count, std::vector<ImVec2>(kSamples + 1));
    for (int k = 0; k <= kSamples; ++k) {
        const double x = static_cast<double>(k) / kSamples;
        const std::vector<double> v = values(x);
        for (size_t i = 0; i < count; ++i) lines[i][static_cast<size_t>(k)] = f.at(x, v[i]);
    }
    const std::vector<double> atMu = values(mu);
    for (size_t i = 0; i < count; ++i) {
        dl->AddPolyline(lines[i].data(), kSamples + 1, basisColour(i, count), 0, 1.5f);
        dl->AddCircleFilled(f.at(mu, atMu[i]), 3.5f, basisColour(i, count));
    }
    muLine(f, mu);
    dl->PopClipRect();
}

constexpr ImGuiTableFlags kTableFlags = ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_BordersInnerV |
                                        ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY;

// A table of rows rows: begins it, scrolling past kTableRows rows (the header included in the height).
bool beginTable(const char* id, int columns, size_t rows) {
    const float row = ImGui::GetTextLineHeight() + 2 * ImGui::GetStyle().CellPadding.y;
    const float height = row * static_cast<float>(std::min(rows, kTableRows) + 1) + 2;
    return ImGui::BeginTable(id, columns, kTableFlags, ImVec2(0, height));
}

void column(const char* name, float weight) { ImGui::TableSetupColumn(name, ImGuiTableColumnFlags_WidthStretch, weight); }

void cell(const std::string& text) {
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(text.c_str());
}

// A column of a table: its header and its share of the width.
struct TableColumn {
    const char* name;
    float weight;
};

// The basis's values at mu beside the points they weigh (Bernstein, Lagrange), a row per function: the point's
// index in its plot colour, the cells extraCells(i) adds (none, or a node), the value, the point. columns names
// them all in that order. Only the rows in sight are drawn, and the header stays above the scroll.
template <class ExtraCells>
void basisValuesTable(const char* id, std::initializer_list<TableColumn> columns, const Curve& c, const MuReadout& r,
                      ExtraCells&& extraCells) {
    const double scale = readingScale(c.points);
    if (!beginTable(id, static_cast<int>(columns.size()), r.values.size())) return;
    ImGui::TableSetupScrollFreeze(0, 1);
    for (const TableColumn& col : columns) column(col.name, col.weight);
    ImGui::TableHeadersRow();
    ImGuiListClipper clip;
    clip.Begin(static_cast<int>(r.values.size()));
    while (clip.Step())
        for (int k = clip.DisplayStart; k < clip.DisplayEnd; ++k) {
            const size_t i = static_cast<size_t>(k);
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::PushStyleColor(ImGuiCol_Text, basisColour(i, r.values.size()));
            ImGui::Text("%zu", r.indices[i]);
            ImGui::PopStyleColor();
            extraCells(i);
            cell(value(r.values[i]));
            cell(pointText(r.geometry[i], c.dim, scale));
        }
    ImGui::EndTable();
}

void sumLine(std::span<const double> values, const char* what) {
    double sum = 0;
    for (double v : values) sum += v;
    ImGui::TextDisabled("%s sum to %s", what, value(sum).c_str());
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Bernstein, Hermite, Lagrange
// ---------------------------------------------------------------------------------------------------------

void bernsteinSection(const Curve& c, const MuReadout& r) {
    const int n = r.degree;
    if (c.kind == CurveKind::BezierSpline)  // a chain of patches: which one holds mu (a bezier is one patch)
        ImGui::TextWrapped("patch %zu of %zu, local mu = %s", r.patch + 1, r.patchCount, value(r.localMu).c_str());
    ImGui::TextWrapped("Bernstein weights B_i,%d(mu): C(mu) = sum B_i,%d(mu) P_i", n, n);
    if (n <= kMaxPlotted)
        plotBasis("bernstein", static_cast<size_t>(n) + 1, r.localMu, 0, 1, [n](double x) { return bernsteinWeights(n, x); });
    basisValuesTable("bernstein values", {{"i", 0.6f}, {"B_i(mu)", 1.3f}, {"P_i", 3.0f}}, c, r, [](size_t) {});
    sumLine(r.values, "the weights");
}

void hermiteSection(const Curve& c, const MuReadout& r) {
    const size_t j = r.indices[0], k = r.indices[2];
    ImGui::TextWrapped("segment %zu of %zu (knots %zu, %zu), local mu = %s", r.patch + 1, r.patchCount, j, k, value(r.localMu).c_str());
    switch (c.kind) {
        case CurveKind::NaturalCubic: ImGui::TextDisabled("gradients D_i: the C2 system's solution"); break;
        case CurveKind::CatmullRom:
            ImGui::TextDisabled("gradients: Barry-Goldman, alpha = %s", formatForReading(c.alpha, 1.0, 3).c_str());
            break;
        case CurveKind::Hermite: ImGui::TextDisabled("gradients: given, or central differences"); break;
        // Not drawn as Hermite segments (muReadout's basis).
        case CurveKind::Bezier:
        case CurveKind::BezierSpline:
        case CurveKind::Quadratic:
        case CurveKind::Parabola:
        case CurveKind::Polynomial:
        case CurveKind::BSpline: break;
    }
    ImGui::TextWrapped("Hermite basis: C(mu) = h0 P_%zu + h1 P'_%zu + h2 P_%zu + h3 P'_%zu", j, j, k, k);
    plotBasis("hermite", 4, r.localMu, -0.25, 1, [](double x) {
        const std::array<double, 4> h = hermiteBasis(x);
        return std::vector<double>(h.begin(), h.end());
    });
    const double scale = readingScale(r.geometry);
    const std::string names[4] = {"P_" + std::to_string(j), "P'_" + std::to_string(j), "P_" + std::to_string(k),
                                  "P'_" + std::to_string(k)};
    if (beginTable("hermite values", 3, 4)) {
        column("", 1.4f);
        column("h(mu)", 1.1f);
        column("geometry G", 2.6f);
        ImGui::TableHeadersRow();
        for (size_t i = 0; i < 4; ++i) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::PushStyleColor(ImGuiCol_Text, basisColour(i, 4));
            ImGui::Text("h%zu  %s", i, names[i].c_str());
            ImGui::PopStyleColor();
            cell(value(r.values[i]));
            cell(pointText(r.geometry[i], c.dim, scale));
        }
        ImGui::EndTable();
    }
    ImGui::TextDisabled("h0 + h2 = %s: the points' weights", value(r.values[0] + r.values[2]).c_str());
    ImGui::TextWrapped("Matrix form: (a0 a1 a2 a3)^T = H^-1 G, C(mu) = a3 mu^3 + a2 mu^2 + a1 mu + a0");
    const Mat4 Hinv = hermiteInverseMatrix();
    if (beginTable("hermite matrix", 6, 4)) {
        column("", 0.6f);
        for (const char* g : {"P", "P'", "P", "P'"}) column(g, 0.5f);
        column("a", 3.0f);
        ImGui::TableHeadersRow();
        for (size_t row = 0; row < 4; ++row) {
            ImGui::TableNextRow();
            cell('a' + std::to_string(row));
            for (size_t col = 0; col < 4; ++col) cell(formatForReading(Hinv[row][col], 1.0, 1));
            cell(pointText(r.coeffs[row], c.dim, scale));
        }
        ImGui::EndTable();
    }
}

void lagrangeSection(const Curve& c, const MuReadout& r) {
    const int n = r.degree;
    ImGui::TextWrapped("Lagrange basis of degree %d at the nodes i/%d: C(mu) = sum L_i(mu) P_i, L_i(j/%d) = 1 if i = j, else 0",
                       n, n, n);
    if (n <= kMaxPlotted) {
        // The range the basis swings over, within [-2, 3]: equispaced nodes make the outer ones large.
        double lo = 0, hi = 1;
        for (int k = 0; k <= 96; ++k)
            for (double v : lagrangeBasis(n, k / 96.0)) lo = std::min(lo, v), hi = std::max(hi, v);
        plotBasis("lagrange", static_cast<size_t>(n) + 1, r.localMu, std::max(lo, -2.0), std::min(hi, 3.0),
                  [n](double x) { return lagrangeBasis(n, x); });
    }
    basisValuesTable("lagrange values", {{"i", 0.5f}, {"node", 0.9f}, {"L_i(mu)", 1.2f}, {"P_i", 3.0f}}, c, r,
                     [n](size_t i) { cell(value(static_cast<double>(i) / n)); });
    sumLine(r.values, "the L_i(mu)");
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Quadratic and parabola coefficients
// ---------------------------------------------------------------------------------------------------------

void quadraticSection(const Curve& c, const MuReadout& r) {
    ImGui::TextWrapped("C(mu) = a2 mu^2 + a1 mu + a0 through P0 (mu = 0), P1 (mu = 1/2), P2 (mu = 1)");
    const double scale = readingScale(c.points);
    const int cols = c.dim == 3 ? 4 : 3;
    if (beginTable("quadratic coefficients", cols, 3)) {
        column("", 0.6f);
        column("x", 1.5f);
        column("y", 1.5f);
        if (cols == 4) column("z", 1.5f);
        ImGui::TableHeadersRow();
        for (int k = 2; k >= 0; --k) {
            const Point& a = r.coeffs[static_cast<size_t>(k)];
            ImGui::TableNextRow();
            cell('a' + std::to_string(k));
            cell(formatForReading(a.x, scale, kCoordDigits));
            cell(formatForReading(a.y, scale, kCoordDigits));
            if (cols == 4) cell(formatForReading(a.z, scale, kCoordDigits));
        }
        ImGui::EndTable();
    }
}

void parabolaSection(const Curve& c, const MuReadout& r) {
    ImGui::TextWrapped("y = a2 x^2 + a1 x + a0 through the three knots (a function of x: t is x)");
    const double scale = readingScale(c.points);
    if (beginTable("parabola coefficients", 2, 3)) {
        column("", 0.6f);
        column("value", 3.0f);
        ImGui::TableHeadersRow();
        const double a[3] = {r.parabola.a2, r.parabola.a1, r.parabola.a0};
        // a2 x^2 and a1 x are of the curve's size: a2 is read at scale / x^2, a1 at scale / x.
        const double xs = std::max(readingScale(std::vector<double>{c.points[0].x, c.points[1].x, c.points[2].x}), 1e-300);
        const double scales[3] = {scale / (xs * xs), scale / xs, scale};
        for (int k = 0; k < 3; ++k) {
            ImGui::TableNextRow();
            cell('a' + std::to_string(2 - k));
            cell(formatForReading(a[k], scales[k], kCoordDigits));
        }
        ImGui::EndTable();
    }
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] B-spline basis, knot ruler and knot table
// ---------------------------------------------------------------------------------------------------------

constexpr size_t kKnotWindow = 24;  // of a long knot vector, the knots shown each side of the span at mu

// The knots [lo, hi] that the plot and the ruler show: all of them, or a window round the span at t.
std::pair<size_t, size_t> knotWindow(const MuReadout& r) {
    const size_t last = r.knots.size() - 1;
    if (last <= 2 * kKnotWindow) return {0, last};
    const size_t lo = r.span > kKnotWindow ? r.span - kKnotWindow : 0;
    return {lo, std::min(last, lo + 2 * kKnotWindow)};
}

void bsplinePlot(const Curve& c, const MuReadout& r, const PlotFrame& f, size_t lo, size_t hi) {
    const size_t p = static_cast<size_t>(c.degree);
    const size_t basisCount = r.knots.size() - p - 1;
    const Domain d = curveDomain(c);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    // Outside the domain the basis functions exist but make no curve: shaded.
    const ImU32 shade = ImGui::GetColorU32(ImGuiCol_FrameBg);
    if (r.knots[lo] < d.t0) dl->AddRectFilled(f.at(r.knots[lo], f.y1), f.at(d.t0, f.y0), shade);
    if (r.knots[hi] > d.t1) dl->AddRectFilled(f.at(d.t1, f.y1), f.at(r.knots[hi], f.y0), shade);
    // The basis functions whose support meets the window, sampled by bsplineBasis (the p + 1 active ones at a time).
    const size_t first = lo > p ? lo - p : 0, last = std::min(basisCount, hi + 1);
    const int samples = std::max(32, static_cast<int>(f.size.x));
    std::vector<std::vector<ImVec2>> lines(last - first);
    const double a = std::max(r.knots[lo], d.t0), b = std::min(r.knots[hi], d.t1);
    std::vector<double> values(last - first);
    for (int k = 0; k <= samples && b > a; ++k) {
        const double t = a + (b - a) * k / samples;
        std::fill(values.begin(), values.end(), 0.0);
        const BSplineBasis basis = bsplineBasis(c, t);
        for (size_t j = 0; j < basis.values.size(); ++j) {
            const size_t i = basis.span - p + j;
            if (i >= first && i < last) values[i - first] = basis.values[j];
        }
        for (size_t i = 0; i < values.size(); ++i)  // within its support [u_i, u_(i+p+1)]
            if (t >= r.knots[first + i] && t <= r.knots[first + i + p + 1]) lines[i].push_back(f.at(t, values[i]));
    }
    for (int pass = 0; pass < 2; ++pass)  // the inactive ones first, thin and faint; the active ones on top
        for (size_t i = 0; i < lines.size(); ++i) {
            const size_t index = first + i;
            const bool active = index >= r.firstBasis && index <= r.firstBasis + p;
            if (active != (pass == 1) || lines[i].size() < 2) continue;
            const ImU32 col = active ? basisColour(index, basisCount) : ImGui::GetColorU32(ImGuiCol_TextDisabled, 0.7f);
            dl->AddPolyline(lines[i].data(), static_cast<int>(lines[i].size()), col, 0, active ? 2.0f : 1.0f);
        }
    for (size_t j = 0; j < r.values.size(); ++j) dl->AddCircleFilled(f.at(r.t, r.values[j]), 3.5f, basisColour(r.firstBasis + j, basisCount));
    muLine(f, r.t);
}

// The knot vector as a ruler under the plot: a tick per knot, repeated values stacked; a knot can be dragged.
void knotRuler(EditorState& s, MuPanelUi& ui, int ci, const MuReadout& r, const PlotFrame& plot, size_t lo, size_t hi) {
    const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
    const float tick = 5, height = 10 + tick * static_cast<float>(c.degree + 1);
    ImGui::InvisibleButton("knot ruler", ImVec2(plot.size.x, height));
    const ImVec2 origin = ImGui::GetItemRectMin();
    const float base = origin.y + 6;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddLine(ImVec2(plot.origin.x + 4, base), ImVec2(plot.origin.x + plot.size.x - 4, base), ImGui::GetColorU32(ImGuiCol_Text));
    // Where each knot is drawn: its x and its level in a stack of equal values.
    std::vector<ImVec2> at(hi - lo + 1);
    for (size_t i = lo; i <= hi; ++i) {
        size_t level = 0;
        while (i - level > lo && r.knots[i - level - 1] == r.knots[i]) ++level;
        at[i - lo] = ImVec2(plot.at(r.knots[i], 0).x, base + 3 + tick * static_cast<float>(level));
    }
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    auto nearest = [&]() {
        size_t best = lo;
        float bestD = 1e30f;
        for (size_t i = lo; i <= hi; ++i) {
            const float dx = at[i - lo].x - mouse.x, dy = at[i - lo].y - mouse.y;
            const float d2 = dx * dx + 0.25f * dy * dy;
            if (d2 < bestD) bestD = d2, best = i;
        }
        return std::pair<size_t, float>(best, std::sqrt(bestD));
    };
    const bool editable = !c.closed;
    std::optional<size_t> hot;
    if (ui.knotDrag && ui.knotDrag->curve == ci) hot = ui.knotDrag->knot;
    else if (ImGui::IsItemHovered()) {
        const auto [i, dist] = nearest();
        if (dist < 8) hot = i;
    }
    if (editable && ImGui::IsItemActivated() && hot) {
        ui.knotDrag = beginKnotDrag(s, ci, *hot);
        ui.knotGrab = r.knots[*hot] - plot.xAt(mouse.x);
    }
    if (ui.knotDrag && ui.knotDrag->curve == ci && ImGui::IsItemActive()) {
        double u = plot.xAt(mouse.x) + ui.knotGrab;
        // Within 4 px of a neighbour's value, the knot takes it: the way to make a multiple knot by hand.
        const size_t k = ui.knotDrag->knot;
        const double snap = 4 * (plot.x1 - plot.x0) / std::max(1.0f, plot.size.x - 8);
        for (size_t n : {k - 1, k + 1})
            if (n < r.knots.size() && std::abs(u - r.knots[n]) < snap) u = r.knots[n];
        dragKnotTo(s, *ui.knotDrag, u);
    }
    if (ui.knotDrag && ui.knotDrag->curve == ci && ImGui::IsItemDeactivated()) {
        endKnotDrag(s, *ui.knotDrag);
        ui.knotDrag.reset();
    }
    const size_t p = static_cast<size_t>(c.degree), m = c.points.size();
    for (size_t i = lo; i <= hi; ++i) {
        const ImVec2 q = at[i - lo];
        const bool inDomain = i >= p && i <= m;
        const ImU32 col = hot && *hot == i ? ImGui::GetColorU32(ImGuiCol_ButtonActive)
                                           : ImGui::GetColorU32(inDomain ? ImGuiCol_Text : ImGuiCol_TextDisabled);
        dl->AddTriangleFilled(ImVec2(q.x, q.y - 3), ImVec2(q.x - 3.5f, q.y + tick - 3), ImVec2(q.x + 3.5f, q.y + tick - 3), col);
    }
    if (hot && (ImGui::IsItemHovered() || ImGui::IsItemActive()))
        ImGui::SetTooltip("u_%zu = %s%s", *hot, formatShortest(r.knots[*hot]).c_str(),
                          editable ? "  (drag along the ruler)" : "  (periodic uniform: fixed)");
}

void knotTable(EditorState& s, int ci, const MuReadout& r) {
    const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
    const std::string title = "Knot vector: " + std::to_string(r.knots.size()) + " values" +
                              (c.closed ? " (periodic uniform)" : c.knots.empty() ? " (clamped uniform)" : "");
    if (!ImGui::TreeNode("knots", "%s", title.c_str())) return;
    if (!c.closed && !c.knots.empty() && ImGui::SmallButton("Reset to clamped uniform")) {
        Curve reset = c;
        reset.knots.clear();
        replaceCurve(s, ci, std::move(reset), "reset the knots");
    }
    if (beginTable("knot table", 2, r.knots.size())) {
        ImGui::TableSetupScrollFreeze(0, 1);
        column("i", 0.5f);
        column("u_i", 3.0f);
        ImGui::TableHeadersRow();
        ImGuiListClipper clip;
        clip.Begin(static_cast<int>(r.knots.size()));
        while (clip.Step())
            for (int k = clip.DisplayStart; k < clip.DisplayEnd; ++k) {
                const size_t i = static_cast<size_t>(k);
                ImGui::TableNextRow();
                cell(std::to_string(i));
                ImGui::TableNextColumn();
                if (c.closed) {
                    ImGui::TextUnformatted(formatShortest(r.knots[i]).c_str());
                    continue;
                }
                double u = r.knots[i];
                ImGui::PushID(k);
                ImGui::SetNextItemWidth(-1);
                if (ImGui::InputDouble("##u", &u, 0, 0, "%.6g", ImGuiInputTextFlags_EnterReturnsTrue)) setKnot(s, ci, i, u);
                ImGui::PopID();
            }
        ImGui::EndTable();
    }
    ImGui::TreePop();
}

void bsplineSection(EditorState& s, MuPanelUi& ui, int ci, const MuReadout& r) {
    const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
    const size_t p = static_cast<size_t>(c.degree);
    const bool rational = !c.weights.empty();
    ImGui::TextWrapped("%s of degree %zu: C(t) = %s, t = %s in span [u_%zu, u_%zu)", rational ? "NURBS" : "B-spline", p,
                       rational ? "sum N_i w_i P_i / sum N_i w_i" : "sum N_i,p(t) P_i", formatForReading(r.t, readingScale(r.knots), 5).c_str(),
                       r.span, r.span + 1);
    const auto [lo, hi] = knotWindow(r);
    const PlotFrame f = plotFrame("bspline basis", r.knots[lo], r.knots[hi], 0, 1);
    bsplinePlot(c, r, f, lo, hi);
    knotRuler(s, ui, ci, r, f, lo, hi);
    if (hi - lo + 1 < r.knots.size()) ImGui::TextDisabled("knots %zu..%zu of %zu shown", lo, hi, r.knots.size());
    const Curve& now = s.doc.curves[static_cast<size_t>(ci)];  // a drag may have changed the knots this frame
    if (!hasKnotVector(now.kind) || curveProblem(now)) return;
    const double scale = readingScale(now.points);
    const int cols = rational ? 4 : 3;
    ImGui::Text("the %zu active basis functions at t:", p + 1);
    if (beginTable("bspline values", cols, r.values.size())) {
        column("i", 0.6f);
        column("N_i,p(t)", 1.3f);
        if (rational) column("w_i", 0.9f);
        column("P_i", 3.0f);
        ImGui::TableHeadersRow();
        const size_t basisCount = r.knots.size() - p - 1;
        for (size_t j = 0; j < r.values.size(); ++j) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::PushStyleColor(ImGuiCol_Text, basisColour(r.firstBasis + j, basisCount));
            ImGui::Text("%zu", r.firstBasis + j);
            ImGui::PopStyleColor();
            cell(value(r.values[j]));
            if (rational) cell(value(r.weights[j]));
            cell(pointText(r.geometry[j], c.dim, scale));
        }
        ImGui::EndTable();
    }
    sumLine(r.values, "the N_i,p(t)");
    knotTable(s, ci, r);
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Entry point
// ---------------------------------------------------------------------------------------------------------

void muPanel(EditorState& s, MuPanelUi& ui) {
    if (!ImGui::CollapsingHeader("mu and the basis at mu", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const double lo = 0, hi = 1;
    // In ems, as the font grows with the monitor's scale and View > Font size: 60 and 70 px at 16 px, scale 1.
    const float em = ImGui::GetFontSize(), button = 3.75f * em;
    ImGui::SetNextItemWidth(-4.375f * em);
    ImGui::SliderScalar("##mu", ImGuiDataType_Double, &s.focus.mu, &lo, &hi, "mu = %.3f");
    ImGui::SameLine();
    if (ImGui::Button(s.playing ? "Pause" : "Play", ImVec2(button, 0))) {
        s.playing = !s.playing;
        if (s.playing) s.style.layers.construction = true;
    }
    const int ci = s.focus.selection.curve;
    if (ci < 0 || ci >= static_cast<int>(s.doc.curves.size())) {
        ImGui::TextDisabled("select a curve to see its basis at mu");
        ui.knotDrag.reset();
        return;
    }
    const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
    const std::optional<MuReadout> r = muReadout(c, s.focus.mu);
    if (!r) {
        ImGui::TextDisabled("the curve is not valid: nothing to show at mu");
        return;
    }
    ImGui::TextWrapped("C(%s) = %s", formatForReading(r->t, std::max(std::abs(curveDomain(c).t0), std::abs(curveDomain(c).t1)), 5).c_str(),
                       pointText(r->point, c.dim, readingScale(c.points)).c_str());
    switch (r->basis) {
        case MuBasis::Bernstein: bernsteinSection(c, *r); break;
        case MuBasis::Hermite: hermiteSection(c, *r); break;
        case MuBasis::Lagrange: lagrangeSection(c, *r); break;
        case MuBasis::Quadratic: quadraticSection(c, *r); break;
        case MuBasis::Parabola: parabolaSection(c, *r); break;
        case MuBasis::BSpline: bsplineSection(s, ui, ci, *r); break;
    }
}

}  // namespace splinelab
