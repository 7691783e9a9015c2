# The only code that names GLFW or OSMesa or makes a GL context: the GLFW window (its input as platform-neutral
# events), the OSMesa offscreen context, and Dear ImGui's set-up and backends for both. Contexts load GL
# through the generated glad loader. Nothing else links GLFW or OSMesa.
# And nothing links libOSMesa or libglfw: the first offscreen context dlopens OSMesa, the first window GLFW
# (glfw_library.cpp), so that commands which do not draw load neither (nor LLVM, nor libX11 behind them);
# their headers still come from the -dev packages. stb, which Dear ImGui needs, is linked statically.
include(${PROJECT_SOURCE_DIR}/cmake/GlLoader.cmake)

pkg_check_modules(OSMESA REQUIRED osmesa)
pkg_check_modules(GLFW3 REQUIRED glfw3)
pkg_check_modules(IMGUI REQUIRED imgui)
find_library(SPLINELAB_IMGUI_ARCHIVE NAMES libimgui.a REQUIRED)
find_library(SPLINELAB_STB_ARCHIVE NAMES libstb.a REQUIRED)

# The glfw* functions, forwarding to the dlopen'ed libglfw.so.3.
add_library(splinelab_glfw STATIC glfw_library.cpp)
target_include_directories(splinelab_glfw PUBLIC ${GLFW3_INCLUDE_DIRS} PRIVATE ${PROJECT_BINARY_DIR}/include/platform)
target_link_libraries(splinelab_glfw PRIVATE ${CMAKE_DL_LIBS})

# Dear ImGui itself (Debian's libimgui.a), by a name the editor's panels can link from their own folder.
# splinelab_glfw comes after the archive, whose GLFW backend calls glfw* too.
add_library(splinelab_imgui INTERFACE)
target_include_directories(splinelab_imgui INTERFACE ${IMGUI_INCLUDE_DIRS})
target_link_libraries(splinelab_imgui INTERFACE ${SPLINELAB_IMGUI_ARCHIVE} ${SPLINELAB_STB_ARCHIVE} splinelab_glfw m)

add_library(splinelab_platform STATIC
  offscreen_context.cpp
  window.cpp
  glfw_input.cpp
  input_frames.cpp
  last_resort.cpp
  ui_context.cpp
)
splinelab_include_root(splinelab_platform platform)
target_include_directories(splinelab_platform PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(splinelab_platform PUBLIC glm::glm
                      PRIVATE splinelab_gl splinelab_imgui_gl splinelab_imgui splinelab_glfw ${CMAKE_DL_LIBS})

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
target_link_libraries(splinelab_imgui_gl PUBLIC splinelab_imgui PRIVATE splinelab_gl)
# The wrapper #includes the backend source by path, so a changed source must rebuild it.
set_source_files_properties(imgui_impl_opengl3_glad.cpp PROPERTIES OBJECT_DEPENDS ${SPLINELAB_IMGUI_GL3_SOURCE})
