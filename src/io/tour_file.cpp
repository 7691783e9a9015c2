// Reads tour.json's structure (tour_file.hpp): each stop's fields and their types, nothing of what they name.
#include "io/tour_file.hpp"

#include <nlohmann/json.hpp>

namespace splinelab {

TourFile parseTourFile(std::string_view text) {
    using nlohmann::json;
    TourFile r;
    const json j = json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return {{}, "tour.json: not a JSON object"};
    if (!j.contains("splinelab-tour") || j["splinelab-tour"] != 1) return {{}, "tour.json: expected \"splinelab-tour\": 1"};
    if (!j.contains("stops") || !j["stops"].is_array()) return {{}, "tour.json: stops: expected an array"};
    for (size_t i = 0; i < j["stops"].size(); ++i) {
        const json& s = j["stops"][i];
        const std::string place = "tour.json: stops[" + std::to_string(i) + "]";
        if (!s.is_object() || !s.contains("document") || !s["document"].is_string()) {
            r.error = place + ".document: expected a string";
            return r;
        }
        TourFileStop stop;
        stop.document = s["document"].get<std::string>();
        stop.title = s.value("title", stop.document);
        if (s.contains("part") && !s["part"].is_string()) {
            r.error = place + ".part: expected a string";
            return r;
        }
        stop.part = s.value("part", "");
        stop.text = s.value("text", "");
        if (s.contains("show")) {
            if (!s["show"].is_string()) {
                r.error = place + ".show: expected a string, a comma list of layer names";
                return r;
            }
            stop.show = s["show"].get<std::string>();
        }
        if (s.contains("mu")) {
            if (!s["mu"].is_number() || !(s["mu"].get<double>() >= 0 && s["mu"].get<double>() <= 1)) {
                r.error = place + ".mu: expected a number in [0, 1]";
                return r;
            }
            stop.mu = s["mu"].get<double>();
        }
        if (s.contains("select")) {
            if (!s["select"].is_string()) {
                r.error = place + ".select: expected a string CURVE:POINT";
                return r;
            }
            stop.select = s["select"].get<std::string>();
        }
        r.stops.push_back(std::move(stop));
    }
    return r;
}

}  // namespace splinelab
