# The document layer: JSON documents and the exporters. Depends on the mathematics only (no GL, no app).
add_library(splinelab_io STATIC
  bounded_json.cpp
  quick_json.cpp
  number_format.cpp
  atomic_file.cpp
  document.cpp
  export_points.cpp
  export_svg.cpp
  json_text.cpp
  measure_report.cpp
  tour_file.cpp
  remembered_file.cpp
)
splinelab_include_root(splinelab_io io)
target_link_libraries(splinelab_io PUBLIC splinelab_curves nlohmann_json::nlohmann_json)
# For the tests: SPLINELAB_TEST_FAIL_WRITE, the injected write failures (io/atomic_file.hpp).
splinelab_test_seams(splinelab_io atomic_file.cpp)

# PNG writing and reading (issue 3: render), its own target so that the document layer needs no libpng.
add_library(splinelab_png STATIC png.cpp)
target_link_libraries(splinelab_png PUBLIC splinelab_io PRIVATE PNG::PNG)
