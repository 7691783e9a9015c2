# Benchmarks (issue 5): our flattener against Wang's uniform, Cairo and AGG on the same curves in the same run, and
# the whole export against a program that does the same job with Cairo. Build type Release (scripts/bench.sh).
find_package(benchmark REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(AGG REQUIRED IMPORTED_TARGET libagg)

add_executable(flatten_bench flatten_bench.cpp)
target_link_libraries(flatten_bench PRIVATE splinelab_curves_reference benchmark::benchmark PkgConfig::CAIRO PkgConfig::AGG)

# Writes the 10,000-cubic document that the export benchmark reads.
add_executable(make_cubic_document make_cubic_document.cpp)
target_link_libraries(make_cubic_document PRIVATE splinelab_curves)

# `splinelab export DOC --tolerance T --format csv`, done with Cairo's flattening instead of ours.
add_executable(cairo_export_csv cairo_export_csv.cpp)
target_link_libraries(cairo_export_csv PRIVATE nlohmann_json::nlohmann_json PkgConfig::CAIRO)

# Editing at scale: a drag step (CPU, and the whole headless frame) and a pick at 10^3 to 10^6 points.
add_executable(editing_bench editing_bench.cpp)
target_link_libraries(editing_bench PRIVATE splinelab_editor splinelab_render splinelab_platform splinelab_gl benchmark::benchmark)

# The startup table's yardstick (scripts/bench.sh): a C++ hello-world, to compare `splinelab --version` with.
add_executable(startup_hello hello.cpp)
