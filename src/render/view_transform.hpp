// The mapping between world units (y up) and pixels (y down, origin at the top-left corner of the image).
// Pure math, no GL: the renderer, the render command and the editor's picking all use this one mapping.
#pragma once

#include <algorithm>

#include <glm/common.hpp>
#include <glm/vec2.hpp>

#include "curves/axis_map.hpp"
#include "curves/point.hpp"

namespace splinelab {

// Pixel coordinates are continuous: the image spans [0, W] x [0, H], the centre of pixel (col, row) is at
// (col + 0.5, row + 0.5). The scale is the same along x and y (circles stay round).
struct ViewTransform {
    glm::dvec2 center{0, 0};   // the world point at the centre of the image
    double scale = 1;          // pixels per world unit, > 0
    glm::ivec2 size{1, 1};     // the image in pixels (for a window: the framebuffer size, not the window size)

    // The view box fitted into a W x H image with its aspect kept, centred, y up. When the aspects match,
    // world (x, y) lands at column (x - x0) / (x1 - x0) * W and row (y1 - y) / (y1 - y0) * H from the top.
    static ViewTransform fit(const Box2& view, glm::ivec2 size) {
        ViewTransform v;
        v.size = glm::max(size, glm::ivec2(1));
        v.center = (view.min + view.max) * 0.5;
        const double w = std::max(view.max.x - view.min.x, 1e-300);
        const double h = std::max(view.max.y - view.min.y, 1e-300);
        v.scale = std::min(v.size.x / w, v.size.y / h);
        return v;
    }

    glm::dvec2 worldToPixel(glm::dvec2 w) const {
        return {size.x * 0.5 + (w.x - center.x) * scale, size.y * 0.5 - (w.y - center.y) * scale};
    }
    glm::dvec2 worldToPixel(const Point& p) const { return worldToPixel(glm::dvec2(p.x, p.y)); }  // z ignored
    glm::dvec2 pixelToWorld(glm::dvec2 p) const {
        return {center.x + (p.x - size.x * 0.5) / scale, center.y - (p.y - size.y * 0.5) / scale};
    }
    // worldToPixel as a per-axis affine map, for flattening curves in pixels: x s + (W/2 - cx s), -y s + (H/2 + cy s).
    AxisMap toPixels() const {
        return AxisMap{Point(scale, -scale, 1.0), Point(size.x * 0.5 - center.x * scale, size.y * 0.5 + center.y * scale, 0.0)};
    }
    double pixelsToWorld(double px) const { return px / scale; }  // a length, e.g. a pick radius
    double worldToPixels(double w) const { return w * scale; }

    // Zoom by factor (> 1 magnifies) keeping the world point under pixel where it is (wheel zoom at the cursor).
    ViewTransform zoomedAbout(glm::dvec2 pixel, double factor) const {
        const glm::dvec2 w = pixelToWorld(pixel);
        ViewTransform v = *this;
        v.scale = scale * factor;
        v.center = {w.x - (pixel.x - size.x * 0.5) / v.scale, w.y + (pixel.y - size.y * 0.5) / v.scale};
        return v;
    }
    // Moves the picture by pixelDelta (a drag by (dx, dy) pixels moves the content with the cursor).
    ViewTransform panned(glm::dvec2 pixelDelta) const {
        ViewTransform v = *this;
        v.center = {center.x - pixelDelta.x / scale, center.y + pixelDelta.y / scale};
        return v;
    }
    // The same centre and scale on an image of another size (a window resize shows more, not bigger).
    ViewTransform resized(glm::ivec2 newSize) const {
        ViewTransform v = *this;
        v.size = glm::max(newSize, glm::ivec2(1));
        return v;
    }
    // The world rectangle the image shows (at least the fitted view box; more along the longer side).
    Box2 visibleWorld() const {
        const glm::dvec2 half{size.x * 0.5 / scale, size.y * 0.5 / scale};
        return {center - half, center + half};
    }

    bool operator==(const ViewTransform&) const = default;
};

}  // namespace splinelab
