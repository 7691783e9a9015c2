// The GL backend of the renderer: shader programs, the per-curve stroke cache, and the two-pass stroke
// drawing that composites each batch as the union of its capsules.
//
// [SECTION] Shaders
// [SECTION] Offscreen buffers
// [SECTION] Drawing
#include "render/renderer.hpp"

#include <glad/gl.h>

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>

#include "render/stroke_cache.hpp"

namespace splinelab {

namespace shaders {
extern const std::string_view stroke_vert_glsl, stroke_frag_glsl, marker_vert_glsl, marker_frag_glsl;
}

static_assert(sizeof(StrokeSegment) == 5 * sizeof(float), "StrokeSegment is uploaded as it is");

namespace {

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Shaders
// ---------------------------------------------------------------------------------------------------------

GLuint compileShader(GLenum type, std::string_view source, std::string_view name, std::string& error) {
    const GLuint s = glCreateShader(type);
    const char* text = source.data();
    const GLint length = static_cast<GLint>(source.size());
    glShaderSource(s, 1, &text, &length);
    glCompileShader(s);
    GLint ok = GL_FALSE;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024] = {};
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        error = std::string("shader ") + std::string(name) + " does not compile: " + log;
        glDeleteShader(s);
        return 0;
    }
    return s;
}

GLuint linkProgram(std::string_view vs, std::string_view fs, std::string_view name, std::string& error) {
    const GLuint v = compileShader(GL_VERTEX_SHADER, vs, name, error);
    if (!v) return 0;
    const GLuint f = compileShader(GL_FRAGMENT_SHADER, fs, name, error);
    if (!f) {
        glDeleteShader(v);
        return 0;
    }
    const GLuint p = glCreateProgram();
    glAttachShader(p, v);
    glAttachShader(p, f);
    glLinkProgram(p);
    glDeleteShader(v);
    glDeleteShader(f);
    GLint ok = GL_FALSE;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[1024] = {};
        glGetProgramInfoLog(p, sizeof log, nullptr, log);
        error = std::string("program ") + std::string(name) + " does not link: " + log;
        glDeleteProgram(p);
        return 0;
    }
    return p;
}

struct GpuMarker {
    glm::vec2 centre;
    glm::vec3 shape;  // radius, shape, outline width
    glm::vec4 fill, outline;
};
static_assert(sizeof(GpuMarker) == 13 * sizeof(float));

// Fills the unused part of a chunk's slot: a zero-length capsule far outside any image draws nothing.
constexpr StrokeSegment kNullSegment{glm::vec2(-1e5f), glm::vec2(-1e5f), 0};

using InstanceRange = std::pair<std::size_t, std::size_t>;  // first instance, count

// A software rasteriser (llvmpipe) bins each draw into a scene of its own memory and queues scenes faster than
// its threads rasterise them: a long run of draws would queue them all (hundreds of MB for 10^6 instances).
// After each piece's worth of instances the throttle waits for the fence it set kPiecesInFlight pieces
// before, so a few pieces are in flight at most; a GPU is long done with them, and a frame of fewer
// instances never waits.
constexpr int kPiecesInFlight = 2;
class PieceThrottle {
public:
    explicit PieceThrottle(std::size_t piece) : piece_(piece) {}
    PieceThrottle(const PieceThrottle&) = delete;
    PieceThrottle& operator=(const PieceThrottle&) = delete;
    ~PieceThrottle() {
        for (GLsync f : fences_)
            if (f) glDeleteSync(f);
    }
    void sent(std::size_t instances) {
        since_ += instances;
        if (since_ < piece_) return;
        since_ = 0;
        GLsync& slot = fences_[next_];
        if (slot) {
            glClientWaitSync(slot, GL_SYNC_FLUSH_COMMANDS_BIT, GL_TIMEOUT_IGNORED);
            glDeleteSync(slot);
        }
        slot = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
        glFlush();
        next_ = (next_ + 1) % kPiecesInFlight;
    }

private:
    std::size_t piece_, since_ = 0;
    GLsync fences_[kPiecesInFlight] = {};
    int next_ = 0;
};

}  // namespace

struct Renderer::Impl {
    GLuint strokeProgram = 0, markerProgram = 0;
    GLint sViewport = -1, sHalfWidth = -1, sAlphaScale = -1, sColour = -1, sDash = -1, mViewport = -1;
    GLuint strokeVao = 0, markerVao = 0, streamVbo = 0;
    GLuint fbo = 0, colourRb = 0, depthRb = 0;
    int fboWidth = 0, fboHeight = 0;
    RendererOptions options;
    StrokeCache cache;
    std::vector<StrokeSegment> staging;
    std::vector<InstanceRange> runs;
    // One piece of what is made as it is drawn (a few chunks' strokes, a piece of a PointBatch).
    std::vector<StrokeSegment> pieceSegments;
    std::vector<Marker> pieceMarkers;
    std::vector<GpuMarker> pieceGpu;

    void freeReleased() {
        for (std::uint32_t b : cache.takeReleased()) {
            const GLuint name = b;
            glDeleteBuffers(1, &name);
        }
    }

    ~Impl() {
        cache.clear();
        freeReleased();
        if (fbo) glDeleteFramebuffers(1, &fbo);
        if (colourRb) glDeleteRenderbuffers(1, &colourRb);
        if (depthRb) glDeleteRenderbuffers(1, &depthRb);
        if (streamVbo) glDeleteBuffers(1, &streamVbo);
        if (strokeVao) glDeleteVertexArrays(1, &strokeVao);
        if (markerVao) glDeleteVertexArrays(1, &markerVao);
        if (strokeProgram) glDeleteProgram(strokeProgram);
        if (markerProgram) glDeleteProgram(markerProgram);
    }

    // -----------------------------------------------------------------------------------------------------
    // [SECTION] Offscreen buffers
    // -----------------------------------------------------------------------------------------------------

    // Our own colour + depth/stencil buffers at the target's size: the picture does not depend on how the
    // window's or the offscreen context's framebuffer was configured, so a golden image shows what a user sees.
    void ensureFramebuffer(int w, int h) {
        if (fbo && w == fboWidth && h == fboHeight) return;
        if (!fbo) {
            glGenFramebuffers(1, &fbo);
            glGenRenderbuffers(1, &colourRb);
            glGenRenderbuffers(1, &depthRb);
        }
        glBindRenderbuffer(GL_RENDERBUFFER, colourRb);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
        glBindRenderbuffer(GL_RENDERBUFFER, depthRb);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colourRb);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depthRb);
        assert(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
        fboWidth = w;
        fboHeight = h;
    }

    // -----------------------------------------------------------------------------------------------------
    // [SECTION] Drawing
    // -----------------------------------------------------------------------------------------------------

    // Each segment is a capsule whose fragment writes its coverage as depth. Pass 1 keeps the best coverage
    // per pixel in the depth buffer; pass 2 draws only fragments with that coverage, the first one per pixel
    // (stencil). So a batch blends once per pixel: joins of any angle show no seams, gaps or dark spots.
    // feed(send) gives the batch's segments, once per pass, as calls send(vbo, first, count) (count segments
    // from the first-th in vbo); the order does not matter, as long as both passes see all of them.
    // Returns the segments of the first pass.
    template <class Feed>
    std::size_t drawStrokes(const StrokeStyle& style, glm::vec2 viewport, Feed&& feed) {
        glDepthMask(GL_TRUE);
        glStencilMask(0xFF);
        glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

        glUseProgram(strokeProgram);
        glUniform2f(sViewport, viewport.x, viewport.y);
        glUniform1f(sHalfWidth, std::max(style.widthPx, 1.0f) * 0.5f);
        glUniform1f(sAlphaScale, std::clamp(style.widthPx, 0.0f, 1.0f));
        glUniform4f(sColour, style.colour.r, style.colour.g, style.colour.b, style.colour.a);
        glUniform2f(sDash, style.dashPx, style.gapPx);
        glBindVertexArray(strokeVao);
        PieceThrottle throttle(options.pieceInstances);
        std::size_t drawn = 0;
        // GL 3.3 has no base instance: each piece points the instanced attributes at its first segment.
        auto send = [&](GLuint vbo, std::size_t first, std::size_t count) {
            glBindBuffer(GL_ARRAY_BUFFER, vbo);
            const GLsizei stride = sizeof(StrokeSegment);
            for (std::size_t done = 0; done < count; done += options.pieceInstances) {
                const std::size_t n = std::min(options.pieceInstances, count - done);
                const std::size_t base = (first + done) * sizeof(StrokeSegment);
                glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(base));
                glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(base + 2 * sizeof(float)));
                glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(base + 4 * sizeof(float)));
                glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(n));
                throttle.sent(n);
                drawn += n;
            }
        };

        glEnable(GL_DEPTH_TEST);
        glEnable(GL_STENCIL_TEST);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glDepthFunc(GL_LESS);
        glStencilFunc(GL_ALWAYS, 0, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        feed(send);
        const std::size_t firstPass = drawn;

        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_FALSE);
        glDepthFunc(GL_EQUAL);
        glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        feed(send);

        glDisable(GL_DEPTH_TEST);
        glDisable(GL_STENCIL_TEST);
        glDepthMask(GL_TRUE);
        return firstPass;
    }

    // Sends segments through the stream buffer (respecified each time: the driver keeps the old storage for
    // the draws still using it) and draws them.
    template <class Send>
    void streamSegments(std::span<const StrokeSegment> segments, Send& send) {
        if (segments.empty()) return;
        glBindBuffer(GL_ARRAY_BUFFER, streamVbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(segments.size() * sizeof(StrokeSegment)), segments.data(),
                     GL_STREAM_DRAW);
        send(streamVbo, 0, segments.size());
    }

    // Draws markers in order (they blend in drawing order), a piece at a time: next(out, max) appends up to
    // max of the next markers to out and returns how many. Returns the markers drawn.
    template <class Next>
    std::size_t drawMarkers(glm::vec2 viewport, Next&& next) {
        glUseProgram(markerProgram);
        glUniform2f(mViewport, viewport.x, viewport.y);
        glBindVertexArray(markerVao);
        const GLsizei stride = sizeof(GpuMarker);
        glBindBuffer(GL_ARRAY_BUFFER, streamVbo);
        PieceThrottle throttle(options.pieceInstances);
        std::size_t drawn = 0;
        for (;;) {
            pieceMarkers.clear();
            if (next(pieceMarkers, options.pieceInstances) == 0) break;
            pieceGpu.clear();
            for (const Marker& m : pieceMarkers)
                pieceGpu.push_back({m.centre, {m.radiusPx, static_cast<float>(m.shape), m.outlineWidthPx}, m.fill, m.outline});
            glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(pieceGpu.size() * sizeof(GpuMarker)), pieceGpu.data(),
                         GL_STREAM_DRAW);
            glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(GpuMarker, centre)));
            glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(GpuMarker, shape)));
            glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(GpuMarker, fill)));
            glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(GpuMarker, outline)));
            glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(pieceGpu.size()));
            throttle.sent(pieceGpu.size());
            drawn += pieceGpu.size();
        }
        return drawn;
    }

    // Sends curve i's changed chunks to its buffer: the dirty ranges of chunks in view, or, when a chunk outgrew
    // its slot, the whole buffer laid out again with room to grow. Returns the runs of consecutive chunks in
    // view (their slots are adjacent, and unused slot space draws nothing) and counts what it did.
    GLuint uploadCurve(int i, RenderStats& stats, std::size_t& segments) {
        CurveStrokes& cs = cache.curve(i);
        runs.clear();
        segments = 0;
        if (!cs.backendHandle) {
            GLuint name = 0;
            glGenBuffers(1, &name);
            cs.backendHandle = name;
            cs.relayout = true;
        }
        const GLuint vbo = cs.backendHandle;
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        bool relayout = cs.relayout;
        for (const StrokeChunk& k : cs.chunks) relayout = relayout || (k.built && k.segments.size() > k.slotCapacity);
        bool uploaded = false;
        if (relayout) {
            std::size_t total = 0;
            for (StrokeChunk& k : cs.chunks) {
                const std::size_t n = k.built ? k.segments.size() : 0;
                k.slotOffset = total;
                k.slotCapacity = n + n / 4 + 16;
                total += k.slotCapacity;
            }
            staging.assign(total, kNullSegment);
            for (StrokeChunk& k : cs.chunks) {
                if (k.built) std::copy(k.segments.begin(), k.segments.end(), staging.begin() + static_cast<std::ptrdiff_t>(k.slotOffset));
                k.slotCount = k.built ? k.segments.size() : 0;
                k.dirtyFrom = k.dirtyTo = 0;
            }
            glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(total * sizeof(StrokeSegment)), staging.data(), GL_DYNAMIC_DRAW);
            stats.bytesUploaded += total * sizeof(StrokeSegment);
            std::vector<StrokeSegment>().swap(staging);  // a whole layout is rare: do not keep its size
            cs.relayout = false;
            uploaded = true;
        } else {
            for (StrokeChunk& k : cs.chunks) {
                if (!k.built) continue;
                if (k.dirtyFrom < k.dirtyTo) {
                    const std::size_t to = std::min(k.dirtyTo, k.segments.size());
                    if (k.dirtyFrom < to) {
                        glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>((k.slotOffset + k.dirtyFrom) * sizeof(StrokeSegment)),
                                        static_cast<GLsizeiptr>((to - k.dirtyFrom) * sizeof(StrokeSegment)), k.segments.data() + k.dirtyFrom);
                        stats.bytesUploaded += (to - k.dirtyFrom) * sizeof(StrokeSegment);
                    }
                    uploaded = true;
                }
                if (k.segments.size() < k.slotCount) {  // it shrank: what it no longer uses draws nothing
                    staging.assign(k.slotCount - k.segments.size(), kNullSegment);
                    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>((k.slotOffset + k.segments.size()) * sizeof(StrokeSegment)),
                                    static_cast<GLsizeiptr>(staging.size() * sizeof(StrokeSegment)), staging.data());
                    stats.bytesUploaded += staging.size() * sizeof(StrokeSegment);
                    uploaded = true;
                }
                k.slotCount = k.segments.size();
                k.dirtyFrom = k.dirtyTo = 0;
            }
        }
        if (uploaded) ++stats.curveUploads;
        // A chunk out of view (or not built) breaks a run: its slot may hold another view's segments.
        std::size_t runSlotEnd = 0;
        bool runOpen = false;
        for (const StrokeChunk& k : cs.chunks) {
            if (!k.inView || !k.built || k.slotCount == 0) {
                runOpen = false;
                continue;
            }
            segments += k.slotCount;
            if (runOpen && runSlotEnd == k.slotOffset) runs.back().second = k.slotOffset + k.slotCount - runs.back().first;
            else runs.push_back({k.slotOffset, k.slotCount});
            runOpen = true;
            runSlotEnd = k.slotOffset + k.slotCapacity;
        }
        return vbo;
    }
};

std::unique_ptr<Renderer> Renderer::create(std::string& error, const RendererOptions& options) {
    std::unique_ptr<Renderer> r(new Renderer);
    r->impl_ = std::make_unique<Impl>();
    Impl& m = *r->impl_;
    m.options = options;
    m.options.pieceInstances = std::max<std::size_t>(options.pieceInstances, 1);
    m.cache.setKeepSegments(options.keepStrokes);
    m.strokeProgram = linkProgram(shaders::stroke_vert_glsl, shaders::stroke_frag_glsl, "stroke", error);
    if (!m.strokeProgram) return nullptr;
    m.markerProgram = linkProgram(shaders::marker_vert_glsl, shaders::marker_frag_glsl, "marker", error);
    if (!m.markerProgram) return nullptr;
    m.sViewport = glGetUniformLocation(m.strokeProgram, "uViewport");
    m.sHalfWidth = glGetUniformLocation(m.strokeProgram, "uHalfWidth");
    m.sAlphaScale = glGetUniformLocation(m.strokeProgram, "uAlphaScale");
    m.sColour = glGetUniformLocation(m.strokeProgram, "uColour");
    m.sDash = glGetUniformLocation(m.strokeProgram, "uDash");
    m.mViewport = glGetUniformLocation(m.markerProgram, "uViewport");

    glGenBuffers(1, &m.streamVbo);
    glGenVertexArrays(1, &m.strokeVao);
    glBindVertexArray(m.strokeVao);
    for (GLuint a = 0; a < 3; ++a) {
        glEnableVertexAttribArray(a);
        glVertexAttribDivisor(a, 1);
    }
    glGenVertexArrays(1, &m.markerVao);
    glBindVertexArray(m.markerVao);
    for (GLuint a = 0; a < 4; ++a) {
        glEnableVertexAttribArray(a);
        glVertexAttribDivisor(a, 1);
    }
    glBindVertexArray(0);
    if (glGetError() != GL_NO_ERROR) {
        error = "OpenGL error while setting up the renderer";
        return nullptr;
    }
    return r;
}

Renderer::~Renderer() = default;

void Renderer::clearCurveCache() {
    impl_->cache.clear();
    impl_->freeReleased();
}

void Renderer::draw(std::span<const Curve> curves, const ViewTransform& view, const SceneStyle& style,
                    const SceneFocus& focus, RenderTarget target, const SceneEdits* edits, const std::vector<CurveMarks>* marks) {
    Impl& m = *impl_;
    stats_ = {};
    m.cache.update(curves, view, style.tolerancePx, edits);
    m.freeReleased();
    stats_.patchesFlattened = m.cache.lastStats().patchesFlattened;
    const int w = std::max(target.width, 1), h = std::max(target.height, 1);
    const glm::vec2 viewport(w, h);
    m.ensureFramebuffer(w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, m.fbo);
    glViewport(0, 0, w, h);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glStencilMask(0xFF);

    const SceneGeometry scene = buildSceneGeometry(curves, view, style, focus, &m.cache, marks);
    glClearColor(scene.background.r, scene.background.g, scene.background.b, 1);
    glClearDepth(1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    // The canvas of an editor's window: what reaches past it would lie under the panels.
    const bool canvasOnly = view.origin != glm::ivec2(0) || view.size != glm::ivec2(w, h);
    if (canvasOnly) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(view.origin.x, h - view.origin.y - view.size.y, view.size.x, view.size.y);  // GL's rows go up
    }
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    // Premultiplied colour; the destination alpha stays 1 over the opaque background.
    glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);

    for (const DrawItem& item : scene.items) {
        if (const auto* strokes = std::get_if<StrokeBatch>(&item)) {
            if (strokes->segments.empty()) continue;
            glBindBuffer(GL_ARRAY_BUFFER, m.streamVbo);
            glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(strokes->segments.size() * sizeof(StrokeSegment)),
                         strokes->segments.data(), GL_STREAM_DRAW);
            stats_.strokeSegments += static_cast<int>(m.drawStrokes(strokes->style, viewport, [&](auto& send) {
                send(m.streamVbo, 0, strokes->segments.size());
            }));
        } else if (const auto* ref = std::get_if<CurveStrokeRef>(&item)) {
            if (m.options.keepStrokes) {
                std::size_t segments = 0;
                const GLuint vbo = m.uploadCurve(ref->curve, stats_, segments);
                if (!m.runs.empty())
                    m.drawStrokes(ref->style, viewport, [&](auto& send) {
                        for (const auto& [first, count] : m.runs) send(vbo, first, count);
                    });
                stats_.strokeSegments += static_cast<int>(segments);
                continue;
            }
            // Flattened as it is drawn, a few chunks at a time, once per pass.
            const CurveStrokes& cs = m.cache.curve(ref->curve);
            const Curve& curve = curves[static_cast<std::size_t>(ref->curve)];
            int patches = 0;
            const std::size_t drawn = m.drawStrokes(ref->style, viewport, [&](auto& send) {
                m.pieceSegments.clear();
                patches = 0;
                for (std::size_t j = 0; j < cs.chunks.size(); ++j) {
                    if (!cs.chunks[j].inView) continue;
                    patches += m.cache.flattenChunk(ref->curve, static_cast<int>(j), curve, m.pieceSegments);
                    if (m.pieceSegments.size() >= m.options.pieceInstances) {
                        m.streamSegments(m.pieceSegments, send);
                        m.pieceSegments.clear();
                    }
                }
                m.streamSegments(m.pieceSegments, send);
            });
            stats_.strokeSegments += static_cast<int>(drawn);
            stats_.patchesFlattened += patches;
        } else if (const auto* points = std::get_if<PointBatch>(&item)) {
            PointPieces pieces(*points, curves, view);
            if (pieces.size() == 0) continue;
            if (points->strokes()) {
                stats_.strokeSegments += static_cast<int>(m.drawStrokes(points->style, viewport, [&](auto& send) {
                    pieces.restart();
                    for (;;) {
                        m.pieceSegments.clear();
                        if (pieces.next(m.pieceSegments, m.options.pieceInstances) == 0) break;
                        m.streamSegments(m.pieceSegments, send);
                    }
                }));
            } else {
                stats_.markers += static_cast<int>(m.drawMarkers(viewport, [&](std::vector<Marker>& out, std::size_t max) {
                    return pieces.next(out, max);
                }));
            }
        } else if (const auto* markers = std::get_if<MarkerBatch>(&item)) {
            std::size_t next = 0;
            stats_.markers += static_cast<int>(m.drawMarkers(viewport, [&](std::vector<Marker>& out, std::size_t max) {
                const std::size_t n = std::min(max, markers->markers.size() - next);
                out.insert(out.end(), markers->markers.begin() + static_cast<std::ptrdiff_t>(next),
                           markers->markers.begin() + static_cast<std::ptrdiff_t>(next + n));
                next += n;
                return n;
            }));
        }
    }
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glBindVertexArray(0);
    glUseProgram(0);

    glBindFramebuffer(GL_READ_FRAMEBUFFER, m.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
}

ImageTarget::ImageTarget(int width, int height) : width_(std::max(width, 1)), height_(std::max(height, 1)) {
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    assert(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
}

ImageTarget::~ImageTarget() {
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteTextures(1, &texture_);
}

std::vector<std::uint8_t> readPixelsRgba(RenderTarget target) {
    const int w = std::max(target.width, 1), h = std::max(target.height, 1);
    std::vector<std::uint8_t> bottomUp(static_cast<size_t>(w) * h * 4), out(bottomUp.size());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    const size_t row = static_cast<size_t>(w) * 4;
    for (int y = 0; y < h; ++y) std::copy_n(bottomUp.data() + (h - 1 - y) * row, row, out.data() + y * row);
    return out;
}

}  // namespace splinelab
