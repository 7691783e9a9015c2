# Render tests: the view mapping and scene geometry (no GL), pixels drawn headless against closed forms,
# golden images of every figure, the CLI's contract, and a cross-check with librsvg's rasterisation.
# Regenerate the goldens (and docs/figures): scripts/update-goldens.sh
splinelab_test(render_tests
  SOURCES
    render_test_support.cpp
    view_transform_test.cpp
    scene_geometry_test.cpp
    stroke_cache_test.cpp
    render_edits_test.cpp
    render_pixels_test.cpp
    golden_test.cpp
    render_command_test.cpp
    svg_crosscheck_test.cpp
    overlays_test.cpp
    families_layers_test.cpp
    measure_layers_test.cpp
    influence_layer_test.cpp
  LIBS splinelab_render splinelab_platform splinelab_png splinelab_io splinelab_gl)
target_compile_definitions(render_tests PRIVATE SPLINELAB_EXE="$<TARGET_FILE:splinelab>")
add_dependencies(render_tests splinelab)
