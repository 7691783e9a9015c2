# The panels and dialogs (Dear ImGui), the window's layout and the shortcuts' table: the only editor code that
# names Dear ImGui. One file per panel.
add_library(splinelab_editor_ui STATIC
  editor_panels.cpp
  file_panel.cpp
  tour_panel.cpp
  curves_panel.cpp
  kind_panel.cpp
  points_panel.cpp
  view_panel.cpp
  mu_panel.cpp
  file_dialogs.cpp
  curve_params_panel.cpp
  measure_panel.cpp
  layout.cpp
  shortcuts.cpp
)
splinelab_include_root(splinelab_editor_ui editor/ui)
target_link_libraries(splinelab_editor_ui PUBLIC splinelab_editor PRIVATE splinelab_imgui)
