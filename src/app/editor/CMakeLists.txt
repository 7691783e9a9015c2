# The editor's logic without a window: state, picking, tools, history, files, the tour. No GL and no
# windowing here (the render headers it uses, ViewTransform and SceneStyle, are plain data), so the logic
# is tested without a display.
add_library(splinelab_editor STATIC
  history.cpp
  curve_edits.cpp
  picking.cpp
  editor_state.cpp
)
target_include_directories(splinelab_editor PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(splinelab_editor PUBLIC splinelab_io splinelab_curves glm::glm)
