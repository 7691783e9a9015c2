// The lecture tour: stops read from a tour description (assets/tour.json) and the bundled documents it names, and
// the moves between them (each stop keeps its edits and history).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "editor/model/editor_state.hpp"

namespace splinelab {

// Finds a bundled document's text by its name under assets/ ("lecture/01-parabola.json"); nullopt if absent.
using BundledLookup = std::function<std::optional<std::string_view>(std::string_view name)>;

struct TourResult {
    std::vector<TourStop> stops;
    std::string error;  // empty on success; "tour.json: stops[3].document: ..." otherwise
};

// {"splinelab-tour": 1, "stops": [{"document", "part", "title", "text", "show": "curve,points,...", "mu": 0.25,
// "select": "0:6"}]} ("part": the stops after the lecture's are "Beyond the lecture"; optional; "select": the point
// selected when the stop is shown, CURVE:POINT as render --select takes it (pickPoint), optional).
// Every named document must load; a stop whose document fails is an error (bundled data is ours to keep right).
TourResult parseTour(std::string_view text, const BundledLookup& lookup);

// Sets the layers named in a comma list ("curve", "points", "polygon", "construction", "tangents", "grid")
// and clears the others; false on an unknown name.
bool layersFromList(std::string_view list, Layers& layers);

// Opens the tour (stops as given; each stop's labels and weights layers on when its show list names them or
// labelsShownByDefault);
// the first stop becomes the open document.
void startTour(EditorState& s, std::vector<TourStop> stops);
// Shows stop i (clamped); the current stop keeps its edits and history for when the user comes back.
bool goToTourStop(EditorState& s, int index);
bool anyTourStopDirty(const EditorState& s);
// Every stop with unsaved edits (the one shown included), in tour order: what closing the tour would lose.
std::vector<int> editedTourStops(const EditorState& s);


}  // namespace splinelab
