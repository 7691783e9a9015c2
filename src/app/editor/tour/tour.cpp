// Reads the tour description (io/tour_file.hpp) and loads each stop's bundled document through the document loader.
#include "editor/tour/tour.hpp"

#include "io/tour_file.hpp"

namespace splinelab {

bool layersFromList(std::string_view list, Layers& layers) {
    Layers l;
    for (const LayerField& f : layerFields()) l.*f.member = false;
    size_t start = 0;
    while (start <= list.size()) {
        const size_t comma = std::min(list.find(',', start), list.size());
        if (!setLayerByName(l, list.substr(start, comma - start), true)) return false;
        start = comma + 1;
    }
    layers = l;
    return true;
}

namespace {

std::string layerNames() {
    std::string names;
    for (const LayerField& f : layerFields()) names.append(names.empty() ? "" : ", ").append(f.name);
    return names;
}

}  // namespace

TourResult parseTour(std::string_view text, const BundledLookup& lookup) {
    const TourFile file = parseTourFile(text);
    TourResult r;
    for (size_t i = 0; i < file.stops.size(); ++i) {
        const TourFileStop& s = file.stops[i];
        const std::string place = "tour.json: stops[" + std::to_string(i) + "]";
        TourStop stop;
        stop.sourceName = s.document;
        stop.title = s.title;
        stop.part = s.part;
        stop.text = s.text;
        if (s.show && !layersFromList(*s.show, stop.layers))
            return {{}, place + ".show: expected a comma list of " + layerNames()};
        if (s.mu) stop.mu = *s.mu;
        const std::optional<std::string_view> docText = lookup(stop.sourceName);
        if (!docText) return {{}, place + ".document: no bundled document " + stop.sourceName};
        LoadResult loaded = parseDocument(*docText, stop.sourceName);
        if (!loaded.document) return {{}, loaded.error};
        stop.document = std::move(*loaded.document);
        if (s.select) {
            const PointPick pick = pickPoint(stop.document, *s.select);
            if (!pick.error.empty()) return {{}, place + ".select: " + pick.error};
            stop.select = PointRef{static_cast<int>(pick.curve), static_cast<int>(pick.point), false};
        }
        r.stops.push_back(std::move(stop));
    }
    if (!file.error.empty()) return {{}, file.error};
    if (r.stops.empty()) return {{}, "tour.json: no stops"};
    return r;
}

}  // namespace splinelab
