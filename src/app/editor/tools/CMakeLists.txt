# The gestures on the canvas, one file each with its begin, step, commit and cancel, and the pointer that picks
# among them.
add_library(splinelab_editor_tools STATIC
  pointer.cpp
  point_drag.cpp
  curve_drag_gesture.cpp
  weight_drag.cpp
  box_select.cpp
)
splinelab_include_root(splinelab_editor_tools editor/tools)
target_link_libraries(splinelab_editor_tools PUBLIC splinelab_editor_model)
