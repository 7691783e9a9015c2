# The command line's commands: the editor (`splinelab [DOC]`), export, render, measure and convert. Each declares its options on a
# CLI11 app and runs from the parsed values; main only dispatches.
add_library(splinelab_commands STATIC
  commands.cpp
  command_line.cpp
  options.cpp
  editor_command.cpp
  export_command.cpp
  render_command.cpp
  measure_command.cpp
  convert_command.cpp
)
splinelab_include_root(splinelab_commands commands)
target_link_libraries(splinelab_commands
  PUBLIC CLI11::CLI11 splinelab_io splinelab_render glm::glm
  PRIVATE splinelab_editor_window splinelab_editor splinelab_png splinelab_platform)
