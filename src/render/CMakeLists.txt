# OpenGL 3.3 core drawing of a scene into a target it is given; creates no context. Links the curve
# mathematics, the scene vocabulary and the GL loader only: never io, platform or app.
include(${PROJECT_SOURCE_DIR}/cmake/GlLoader.cmake)
include(${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake)

set(SPLINELAB_SHADERS
  ${PROJECT_SOURCE_DIR}/shaders/stroke.vert.glsl
  ${PROJECT_SOURCE_DIR}/shaders/stroke.frag.glsl
  ${PROJECT_SOURCE_DIR}/shaders/marker.vert.glsl
  ${PROJECT_SOURCE_DIR}/shaders/marker.frag.glsl
)
splinelab_embed_files(${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp NAMESPACE splinelab::shaders
                      FILES ${SPLINELAB_SHADERS})

add_library(splinelab_render STATIC
  scene_style.cpp
  scene_geometry.cpp
  stroke_cache.cpp
  stroke_font.cpp
  renderer.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp
)
splinelab_include_root(splinelab_render render)
target_link_libraries(splinelab_render PUBLIC splinelab_curves splinelab_scene PRIVATE splinelab_gl)
