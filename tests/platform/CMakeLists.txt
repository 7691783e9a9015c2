# Platform tests that need no display: GLFW's input codes in the platform's own vocabulary.
splinelab_test(platform_tests
  SOURCES glfw_input_test.cpp
  LIBS splinelab_platform)

# The UI's font and style through Dear ImGui's offscreen set-up (an OSMesa context: no display needed).
splinelab_test(ui_font_tests
  SOURCES ui_font_test.cpp ui_style_test.cpp
  LIBS splinelab_platform splinelab_imgui)
