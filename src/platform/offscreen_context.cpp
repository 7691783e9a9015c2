// OSMesa core-profile context creation and GL loading for headless rendering.
#include "platform/offscreen_context.hpp"

#include <glad/gl.h>
// glad's header guards out the system's GL/gl.h, which osmesa.h includes and which would define these.
#ifndef GLAPI
#define GLAPI extern
#endif
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif
#include <GL/osmesa.h>

#include <vector>

namespace splinelab {

namespace {
constexpr int kPlaceholderSize = 16;

GLADapiproc osmesaLoad(const char* name) {
    return reinterpret_cast<GLADapiproc>(OSMesaGetProcAddress(name));
}
}  // namespace

struct OffscreenContext::Impl {
    OSMesaContext ctx = nullptr;
    std::vector<unsigned char> placeholder = std::vector<unsigned char>(kPlaceholderSize * kPlaceholderSize * 4);
};

std::unique_ptr<OffscreenContext> OffscreenContext::create(std::string& error) {
    const int attribs[] = {OSMESA_FORMAT,                OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,            24,
                           OSMESA_STENCIL_BITS,          8,
                           OSMESA_PROFILE,               OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3,
                           0};
    std::unique_ptr<OffscreenContext> result(new OffscreenContext);
    result->impl_ = std::make_unique<Impl>();
    result->impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!result->impl_->ctx) {
        error = "cannot create an OSMesa OpenGL 3.3 core context";
        return nullptr;
    }
    if (!result->makeCurrent()) {
        error = "cannot make the OSMesa context current";
        return nullptr;
    }
    if (!gladLoadGL(osmesaLoad)) {
        error = "cannot load OpenGL 3.3 core functions from OSMesa";
        return nullptr;
    }
    if (const GLubyte* v = glGetString(GL_VERSION)) result->version_ = reinterpret_cast<const char*>(v);
    return result;
}

OffscreenContext::~OffscreenContext() {
    if (impl_ && impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

bool OffscreenContext::makeCurrent() {
    return OSMesaMakeCurrent(impl_->ctx, impl_->placeholder.data(), GL_UNSIGNED_BYTE, kPlaceholderSize,
                             kPlaceholderSize) == GL_TRUE;
}

}  // namespace splinelab
