# Each library target gets an include root of its own, so that a file can name a header only of a target it
# links: `#include "io/document.hpp"` compiles in a target that links splinelab_io and fails in one that does
# not. The root is a folder in the build tree holding one link, <name> -> the target's source folder.
include_guard(GLOBAL)

# splinelab_include_root(TARGET NAME [INTERFACE]): headers of the current source folder as "NAME/x.hpp". NAME may
# have a folder ("editor/model": the editor's rooms), so that a room's headers read "editor/model/x.hpp".
function(splinelab_include_root target name)
  string(REPLACE "/" "_" folder ${name})
  set(root ${PROJECT_BINARY_DIR}/include/${folder})
  get_filename_component(parent ${root}/${name} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT EXISTS ${root}/${name})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/${name} SYMBOLIC)
  endif()
  if(ARGV2 STREQUAL "INTERFACE")
    target_include_directories(${target} INTERFACE ${root})
  else()
    target_include_directories(${target} PUBLIC ${root})
  endif()
endfunction()
