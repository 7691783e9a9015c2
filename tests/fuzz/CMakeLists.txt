# libFuzzer targets for the document loader (build with clang and -DSPLINELAB_FUZZ=ON; see scripts/fuzz.sh).
foreach(target document_fuzz roundtrip_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE splinelab_io)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
