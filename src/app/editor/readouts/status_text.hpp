// What the status bar reads out besides its message: the cursor's world coordinates and the point under it, named
// as the user reads them.
#pragma once

#include <string>

#include "editor/model/editor_state.hpp"

namespace splinelab {

// A point's name as the user reads it: "P3 of curve "arch"" (control points of the approximating kinds, as the
// labels layer and the points table spell them), "knot 3 of curve "arch"" (the interpolating kinds), "gradient
// of knot 3 of curve "arch"" (a hermite handle); unnamed curves are "curve 2". Empty for a reference that is not
// in the document.
std::string pointName(const Document& doc, const PointRef& ref);
// A world coordinate to the digits a pixel resolves at this scale (pixels per world unit): 0.01 at 50 px per
// unit, whole numbers at 0.5; never "-0", never an exponent for |v| below 1e15.
std::string formatCoordinate(double v, double pixelsPerUnit);
// "x 3.25, y -1.50": the world point under the cursor on the canvas; empty when the cursor is not on it.
std::string cursorWorldText(const EditorState& s);
// The point being dragged, else the one hovered: its name and coordinates ("knot 1 of curve "h": (400, 400)";
// a handle shows its gradient). Empty when there is none.
std::string pointUnderCursorText(const EditorState& s);

}  // namespace splinelab
