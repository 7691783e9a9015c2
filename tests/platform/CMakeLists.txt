# Platform tests that need no display: GLFW's input codes in the platform's own vocabulary.
splinelab_test(platform_tests
  SOURCES glfw_input_test.cpp
  LIBS splinelab_platform)
