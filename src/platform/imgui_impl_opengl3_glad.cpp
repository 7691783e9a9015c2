// Dear ImGui's OpenGL3 backend, as Debian ships its source, compiled against our glad loader so that it
// draws into whichever context (GLFW window or OSMesa) loaded GL.
#include <glad/gl.h>

#include SPLINELAB_IMGUI_GL3_SOURCE
