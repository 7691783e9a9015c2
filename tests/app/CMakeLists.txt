# Editor tests: the logic without a window (picking, tools, selection, history, conversions, files).
splinelab_test(editor_tests
  SOURCES history_test.cpp curve_edits_test.cpp picking_test.cpp editor_tools_test.cpp editor_files_test.cpp
  LIBS splinelab_editor)
