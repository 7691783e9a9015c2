// Two JSON values that are the same to the bit: the same types (signed, unsigned and floating numbers apart),
// doubles compared by their bits (-0 is not 0), binary values by bytes and subtype. Used by the tests and the
// fuzzer that hold the quick JSON reader to the full one.
#pragma once

#include <cstring>

#include <nlohmann/json.hpp>

namespace splinelab::jsontest {

inline bool sameJson(const nlohmann::json& a, const nlohmann::json& b) {
    if (a.type() != b.type()) return false;
    switch (a.type()) {
        case nlohmann::json::value_t::number_float: {
            const double x = a.get<double>(), y = b.get<double>();
            return std::memcmp(&x, &y, sizeof x) == 0;
        }
        case nlohmann::json::value_t::binary:
            return a.get_binary() == b.get_binary() && a.get_binary().has_subtype() == b.get_binary().has_subtype() &&
                   a.get_binary().subtype() == b.get_binary().subtype();
        case nlohmann::json::value_t::array:
            if (a.size() != b.size()) return false;
            for (std::size_t i = 0; i < a.size(); ++i)
                if (!sameJson(a[i], b[i])) return false;
            return true;
        case nlohmann::json::value_t::object: {
            if (a.size() != b.size()) return false;
            for (auto it = a.begin(), jt = b.begin(); it != a.end(); ++it, ++jt)
                if (it.key() != jt.key() || !sameJson(it.value(), jt.value())) return false;
            return true;
        }
        default: return a == b;
    }
}

}  // namespace splinelab::jsontest
