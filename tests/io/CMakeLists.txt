splinelab_test(io_tests
  SOURCES document_load_test.cpp document_save_test.cpp export_test.cpp export_cli_test.cpp atomic_fault_test.cpp packed_points_test.cpp quick_json_test.cpp export_stream_test.cpp measure_cli_test.cpp export_arc_length_test.cpp convert_cli_test.cpp
  LIBS splinelab_io_test_seams splinelab_io)
# The CLI tests run the real executable; those that inject write failures run splinelab-test, the same program
# with the test seams (cmake/TestSeams.cmake), and check that the shipped one has none.
add_dependencies(io_tests splinelab splinelab-test)
target_compile_definitions(io_tests PRIVATE SPLINELAB_EXE="$<TARGET_FILE:splinelab>"
                                            SPLINELAB_TEST_EXE="$<TARGET_FILE:splinelab-test>")
