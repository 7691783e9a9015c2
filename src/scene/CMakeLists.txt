# The vocabulary render and the editor share about a document's points: a reference to a point, a selection,
# the record of edits. Header-only plain data, below both (render must not know the editor).
add_library(splinelab_scene INTERFACE)
splinelab_include_root(splinelab_scene scene INTERFACE)
