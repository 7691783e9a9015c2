# Editor tests: the logic without a window (picking, tools, selection, history, conversions, files).
splinelab_test(editor_tests
  SOURCES history_test.cpp curve_edits_test.cpp picking_test.cpp editor_tools_test.cpp editor_files_test.cpp tour_test.cpp
  LIBS splinelab_editor)

# The editor in a real window under Xvfb, driven by xdotool (skipped, exit 77, when DISPLAY is unset).
add_test(NAME editor_e2e
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e_test.sh $<TARGET_FILE:splinelab> ${CMAKE_CURRENT_BINARY_DIR}/e2e)
set_tests_properties(editor_e2e PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 180)
