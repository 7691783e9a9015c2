# The mathematics: std and GLM only. Nothing here may link GL, I/O or the other layers.
add_library(splinelab_curves STATIC
  bezier.cpp
  cubic.cpp
  hermite.cpp
  interpolate.cpp
  flatten.cpp
  curve.cpp
  kind_facts.cpp
  bernstein_poly.cpp
  pieced_curve.cpp
  arc_length.cpp
  measure.cpp
  patches.cpp
  convert.cpp
  bspline.cpp
  natural_cubic.cpp
  catmull_rom.cpp
  rational.cpp
  joint_modes.cpp
  curve_drag.cpp
)
splinelab_include_root(splinelab_curves curves)
target_link_libraries(splinelab_curves PUBLIC glm::glm)
# The flattener's column loops (density, placement, the quick proof) vectorise only at -O3: at the README's
# RelWithDebInfo (-O2) it ran 458 ns per cubic against 323 ns at -O3. Optimised builds get -O3 for this one
# file, so users run what docs/benchmarks.md measures; GCC reorders no floating-point operation at -O3 either
# (no -ffast-math), so the vertices are the same bits.
set_source_files_properties(flatten.cpp PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:RelWithDebInfo,Release,MinSizeRel>:-O3>")

# What tests and benchmarks measure the flattener against; not part of what ships. Wang's uniform flattening
# is compiled as the flattener is (-O3), so that docs/benchmarks.md compares like with like.
add_library(splinelab_curves_reference STATIC flatten_reference.cpp)
target_link_libraries(splinelab_curves_reference PUBLIC splinelab_curves)
set_source_files_properties(flatten_reference.cpp PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:RelWithDebInfo,Release,MinSizeRel>:-O3>")
