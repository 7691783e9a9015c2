# Test seams: code that lets a test provoke what it cannot arrange for real (a full disk, a file dropped on the
# window) is compiled only with SPLINELAB_TEST_SEAMS, so the shipped splinelab has none and reads no test
# variable from its environment. The tests run splinelab-test (src/app/CMakeLists.txt) and link the seams.
include_guard(GLOBAL)

# splinelab_test_seams(LIBRARY SOURCES...): LIBRARY_test_seams, an OBJECT library of those of LIBRARY's sources
# compiled again with SPLINELAB_TEST_SEAMS and LIBRARY's dependencies (call it after LIBRARY's
# target_link_libraries). A link seam: an executable that links it gets these objects ahead of LIBRARY's archive,
# whose plain members of the same sources the linker then never pulls, so each such source must define the same
# symbols with and without the seam (keep the seam's own names in an anonymous namespace).
function(splinelab_test_seams library)
  set(seams ${library}_test_seams)
  add_library(${seams} OBJECT ${ARGN})
  get_target_property(deps ${library} LINK_LIBRARIES)
  if(NOT deps)
    set(deps "")
  endif()
  target_link_libraries(${seams} PUBLIC ${library} PRIVATE ${deps})
  target_compile_definitions(${seams} PUBLIC SPLINELAB_TEST_SEAMS)
endfunction()
