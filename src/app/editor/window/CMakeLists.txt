# The editor in its window: the main loop, the input on the canvas, and the editor drawn headless for `render
# --show ui`. The window, its events and Dear ImGui's set-up come from src/platform: nothing here knows the
# windowing library or calls GL.
add_library(splinelab_editor_window STATIC
  editor_window.cpp
  canvas_input.cpp
  headless_ui.cpp
)
splinelab_include_root(splinelab_editor_window editor/window)
target_link_libraries(splinelab_editor_window
  PUBLIC splinelab_editor_ui splinelab_editor splinelab_render splinelab_io
  PRIVATE splinelab_platform splinelab_imgui splinelab_curves glm::glm)
# For the tests: SPLINELAB_TEST_DROP, a file dropped on the window on SIGUSR1, and SPLINELAB_TEST_REPORT, the
# layout and the markers' places in a file (editor_window.cpp).
splinelab_test_seams(splinelab_editor_window editor_window.cpp)
