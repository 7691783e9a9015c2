// The quick reader behind parseBoundedJson: well-formed documents in one pass, straight into the DOM the full
// reader would build. It reads a subset of JSON exactly as nlohmann does and gives up (nullopt) on everything
// else: any error, an escape in a string, a duplicate key, a number out of range, a points array that the full
// reader would not pack. The full reader then reads the text again and names the place, so no message depends
// on this file; what this file must get right is only that what it accepts it reads to the same values.
//
// Why not nlohmann's own parser: it lexes a byte at a time into a token buffer, reads numbers with strtod and
// calls the DOM builder through a virtual function per value: about 40 ms for the 2 MB of the export
// benchmark's 10,000 cubics, against a few ms here (std::from_chars, correctly rounded as strtod is).
#include "io/bounded_json.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace splinelab {
namespace {

using nlohmann::json;

class QuickReader {
public:
    QuickReader(std::string_view text, int maxDepth, bool packPoints)
        : p_(text.data()), end_(text.data() + text.size()), maxDepth_(maxDepth), packPoints_(packPoints) {}

    bool read(json& out) {
        // nlohmann skips a UTF-8 byte order mark; anything else that starts with its first byte is an error.
        if (end_ - p_ >= 3 && std::memcmp(p_, "\xEF\xBB\xBF", 3) == 0) p_ += 3;
        skipSpace();
        if (!value(out, 1, Place::Root)) return false;
        skipSpace();
        return p_ == end_;
    }

private:
    // Where a value sits, as far as packing cares: only root.curves[i].points and .tangents are packed.
    enum class Place { Root, Curves, Curve, Packable, PackableTangents, Other };

    void skipSpace() {
        while (p_ != end_ && (*p_ == ' ' || *p_ == '\n' || *p_ == '\r' || *p_ == '\t')) ++p_;
    }
    bool consume(char ch) {
        if (p_ == end_ || *p_ != ch) return false;
        ++p_;
        return true;
    }

    bool value(json& out, int depth, Place place) {
        if (p_ == end_) return false;
        switch (*p_) {
            case '{': return object(out, depth, place);
            case '[':
                if (place == Place::Packable || place == Place::PackableTangents) return packed(out, depth, place);
                return array(out, depth, place);
            case '"': {
                std::string s;
                if (!string(s)) return false;
                out = json(std::move(s));
                return true;
            }
            case 't': return literal("true", out, json(true));
            case 'f': return literal("false", out, json(false));
            case 'n': return literal("null", out, json(nullptr));
            default: return number(out);
        }
    }

    bool literal(const char* word, json& out, json&& v) {
        const std::size_t n = std::strlen(word);
        if (static_cast<std::size_t>(end_ - p_) < n || std::memcmp(p_, word, n) != 0) return false;
        p_ += n;
        out = std::move(v);
        return true;
    }

    bool object(json& out, int depth, Place place) {
        if (depth > maxDepth_) return false;
        ++p_;  // '{'
        out = json::object();
        skipSpace();
        if (consume('}')) return true;
        for (;;) {
            skipSpace();
            std::string key;
            if (!string(key)) return false;
            skipSpace();
            if (!consume(':')) return false;
            skipSpace();
            Place inner = Place::Other;
            if (packPoints_) {
                if (place == Place::Root && key == "curves") inner = Place::Curves;
                else if (place == Place::Curve && key == "points") inner = Place::Packable;
                else if (place == Place::Curve && key == "tangents") inner = Place::PackableTangents;
            }
            json v;
            if (!value(v, depth + 1, inner)) return false;
            if (!out.get_ref<json::object_t&>().emplace(std::move(key), std::move(v)).second) return false;  // duplicate
            skipSpace();
            if (consume('}')) return true;
            if (!consume(',')) return false;
        }
    }

    bool array(json& out, int depth, Place place) {
        if (depth > maxDepth_) return false;
        ++p_;  // '['
        out = json::array();
        json::array_t& elements = out.get_ref<json::array_t&>();
        skipSpace();
        if (consume(']')) return true;
        const Place inner = place == Place::Curves ? Place::Curve : Place::Other;
        for (;;) {
            skipSpace();
            elements.emplace_back();
            if (!value(elements.back(), depth + 1, inner)) return false;
            skipSpace();
            if (consume(']')) return true;
            if (!consume(',')) return false;
        }
    }

    // curves[i].points or .tangents: every entry [x, y] or every entry [x, y, z] (tangents: or null) becomes one
    // binary value of PackedPoints, as the full reader makes it; an empty array, or one of nulls only, stays an
// array. Any other
    // content gives up: the full reader would unpack it, and only the full reader knows how.
    bool packed(json& out, int depth, Place place) {
        if (depth > maxDepth_) return false;
        ++p_;  // '['
        skipSpace();
        if (consume(']')) {
            out = json::array();
            return true;
        }
        json::binary_t::container_type bytes;
        int dim = 0;
        for (;;) {
            skipSpace();
            double xyz[3] = {0, 0, 0};
            if (place == Place::PackableTangents && p_ != end_ && *p_ == 'n') {
                json ignored;
                if (!literal("null", ignored, json(nullptr))) return false;
                xyz[0] = std::numeric_limits<double>::quiet_NaN();
            } else {
                if (depth + 1 > maxDepth_ || !consume('[')) return false;
                int n = 0;
                for (;;) {
                    skipSpace();
                    if (n == 3 || !packedNumber(xyz[n])) return false;
                    ++n;
                    skipSpace();
                    if (consume(']')) break;
                    if (!consume(',')) return false;
                }
                if (n < 2 || (dim != 0 && n != dim)) return false;
                dim = n;
            }
            const std::size_t at = bytes.size();
            bytes.resize(at + PackedPoints::kEntryBytes);
            std::memcpy(bytes.data() + at, xyz, sizeof xyz);
            skipSpace();
            if (consume(']')) break;
            if (!consume(',')) return false;
        }
        if (dim == 0) {  // tangents that are all null: the full reader keeps an array of nulls
            out = json::array();
            out.get_ref<json::array_t&>().resize(bytes.size() / PackedPoints::kEntryBytes);
            return true;
        }
        out = json::binary(std::move(bytes), static_cast<std::uint64_t>(dim));
        return true;
    }

    // A string without escapes or control characters, its UTF-8 checked by RFC 3629's table as nlohmann does.
    bool string(std::string& out) {
        if (!consume('"')) return false;
        const char* start = p_;
        while (p_ != end_) {
            const auto c = static_cast<unsigned char>(*p_);
            if (c == '"') {
                out.assign(start, p_);
                ++p_;
                return true;
            }
            if (c == '\\' || c < 0x20) return false;
            if (c < 0x80) {
                ++p_;
                continue;
            }
            if (!utf8Sequence()) return false;
        }
        return false;
    }
    bool utf8Sequence() {
        const auto at = [&](std::ptrdiff_t k) { return p_ + k < end_ ? static_cast<unsigned char>(p_[k]) : 0u; };
        const unsigned c = at(0);
        const auto in = [](unsigned v, unsigned lo, unsigned hi) { return v >= lo && v <= hi; };
        int length = 0;
        if (in(c, 0xC2, 0xDF)) length = in(at(1), 0x80, 0xBF) ? 2 : 0;
        else if (c == 0xE0) length = in(at(1), 0xA0, 0xBF) && in(at(2), 0x80, 0xBF) ? 3 : 0;
        else if (in(c, 0xE1, 0xEC) || in(c, 0xEE, 0xEF)) length = in(at(1), 0x80, 0xBF) && in(at(2), 0x80, 0xBF) ? 3 : 0;
        else if (c == 0xED) length = in(at(1), 0x80, 0x9F) && in(at(2), 0x80, 0xBF) ? 3 : 0;
        else if (c == 0xF0) length = in(at(1), 0x90, 0xBF) && in(at(2), 0x80, 0xBF) && in(at(3), 0x80, 0xBF) ? 4 : 0;
        else if (in(c, 0xF1, 0xF3)) length = in(at(1), 0x80, 0xBF) && in(at(2), 0x80, 0xBF) && in(at(3), 0x80, 0xBF) ? 4 : 0;
        else if (c == 0xF4) length = in(at(1), 0x80, 0x8F) && in(at(2), 0x80, 0xBF) && in(at(3), 0x80, 0xBF) ? 4 : 0;
        p_ += length;
        return length != 0;
    }

    // The extent of a JSON number (RFC 8259's grammar) from p_; integral says it has no fraction or exponent.
    bool scanNumber(const char*& last, bool& integral) {
        const char* q = p_;
        if (q != end_ && *q == '-') ++q;
        const auto digit = [&](const char* r) { return r != end_ && *r >= '0' && *r <= '9'; };
        if (!digit(q)) return false;
        if (*q == '0') ++q;
        else
            while (digit(q)) ++q;
        integral = true;
        if (q != end_ && *q == '.') {
            ++q;
            if (!digit(q)) return false;
            while (digit(q)) ++q;
            integral = false;
        }
        if (q != end_ && (*q == 'e' || *q == 'E')) {
            ++q;
            if (q != end_ && (*q == '+' || *q == '-')) ++q;
            if (!digit(q)) return false;
            while (digit(q)) ++q;
            integral = false;
        }
        last = q;
        return true;
    }

    // nlohmann's choice of type: an integral token is a signed integer when it starts with '-' and an unsigned
    // one otherwise, while it fits in 64 bits; everything else is a double (strtod there, from_chars here:
    // both correctly rounded). A double that overflows is nlohmann's error 406: given up here.
    enum class NumberType { Signed, Unsigned, Float };
    bool scanned(NumberType& type, std::int64_t& i, std::uint64_t& u, double& d) {
        const char* last = nullptr;
        bool integral = false;
        if (!scanNumber(last, integral)) return false;
        if (integral) {
            if (*p_ == '-') {
                if (std::from_chars(p_, last, i).ec == std::errc()) {
                    type = NumberType::Signed;
                    p_ = last;
                    return true;
                }
            } else if (std::from_chars(p_, last, u).ec == std::errc()) {
                type = NumberType::Unsigned;
                p_ = last;
                return true;
            }
        }
        const auto r = std::from_chars(p_, last, d);
        if (r.ec != std::errc() || r.ptr != last || !std::isfinite(d)) return false;
        type = NumberType::Float;
        p_ = last;
        return true;
    }
    bool number(json& out) {
        NumberType type{};
        std::int64_t i = 0;
        std::uint64_t u = 0;
        double d = 0;
        if (!scanned(type, i, u, d)) return false;
        if (type == NumberType::Signed) out = json(static_cast<json::number_integer_t>(i));
        else if (type == NumberType::Unsigned) out = json(static_cast<json::number_unsigned_t>(u));
        else out = json(d);
        return true;
    }
    // A number of a packed entry: the full reader converts integers to double (so "-0" is +0).
    bool packedNumber(double& out) {
        NumberType type{};
        std::int64_t i = 0;
        std::uint64_t u = 0;
        if (!scanned(type, i, u, out)) return false;
        if (type == NumberType::Signed) out = static_cast<double>(i);
        else if (type == NumberType::Unsigned) out = static_cast<double>(u);
        return true;
    }

    const char* p_;
    const char* end_;
    int maxDepth_;
    bool packPoints_;
};

}  // namespace

std::optional<nlohmann::json> parseWellFormedJson(std::string_view text, int maxDepth, bool packPoints) {
    try {
        json out;
        QuickReader reader(text, maxDepth, packPoints);
        if (!reader.read(out)) return std::nullopt;
        return out;
    } catch (const std::exception&) {  // bad_alloc: the full reader says so
        return std::nullopt;
    }
}

}  // namespace splinelab
