# The open document's files: open, save, export, the recovery store, what is remembered between runs, the
# built-in file browser and the desktop's chooser.
add_library(splinelab_editor_files STATIC
  document_files.cpp
  recovery.cpp
  remembered.cpp
  state_folder.cpp
  file_browser.cpp
  desktop_chooser.cpp
)
splinelab_include_root(splinelab_editor_files editor/files)
target_link_libraries(splinelab_editor_files PUBLIC splinelab_editor_tour splinelab_editor_tools splinelab_editor_model)
