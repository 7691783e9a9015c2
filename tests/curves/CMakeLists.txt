splinelab_test(curves_tests
  SOURCES bezier_test.cpp cubic_test.cpp hermite_test.cpp interpolate_test.cpp flatten_test.cpp curve_test.cpp patches_test.cpp robustness_test.cpp measure_test.cpp
    bspline_test.cpp bspline_patches_test.cpp natural_cubic_test.cpp catmull_rom_test.cpp joint_modes_test.cpp curve_drag_test.cpp curve_facts_test.cpp convert_test.cpp convert_joint_modes_test.cpp point_support_test.cpp
    kind_facts_test.cpp
  LIBS splinelab_curves splinelab_curves_reference)
