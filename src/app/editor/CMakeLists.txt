# The editor, in rooms: each folder is a library with its own include root ("editor/model/x.hpp"), and each links
# only the rooms below it, so that the include roots state the graph (tests/layers.py checks the same table):
#
#   model     the document, its history, the selection, the view, the gesture in progress (EditorState)
#   tools     the gestures on the canvas: begin, step, commit, cancel           (model)
#   edits     the edits of the document, each one undo step                      (tools, model)
#   tour      the lecture tour: its stops and the moves between them             (tools, model)
#   files     open, save, recovery, remembered files, the browser, the chooser   (tour, tools, model)
#   readouts  the measure worker, the cursor readout, the mu readout, status text (edits, model)
#   ui        the panels and dialogs: the only editor code that names Dear ImGui (all of the above)
#   window    the main loop, the canvas's input, the headless editor (ui, all, platform)
#
# No room below ui calls GL or knows a window (of render it uses plain data: ViewTransform, SceneStyle), so the
# logic is tested without a display.
foreach(room model tools edits tour files readouts ui window)
  add_subdirectory(${room})
endforeach()

# The editor without a window, by one name: what the commands and the windowless tests link.
add_library(splinelab_editor INTERFACE)
target_link_libraries(splinelab_editor INTERFACE splinelab_editor_model splinelab_editor_tools splinelab_editor_edits
                      splinelab_editor_tour splinelab_editor_files splinelab_editor_readouts)
