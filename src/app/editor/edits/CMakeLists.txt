# The edits of the open document, each one undo step: points, whole curves, undo and redo, the families'
# parameters, the kind controls' choices, where a new curve goes.
add_library(splinelab_editor_edits STATIC
  point_edits.cpp
  curve_changes.cpp
  undo.cpp
  curve_params.cpp
  kind_choice.cpp
  placement.cpp
)
splinelab_include_root(splinelab_editor_edits editor/edits)
target_link_libraries(splinelab_editor_edits PUBLIC splinelab_editor_tools splinelab_editor_model)
