# Platform tests that need no display: GLFW's input codes in the platform's own vocabulary; a library's failed
# assertion saving the work before the end.
splinelab_test(platform_tests
  SOURCES glfw_input_test.cpp last_resort_test.cpp
  LIBS splinelab_platform splinelab_imgui)

# The UI's font and style, and typed input cut into frames, through Dear ImGui's offscreen set-up (an OSMesa
# context: no display needed).
splinelab_test(ui_font_tests
  SOURCES ui_font_test.cpp ui_style_test.cpp input_frames_test.cpp
  LIBS splinelab_platform splinelab_imgui)
