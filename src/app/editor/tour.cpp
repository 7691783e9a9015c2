// Reads the tour description and loads each stop's bundled document through the document loader.
#include "editor/tour.hpp"

#include <nlohmann/json.hpp>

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
    using nlohmann::json;
    TourResult r;
    const json j = json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return {{}, "tour.json: not a JSON object"};
    if (!j.contains("splinelab-tour") || j["splinelab-tour"] != 1) return {{}, "tour.json: expected \"splinelab-tour\": 1"};
    if (!j.contains("stops") || !j["stops"].is_array()) return {{}, "tour.json: stops: expected an array"};
    for (size_t i = 0; i < j["stops"].size(); ++i) {
        const json& s = j["stops"][i];
        const std::string place = "tour.json: stops[" + std::to_string(i) + "]";
        if (!s.is_object() || !s.contains("document") || !s["document"].is_string())
            return {{}, place + ".document: expected a string"};
        TourStop stop;
        stop.sourceName = s["document"].get<std::string>();
        stop.title = s.value("title", stop.sourceName);
        if (s.contains("part") && !s["part"].is_string()) return {{}, place + ".part: expected a string"};
        stop.part = s.value("part", "");
        stop.text = s.value("text", "");
        if (s.contains("show") && (!s["show"].is_string() || !layersFromList(s["show"].get<std::string>(), stop.layers)))
            return {{}, place + ".show: expected a comma list of " + layerNames()};
        if (s.contains("mu")) {
            if (!s["mu"].is_number() || !(s["mu"].get<double>() >= 0 && s["mu"].get<double>() <= 1))
                return {{}, place + ".mu: expected a number in [0, 1]"};
            stop.mu = s["mu"].get<double>();
        }
        const std::optional<std::string_view> docText = lookup(stop.sourceName);
        if (!docText) return {{}, place + ".document: no bundled document " + stop.sourceName};
        LoadResult loaded = parseDocument(*docText, stop.sourceName);
        if (!loaded.document) return {{}, loaded.error};
        stop.document = std::move(*loaded.document);
        if (s.contains("select")) {
            if (!s["select"].is_string()) return {{}, place + ".select: expected a string CURVE:POINT"};
            const PointPick pick = pickPoint(stop.document, s["select"].get<std::string>());
            if (!pick.error.empty()) return {{}, place + ".select: " + pick.error};
            stop.select = PointRef{static_cast<int>(pick.curve), static_cast<int>(pick.point), false};
        }
        r.stops.push_back(std::move(stop));
    }
    if (r.stops.empty()) return {{}, "tour.json: no stops"};
    return r;
}

}  // namespace splinelab
