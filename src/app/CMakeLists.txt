# The splinelab executable: main dispatches to the commands (src/app/commands), which stand on the editor
# (src/app/editor) and the layers below.
add_subdirectory(editor)
add_subdirectory(commands)
add_executable(splinelab main.cpp)
target_compile_definitions(splinelab PRIVATE SPLINELAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(splinelab PRIVATE splinelab_commands)
# At the top of the build folder, where the README's first command (./build/splinelab) finds it.
set_target_properties(splinelab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# splinelab-test: the same program with the test seams linked in (cmake/TestSeams.cmake), for the tests that
# inject a failed write or a dropped file. Only the tests run it; it stays in its build folder.
add_executable(splinelab-test main.cpp)
target_compile_definitions(splinelab-test PRIVATE SPLINELAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(splinelab-test PRIVATE splinelab_io_test_seams splinelab_editor_window_test_seams
                                             splinelab_commands)
