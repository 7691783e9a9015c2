# The editor's model: EditorState (the document, its file and history, the selection, the view, the gesture
# in progress), the pick index and picking, the pure curve edits that history replays.
add_library(splinelab_editor_model STATIC
  editor_state.cpp
  view.cpp
  history.cpp
  curve_edits.cpp
  picking.cpp
  point_index.cpp
  curve_length_cache.cpp
)
splinelab_include_root(splinelab_editor_model editor/model)
target_link_libraries(splinelab_editor_model
  PUBLIC splinelab_io splinelab_render splinelab_scene splinelab_curves glm::glm)
