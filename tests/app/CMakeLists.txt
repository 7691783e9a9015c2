# Editor tests: the logic without a window (picking, tools, selection, history, conversions, files), and the
# ui room's windowless parts (the layout, the shortcuts' table).
splinelab_test(editor_tests
  SOURCES history_test.cpp curve_edits_test.cpp splice_test.cpp picking_test.cpp point_index_test.cpp editor_tools_test.cpp editor_files_test.cpp tour_test.cpp shortcuts_test.cpp shaping_tools_test.cpp cursor_readout_test.cpp layout_test.cpp status_bar_test.cpp families_editor_test.cpp mu_panel_test.cpp kind_choice_test.cpp
  file_browser_test.cpp remembered_test.cpp desktop_chooser_test.cpp
  LIBS splinelab_editor splinelab_editor_ui)

# The Measure panel's rows and its off-frame measuring (the panel's own file, in the window library).
splinelab_test(measure_panel_tests
  SOURCES measure_panel_test.cpp
  LIBS splinelab_editor_window)

# The editor in a real window under Xvfb, driven by xdotool (skipped, exit 77, when DISPLAY is unset). The
# window tests run splinelab-test, whose layout report (SPLINELAB_TEST_REPORT) says where the canvas is.
add_test(NAME editor_e2e
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/e2e_test.sh $<TARGET_FILE:splinelab-test> ${CMAKE_CURRENT_BINARY_DIR}/e2e)
set_tests_properties(editor_e2e PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 180
                     ENVIRONMENT SPLINELAB_FILE_CHOOSER=builtin)

# Issue 6, no lost work and hostile input: hostile documents through every command (the real executable and
# the editor's open path), failed saves in the editor, the recovery store.
splinelab_test(editor_robustness_tests
  SOURCES hostile_documents_test.cpp editor_save_failure_test.cpp recovery_test.cpp
  LIBS splinelab_io_test_seams splinelab_editor)
add_dependencies(editor_robustness_tests splinelab)
target_include_directories(editor_robustness_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/io)
target_compile_definitions(editor_robustness_tests PRIVATE SPLINELAB_EXE="$<TARGET_FILE:splinelab>")

# The recovery copy after a SIGKILL, and the window under abuse (1 x 1, minimise, fast drags, bad drops),
# in real windows under Xvfb (skipped, exit 77, when DISPLAY is unset).
# The window test drops files through splinelab-test's seam (SPLINELAB_TEST_DROP). The layout test opens every
# tour stop and bundled example at 900x600 and 1600x1000 and checks that every marker is on the canvas, then
# one document at content scale 2 (Xft.dpi 192 through xrdb): the window, bars and sidebar twice as large. The
# typing test types mixed-case text and quick taps at machine speed into the Open dialog (issue 24).
# The new-document test starts the editor on a missing file, adds a curve and saves: Ctrl+S creates it. The
# kind test double-clicks Keep the shape: one conversion.
foreach(e2e recovery tour_recovery window selection layout files typing new_document kind_double_click)
  add_test(NAME ${e2e}_e2e
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/${e2e}_e2e_test.sh $<TARGET_FILE:splinelab-test> ${CMAKE_CURRENT_BINARY_DIR}/${e2e}-e2e)
  # The window tests drive the built-in file browser, never a desktop chooser that may be installed.
  set_tests_properties(${e2e}_e2e PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 240
                       ENVIRONMENT SPLINELAB_FILE_CHOOSER=builtin)
endforeach()

# Issue 14, startup in milliseconds: commands that do not draw load no GL library.
add_test(NAME startup_libraries
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/startup_libraries_test.sh $<TARGET_FILE:splinelab>
                 ${CMAKE_CURRENT_BINARY_DIR}/startup-libraries)

# Issue 14, an install that desktops know: `cmake --install` into a temporary prefix and the .deb from cpack,
# checked file by file and run from outside the source tree. Needs the whole build (the icons, the man page).
add_test(NAME install_tree
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install
                 ${PROJECT_VERSION})
set_tests_properties(install_tree PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)

# The command line through the real executable: every option's check, its message and exit status 2, and
# --help naming every command the README lists.
splinelab_test(command_line_tests
  SOURCES command_line_test.cpp
  LIBS splinelab_curves)
add_dependencies(command_line_tests splinelab)
target_include_directories(command_line_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/io)
target_compile_definitions(command_line_tests PRIVATE SPLINELAB_EXE="$<TARGET_FILE:splinelab>")

# Issue 24, the edits as a property: random sequences of every edit on random documents (edit_sequences.hpp, shared
# with tests/fuzz/edit_fuzz.cpp); fewer of them in the sanitizer build.
splinelab_test(editor_property_tests
  SOURCES edit_property_test.cpp edit_sequences.cpp
  LIBS splinelab_editor)
if(SPLINELAB_SANITIZE)
  target_compile_definitions(editor_property_tests PRIVATE SPLINELAB_SANITIZED=1)
endif()

# Issue 24, the soak: two minutes of random input to splinelab-test under Xvfb, SIGKILLs and recoveries included
# (scripts/soak.sh). Opt-in, as it takes its two minutes whatever else runs: SPLINELAB_SOAK=1 ctest -R '^soak$'.
add_test(NAME soak
         COMMAND sh -c "[ \"\${SPLINELAB_SOAK:-0}\" = 1 ] || { echo 'SKIPPED: set SPLINELAB_SOAK=1'; exit 77; }; exec sh \"$0\" 2"
                 ${PROJECT_SOURCE_DIR}/scripts/soak.sh)
set_tests_properties(soak PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 400
                     ENVIRONMENT "SPLINELAB_SOAK_EXE=$<TARGET_FILE:splinelab-test>;SPLINELAB_EXE=$<TARGET_FILE:splinelab>;SPLINELAB_SOAK_WORK=${CMAKE_CURRENT_BINARY_DIR}/soak")
