// The editor's view of the document: fitted to the canvas by render's rule, zoomed and panned by the user, the
// grid it snaps to, mu's animation, and which layers a document shows at first.
#pragma once

#include "editor/model/editor_state.hpp"

namespace splinelab {

// The box that fitView fits into the canvas: the document's view (effectiveView, what render fits into its
// picture, and which holds every point unless the document chose otherwise), grown when a gradient handle's
// diamond lies outside it, to hold them all with a margin of 5% of its larger side: a handle that the view
// leaves out would otherwise land under a panel (lecture stop 9's last knot).
Box2 viewToFit(const EditorState& s);
// viewToFit(s) fitted into the canvas by render's rule (aspect kept, centred): for a document whose markers are
// all in its view, the canvas shows what render draws in a picture of the canvas's size.
void fitView(EditorState& s);
// The canvas moved or changed size (a window resize, the sidebar dragged, shown or hidden): a view that follows
// the document is fitted again; a zoomed or panned one keeps its scale and the world point at the canvas's
// centre. Sizes below 1x1 become 1x1 (minimised windows).
void setCanvas(EditorState& s, PixelRect canvas);
void zoomAt(EditorState& s, glm::dvec2 pixel, double factor);
void panBy(EditorState& s, glm::dvec2 pixelDelta);
void advanceAnimation(EditorState& s, double seconds);        // mu while playing, wrapping over [0, 1]

// The grid spacing the renderer draws at this zoom: the minor lines when they are drawn, else the major ones.
double gridSnapStep(const ViewTransform& view);

// Point names help while they do not crowd the canvas: on for documents of at most kLabelsByDefaultMaxPoints points
// (every curve's, hidden ones included), off beyond.
inline constexpr size_t kLabelsByDefaultMaxPoints = 50;
bool labelsShownByDefault(const Document& doc);

}  // namespace splinelab
