// OSMesa core-profile context creation and GL loading for headless rendering; OSMesa is dlopen'ed here, on
// the first context, so that commands which never draw do not load it (nor LLVM, which it pulls in).
#include "platform/offscreen_context.hpp"

#include <dlfcn.h>

#include <glad/gl.h>
// glad's header guards out the system's GL/gl.h, which osmesa.h includes and which would define these.
#ifndef GLAPI
#define GLAPI extern
#endif
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif
// Only for the constants and the functions' types: nothing here links libOSMesa.
#include <GL/osmesa.h>

#include <vector>

namespace splinelab {

namespace {
constexpr int kPlaceholderSize = 16;
constexpr const char* kOsmesaLibrary = "libOSMesa.so.8";  // Debian: libosmesa6

// The four OSMesa entry points we call, looked up once per process. The library stays loaded until exit:
// Mesa keeps global state (and glad's function pointers point into it).
struct OsmesaApi {
    decltype(&OSMesaCreateContextAttribs) createContextAttribs = nullptr;
    decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
    decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;
    decltype(&OSMesaDestroyContext) destroyContext = nullptr;
    std::string error;  // empty when every entry point was found
};

template <class Fn>
bool lookUp(void* library, const char* name, Fn& fn, std::string& error) {
    fn = reinterpret_cast<Fn>(dlsym(library, name));
    if (!fn && error.empty()) error = std::string(kOsmesaLibrary) + " has no " + name;
    return fn != nullptr;
}

const OsmesaApi& osmesa() {
    static const OsmesaApi api = [] {
        OsmesaApi a;
        void* library = dlopen(kOsmesaLibrary, RTLD_NOW | RTLD_LOCAL);
        if (!library) {
            const char* why = dlerror();
            a.error = std::string("cannot load ") + kOsmesaLibrary + " (Debian package libosmesa6)" +
                      (why ? std::string(": ") + why : std::string());
            return a;
        }
        lookUp(library, "OSMesaCreateContextAttribs", a.createContextAttribs, a.error);
        lookUp(library, "OSMesaMakeCurrent", a.makeCurrent, a.error);
        lookUp(library, "OSMesaGetProcAddress", a.getProcAddress, a.error);
        lookUp(library, "OSMesaDestroyContext", a.destroyContext, a.error);
        return a;
    }();
    return api;
}

GLADapiproc osmesaLoad(const char* name) {
    return reinterpret_cast<GLADapiproc>(osmesa().getProcAddress(name));
}
}  // namespace

struct OffscreenContext::Impl {
    OSMesaContext ctx = nullptr;
    std::vector<unsigned char> placeholder = std::vector<unsigned char>(kPlaceholderSize * kPlaceholderSize * 4);
};

std::unique_ptr<OffscreenContext> OffscreenContext::create(std::string& error) {
    const OsmesaApi& api = osmesa();
    if (!api.error.empty()) {
        error = api.error;
        return nullptr;
    }
    const int attribs[] = {OSMESA_FORMAT,                OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,            24,
                           OSMESA_STENCIL_BITS,          8,
                           OSMESA_PROFILE,               OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3,
                           0};
    std::unique_ptr<OffscreenContext> result(new OffscreenContext);
    result->impl_ = std::make_unique<Impl>();
    result->impl_->ctx = api.createContextAttribs(attribs, nullptr);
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
    if (impl_ && impl_->ctx) osmesa().destroyContext(impl_->ctx);
}

bool OffscreenContext::makeCurrent() {
    return osmesa().makeCurrent(impl_->ctx, impl_->placeholder.data(), GL_UNSIGNED_BYTE, kPlaceholderSize,
                                kPlaceholderSize) == GL_TRUE;
}

}  // namespace splinelab
