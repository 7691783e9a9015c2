// JSON string literals through nlohmann's escaping, so that every writer escapes alike.
#include "io/json_text.hpp"

#include <nlohmann/json.hpp>

namespace splinelab {

void appendJsonString(std::string& out, const std::string& s) {
    out += nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace splinelab
