// The OpenGL 3.3 core renderer: draws curves with a ViewTransform and a SceneStyle into a RenderTarget.
// It never creates a context: src/platform makes one (a window or an offscreen context) and loads GL first.
//
// Typical use (headless; the editor does the same with Window and RenderTarget{0, fbWidth, fbHeight}):
//   auto ctx = OffscreenContext::create(err);               // src/platform
//   auto renderer = Renderer::create(err);
//   ImageTarget image(1280, 720);
//   renderer->draw(doc.curves, ViewTransform::fit(effectiveView(doc), {1280, 720}), style, {}, image.target());
//   std::vector<std::uint8_t> rgba = readPixelsRgba(image.target());
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "curves/curve.hpp"
#include "scene/scene_edits.hpp"
#include "render/scene_geometry.hpp"
#include "render/scene_style.hpp"
#include "render/view_transform.hpp"

namespace splinelab {

// Where to draw: a framebuffer object (0: the window's default framebuffer) and its size in pixels.
// Only its colour is written (by a blit), so it needs no depth or stencil buffer.
struct RenderTarget {
    unsigned framebuffer = 0;
    int width = 0, height = 0;
};

struct RenderStats {
    int curveUploads = 0;     // curves re-flattened and re-uploaded in the last draw (the others were cached)
    int patchesFlattened = 0; // patches of those curves flattened (a drag of one knot: at most 4)
    int strokeSegments = 0;   // segments drawn, curves included
    int markers = 0;
    std::size_t bytesUploaded = 0;  // curve stroke data sent to the GPU
};

// How a Renderer feeds the scene's geometry to GL. Either way it draws the same picture: only where the
// geometry waits between being made and being drawn differs.
struct RendererOptions {
    // true (the editor): curve strokes stay in per-curve GPU buffers between draws, and an edit re-flattens and
    // re-sends only what it changed. false (a one-off render): nothing is kept; each draw flattens the chunks in
    // view as it goes and sends them through one reused buffer, so memory does not grow with the document.
    bool keepStrokes = true;
    // Instances per draw call, and how many are sent between waits for the rasteriser: a software rasteriser
    // bins each draw into memory of its own (a few KB an instance) and would otherwise queue them all.
    // Tests make it tiny to check that pieces draw what one draw does.
    std::size_t pieceInstances = 4096;
};

class Renderer {
public:
    // Compiles the embedded shaders; needs a current GL 3.3 core context with GL loaded.
    // nullptr + one-line error on failure.
    static std::unique_ptr<Renderer> create(std::string& error, const RendererOptions& options = {});
    ~Renderer();  // frees GL objects: call with the same context current
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Draws the whole scene (clears to the theme's background) into target, inside the view's canvas (the
    // whole target when view.origin is 0 and view.size the target's size; nothing is drawn outside it). Curves' strokes are cached per patch (see StrokeCache): only the chunks of patches in view
    // are flattened, and when a curve changes only the patches its edit reaches are flattened and uploaded
    // again (with keepStrokes; without, every draw flattens what is in view and keeps none of it). Whatever
    // grows with the points (markers, handles, polygons) is made and sent a piece at a time. edits: what changed since the last draw (the editor keeps them); nullptr: each curve is compared
    // with a copy kept from the last draw. Leaves GL_FRAMEBUFFER bound to target.framebuffer, blending off,
    // and the viewport set to the target. marks: the measure layers' marks, made by the caller (see
    // buildSceneGeometry); nullptr: measured in the draw.
    void draw(std::span<const Curve> curves, const ViewTransform& view, const SceneStyle& style, const SceneFocus& focus,
              RenderTarget target,
              const SceneEdits* edits = nullptr, const std::vector<CurveMarks>* marks = nullptr);

    void clearCurveCache();                       // forget every cached curve stroke
    const RenderStats& lastStats() const { return stats_; }

private:
    Renderer() = default;
    struct Impl;
    std::unique_ptr<Impl> impl_;
    RenderStats stats_;
};

// An offscreen colour target: a framebuffer object with an RGBA8 texture (for headless rendering and tests).
class ImageTarget {
public:
    ImageTarget(int width, int height);  // needs a current context
    ~ImageTarget();
    ImageTarget(const ImageTarget&) = delete;
    ImageTarget& operator=(const ImageTarget&) = delete;
    RenderTarget target() const { return {framebuffer_, width_, height_}; }
    unsigned texture() const { return texture_; }

private:
    unsigned framebuffer_ = 0, texture_ = 0;
    int width_ = 0, height_ = 0;
};

// The target's pixels as RGBA8, top row first (PNG order): width * height * 4 bytes.
std::vector<std::uint8_t> readPixelsRgba(RenderTarget target);

}  // namespace splinelab
