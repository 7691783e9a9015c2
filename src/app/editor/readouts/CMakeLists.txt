# What the editor reads out of the curves: the Measure panel's worker thread, the cursor's readout, the mu
# panel's numbers, the status bar's texts.
find_package(Threads REQUIRED)  # measure_worker.cpp measures on a worker thread
add_library(splinelab_editor_readouts STATIC
  measure_worker.cpp
  cursor_readout.cpp
  mu_readout.cpp
  status_text.cpp
)
splinelab_include_root(splinelab_editor_readouts editor/readouts)
target_link_libraries(splinelab_editor_readouts PUBLIC splinelab_editor_edits splinelab_editor_model Threads::Threads)
