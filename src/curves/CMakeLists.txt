# The mathematics: std and GLM only. Nothing here may link GL, I/O or the other layers.
add_library(splinelab_curves STATIC
  bezier.cpp
  cubic.cpp
  hermite.cpp
  interpolate.cpp
  flatten.cpp
  curve.cpp
  bernstein_poly.cpp
  pieced_curve.cpp
  arc_length.cpp
  measure.cpp
)
splinelab_include_root(splinelab_curves curves)
target_link_libraries(splinelab_curves PUBLIC glm::glm)
