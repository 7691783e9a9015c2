// What the renderer should show and how: layers, theme, widths, tolerance, the comb's scale. No GL: the editor's
// panels edit these values directly. What the user points at (the selection, mu) is passed beside it (SceneFocus).
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "curves/flatten.hpp"

namespace splinelab {

enum class Theme { Light, Dark };

struct Layers {
    bool curve = true;          // the curves themselves
    bool points = true;         // knots (on the curve: filled discs) and control points (off it: hollow squares)
    bool polygon = true;        // Bezier kinds and bsplines: the control polygon, thin and dashed
    bool construction = false;  // Bezier kinds: de Casteljau's construction at mu, bsplines de Boor's; the point at mu
    bool tangents = true;       // Hermite: gradient lines knot -+ gradient / 3, the handle (knot + gradient / 3) marked
    bool grid = true;           // grid lines, axes and numeric labels
    bool labels = false;        // every point's name as the editor's points table spells it (P0, P1, ...) beside it
    bool comb = false;          // the curvature comb: teeth along the normal, combScale x curvature long, and their envelope
    bool badges = false;        // each joint's continuity as measure reports it ("C1", "C0 G1", ...) beside it
    bool weights = false;       // a bspline control point's weight ("w 0.7071") beside it, where it is not 1 (NURBS)
    bool influence = false;     // where the curve depends on the selected point: that t-range highlighted, its ends
                                // ticked, and a readout ("P6 moves t in [3, 7]: 4 of 9 spans") in the canvas's corner
    // measure's facts on the canvas, for the selected curve (every shown curve when none is selected):
    bool bounds = false;        // the curve's tight bounding box (curveBounds, of the drawn (x, y)), dashed
    bool extrema = false;       // a diamond at each local extremum of x or y (curveExtrema)
    bool inflections = false;   // a tick across the curve at each inflection (curveInflections)
    bool operator==(const Layers&) const = default;
};

// Names as the command line spells them ("curve", "points", "polygon", "construction", "tangents", "grid", "labels",
// "comb", "badges", "weights", "influence", "bounds", "extrema", "inflections");
// sets the layer and returns true, or returns false for an unknown name.
bool setLayerByName(Layers& layers, std::string_view name, bool on);

// Every layer with its name, in the order above: the editor's View menu lists them from here.
struct LayerField {
    std::string_view name;
    bool Layers::*member;
};
std::span<const LayerField> layerFields();

struct SceneStyle {
    Theme theme = Theme::Light;
    Layers layers;
    float lineWidthPx = 2.5f;                      // the curves' width; construction and polygon are thinner
    float pointRadiusPx = 5.5f;                    // markers of knots and control points
    double tolerancePx = kDefaultPixelTolerance;   // flattening: the drawn curve is within this of the truth
    double combScale = 0;                          // world units^2: a comb tooth is combScale x |curvature| long
                                                   // (world units); 0: defaultCombScale (scene_geometry.hpp) of
                                                   // the visible world
    bool operator==(const SceneStyle&) const = default;
};

}  // namespace splinelab
