# The OpenGL 3.3 core loader (glad 2), generated at build time; shared by src/render and src/platform.
# Included from both; the first inclusion defines the target splinelab_gl.
include_guard(GLOBAL)

find_program(GLAD_EXECUTABLE glad)
if(NOT GLAD_EXECUTABLE)
  message(FATAL_ERROR "glad (Debian package python3-glad) not found: run scripts/setup-debian.sh")
endif()

set(SPLINELAB_GLAD_DIR ${PROJECT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${SPLINELAB_GLAD_DIR}/src/gl.c ${SPLINELAB_GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --api gl:core=3.3 --out-path ${SPLINELAB_GLAD_DIR} --quiet --reproducible c
  COMMENT "Generating the OpenGL 3.3 core loader (glad)"
  VERBATIM)
add_library(splinelab_gl STATIC ${SPLINELAB_GLAD_DIR}/src/gl.c)
target_include_directories(splinelab_gl SYSTEM PUBLIC ${SPLINELAB_GLAD_DIR}/include)
set_target_properties(splinelab_gl PROPERTIES POSITION_INDEPENDENT_CODE ON)
