// Writes and reads the remembered file's JSON (remembered_file.hpp), forgiving whatever does not fit.
#include "io/remembered_file.hpp"

#include <nlohmann/json.hpp>

#include "io/bounded_json.hpp"

namespace splinelab {

std::string writeRememberedJson(const RememberedFields& fields, int version) {
    nlohmann::ordered_json j;
    j["splinelab-remembered"] = version;
    j["recent"] = fields.recent;
    j["folder"] = fields.folder;
    j["font_size"] = fields.fontSize;
    return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

std::optional<RememberedFields> readRememberedJson(std::string_view text, int version) {
    const BoundedJsonResult parsed = parseBoundedJson(text, 4);
    if (!parsed.value || !parsed.value->is_object()) return std::nullopt;
    const nlohmann::json& j = *parsed.value;
    const auto v = j.find("splinelab-remembered");
    if (v == j.end() || !v->is_number_integer() || v->get<long long>() != version) return std::nullopt;
    RememberedFields r;
    if (const auto recent = j.find("recent"); recent != j.end() && recent->is_array())
        for (const nlohmann::json& e : *recent)
            if (e.is_string()) r.recent.push_back(e.get<std::string>());
    if (const auto folder = j.find("folder"); folder != j.end() && folder->is_string()) r.folder = folder->get<std::string>();
    if (const auto size = j.find("font_size"); size != j.end() && size->is_string()) r.fontSize = size->get<std::string>();
    return r;
}

}  // namespace splinelab
