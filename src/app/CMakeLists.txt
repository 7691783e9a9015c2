# The splinelab executable: the CLI dispatch and its subcommands. Sources are listed one by one.
add_subdirectory(editor)
add_executable(splinelab
  main.cpp
  export_command.cpp
  render_command.cpp
  headless_ui.cpp
  editor_window.cpp
  editor_panels.cpp
)
target_include_directories(splinelab PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(splinelab PRIVATE SPLINELAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(splinelab PRIVATE splinelab_editor splinelab_io splinelab_curves CLI11::CLI11)
target_link_libraries(splinelab PRIVATE splinelab_render splinelab_platform splinelab_png splinelab_imgui_gl splinelab_gl)
# At the top of the build folder, where the README's first command (./build/splinelab) finds it.
set_target_properties(splinelab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
