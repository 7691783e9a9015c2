// The mapping between world units (y up) and pixels (y down, origin at the top-left corner of the image).
// Pure math, no GL: the renderer, the render command and the editor's picking all use this one mapping.
// The view shows the world in a canvas: the whole image for `render`, the rectangle of the editor's window
// that its menu bar, sidebar and status bar leave free.
#pragma once

#include <algorithm>

#include <glm/common.hpp>
#include <glm/vec2.hpp>

#include "curves/axis_map.hpp"
#include "curves/point.hpp"

namespace splinelab {

// A rectangle of whole pixels in an image: columns [origin.x, origin.x + size.x), rows likewise (y down).
struct PixelRect {
    glm::ivec2 origin{0, 0};
    glm::ivec2 size{1, 1};

    glm::dvec2 centre() const { return glm::dvec2(origin) + glm::dvec2(size) * 0.5; }
    bool contains(glm::dvec2 p) const {  // p in continuous pixel coordinates, edges included
        return p.x >= origin.x && p.y >= origin.y && p.x <= origin.x + size.x && p.y <= origin.y + size.y;
    }
    bool operator==(const PixelRect&) const = default;
};

// Pixel coordinates are continuous: the image spans [0, W] x [0, H], the centre of pixel (col, row) is at
// (col + 0.5, row + 0.5). The scale is the same along x and y (circles stay round). The canvas is the
// rectangle [origin, origin + size] of the image; its centre shows the world point center.
struct ViewTransform {
    glm::dvec2 center{0, 0};   // the world point at the centre of the canvas
    double scale = 1;          // pixels per world unit, > 0
    glm::ivec2 size{1, 1};     // the canvas in pixels (for a window: framebuffer pixels, not screen coordinates)
    glm::ivec2 origin{0, 0};   // the canvas's top-left corner in the image (0, 0: the canvas is the image)

    // The view box fitted into a W x H image with its aspect kept, centred, y up. When the aspects match,
    // world (x, y) lands at column (x - x0) / (x1 - x0) * W and row (y1 - y) / (y1 - y0) * H from the top.
    static ViewTransform fit(const Box2& view, glm::ivec2 size) { return fitInto(view, PixelRect{{0, 0}, size}); }
    // The same rule in a canvas of the image: world (x, y) lands at canvas.origin + where fit(view,
    // canvas.size) puts it, so the editor's canvas shows what `render` at the canvas's size shows.
    static ViewTransform fitInto(const Box2& view, PixelRect canvas) {
        ViewTransform v;
        v.size = glm::max(canvas.size, glm::ivec2(1));
        v.origin = canvas.origin;
        v.center = (view.min + view.max) * 0.5;
        const double w = std::max(view.max.x - view.min.x, 1e-300);
        const double h = std::max(view.max.y - view.min.y, 1e-300);
        v.scale = std::min(v.size.x / w, v.size.y / h);
        return v;
    }

    PixelRect canvas() const { return {origin, size}; }
    glm::dvec2 canvasCentre() const { return glm::dvec2(origin) + glm::dvec2(size) * 0.5; }

    glm::dvec2 worldToPixel(glm::dvec2 w) const {
        const glm::dvec2 c = canvasCentre();
        return {c.x + (w.x - center.x) * scale, c.y - (w.y - center.y) * scale};
    }
    glm::dvec2 worldToPixel(const Point& p) const { return worldToPixel(glm::dvec2(p.x, p.y)); }  // z ignored
    glm::dvec2 pixelToWorld(glm::dvec2 p) const {
        const glm::dvec2 c = canvasCentre();
        return {center.x + (p.x - c.x) / scale, center.y - (p.y - c.y) / scale};
    }
    // worldToPixel as a per-axis affine map, for flattening curves in pixels: x s + (Cx - cx s), -y s + (Cy + cy s),
    // C the canvas's centre in the image.
    AxisMap toPixels() const {
        const glm::dvec2 c = canvasCentre();
        return AxisMap{Point(scale, -scale, 1.0), Point(c.x - center.x * scale, c.y + center.y * scale, 0.0)};
    }
    double pixelsToWorld(double px) const { return px / scale; }  // a length, e.g. a pick radius
    double worldToPixels(double w) const { return w * scale; }

    // Zoom by factor (> 1 magnifies) keeping the world point under pixel where it is (wheel zoom at the cursor).
    ViewTransform zoomedAbout(glm::dvec2 pixel, double factor) const {
        const glm::dvec2 w = pixelToWorld(pixel);
        ViewTransform v = *this;
        v.scale = scale * factor;
        const glm::dvec2 c = canvasCentre();
        v.center = {w.x - (pixel.x - c.x) / v.scale, w.y + (pixel.y - c.y) / v.scale};
        return v;
    }
    // Moves the picture by pixelDelta (a drag by (dx, dy) pixels moves the content with the cursor).
    ViewTransform panned(glm::dvec2 pixelDelta) const {
        ViewTransform v = *this;
        v.center = {center.x - pixelDelta.x / scale, center.y + pixelDelta.y / scale};
        return v;
    }
    // The same centre and scale on a canvas of another size (a window resize shows more, not bigger).
    ViewTransform resized(glm::ivec2 newSize) const { return movedTo(PixelRect{origin, newSize}); }
    // The same centre and scale in another canvas: the world point at the canvas's centre stays at its centre.
    ViewTransform movedTo(PixelRect canvas) const {
        ViewTransform v = *this;
        v.size = glm::max(canvas.size, glm::ivec2(1));
        v.origin = canvas.origin;
        return v;
    }
    // The world rectangle the canvas shows (at least the fitted view box; more along the longer side).
    Box2 visibleWorld() const {
        const glm::dvec2 half{size.x * 0.5 / scale, size.y * 0.5 / scale};
        return {center - half, center + half};
    }

    bool operator==(const ViewTransform&) const = default;
};

}  // namespace splinelab
