// The lecture tour's description (assets/tour.json) as plain entries: its JSON format, read here, where JSON is.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace splinelab {

// One stop as tour.json writes it; what the names mean (a bundled document, layer names, a point) is the
// editor's to check (editor/tour/tour.hpp, parseTour).
struct TourFileStop {
    std::string document;               // "document": the bundled document's name under assets/
    std::string title;                  // "title" (the document's name when absent)
    std::string part;                   // "part" (empty when absent)
    std::string text;                   // "text"
    std::optional<std::string> show;    // "show": a comma list of layer names
    std::optional<double> mu;           // "mu", in [0, 1]
    std::optional<std::string> select;  // "select": CURVE:POINT
};

struct TourFile {
    std::vector<TourFileStop> stops;  // the stops before the first error, in order
    // Empty when every stop was read; otherwise the first error ("tour.json: stops[3].mu: expected a number in
    // [0, 1]"), in the stop after the last of `stops`, or of the whole file (then `stops` is empty).
    std::string error;
};

// {"splinelab-tour": 1, "stops": [{"document", "part", "title", "text", "show", "mu", "select"}]}.
TourFile parseTourFile(std::string_view text);

}  // namespace splinelab
