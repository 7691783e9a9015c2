// A headless OpenGL 3.3 core context (OSMesa, software): no display, no window, deterministic output.
#pragma once

#include <memory>
#include <string>

namespace splinelab {

// Owns an OSMesa context. Rendering goes into framebuffer objects the caller creates; the context's own
// buffer is a tiny placeholder that nothing should read.
class OffscreenContext {
public:
    // Creates a core-profile 3.3 (or newer) context, makes it current and loads GL through glad.
    // On failure returns nullptr and sets error to one line saying why.
    static std::unique_ptr<OffscreenContext> create(std::string& error);
    ~OffscreenContext();
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    bool makeCurrent();                  // true on success; GL functions stay loaded
    const std::string& glVersion() const { return version_; }  // GL_VERSION of the context, e.g. "4.5 (Core Profile) Mesa 22.3.6"

private:
    OffscreenContext() = default;
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::string version_;
};

}  // namespace splinelab
