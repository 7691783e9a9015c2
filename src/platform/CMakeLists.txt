# The only code that names GLFW or OSMesa or makes a GL context: the GLFW window (its input as platform-neutral
# events), the OSMesa offscreen context, and Dear ImGui's set-up and backends for both. Contexts load GL
# through the generated glad loader. Nothing else links GLFW or OSMesa.
include(${PROJECT_SOURCE_DIR}/cmake/GlLoader.cmake)

pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# Dear ImGui itself (Debian's libimgui), by a name the editor's panels can link from their own folder.
add_library(splinelab_imgui INTERFACE)
target_link_libraries(splinelab_imgui INTERFACE PkgConfig::IMGUI)

add_library(splinelab_platform STATIC
  offscreen_context.cpp
  window.cpp
  glfw_input.cpp
  ui_context.cpp
)
splinelab_include_root(splinelab_platform platform)
target_link_libraries(splinelab_platform PUBLIC glm::glm
                      PRIVATE splinelab_gl splinelab_imgui_gl splinelab_imgui PkgConfig::GLFW3 PkgConfig::OSMESA)

# Debian's libimgui.a carries a prebuilt imgui_impl_opengl3.o that loads GL through libGL/GLX and cannot
# reach an OSMesa context; we compile the source Debian ships against glad instead. Because our object
# defines the ImGui_ImplOpenGL3_* symbols, the archive's member is never pulled in.
set(SPLINELAB_IMGUI_GL3_SOURCE /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp
    CACHE FILEPATH "Dear ImGui's OpenGL3 backend source (Debian: libimgui-dev)")
if(NOT EXISTS ${SPLINELAB_IMGUI_GL3_SOURCE})
  message(FATAL_ERROR "Dear ImGui's OpenGL3 backend source is missing (${SPLINELAB_IMGUI_GL3_SOURCE}): "
                      "run scripts/setup-debian.sh, which restores it from the libimgui-dev package")
endif()
add_library(splinelab_imgui_gl STATIC imgui_impl_opengl3_glad.cpp)
target_compile_definitions(splinelab_imgui_gl PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM
                           SPLINELAB_IMGUI_GL3_SOURCE="${SPLINELAB_IMGUI_GL3_SOURCE}")
target_include_directories(splinelab_imgui_gl PUBLIC /usr/include/imgui/backends)
# Linking it brings Debian's libimgui.a, whose GLFW backend (used by ui_context.cpp) needs GLFW after it.
target_link_libraries(splinelab_imgui_gl PUBLIC splinelab_imgui PkgConfig::GLFW3 PRIVATE splinelab_gl)
# The wrapper #includes the backend source by path, so a changed source must rebuild it.
set_source_files_properties(imgui_impl_opengl3_glad.cpp PROPERTIES OBJECT_DEPENDS ${SPLINELAB_IMGUI_GL3_SOURCE})
