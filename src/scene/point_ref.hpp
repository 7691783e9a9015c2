// How the layers above the mathematics name a point of a document: the renderer rings it, the editor picks,
// drags and records it. Plain data, below both render and the editor.
#pragma once

namespace splinelab {

// A point the user can pick: curve `curve`'s points[index], or with handle = true the Hermite gradient
// handle of knot `index` (knot + gradient / 3).
struct PointRef {
    int curve = -1;
    int index = -1;
    bool handle = false;
    bool operator==(const PointRef&) const = default;
};

}  // namespace splinelab
