# libFuzzer targets (build with clang and -DSPLINELAB_FUZZ=ON; see scripts/fuzz.sh): the document loader, save and
# load, `convert` and `measure` in process on fuzzed documents, and the editor's edits driven from fuzz input.
foreach(target document_fuzz roundtrip_fuzz convert_fuzz measure_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE splinelab_io)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The edit sequences are the property test's (tests/app/edit_sequences.cpp): one driver, two sources of choices.
add_executable(edit_fuzz edit_fuzz.cpp ${PROJECT_SOURCE_DIR}/tests/app/edit_sequences.cpp)
target_link_libraries(edit_fuzz PRIVATE splinelab_editor)
target_include_directories(edit_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_options(edit_fuzz PRIVATE -fsanitize=fuzzer)
