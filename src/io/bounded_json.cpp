// A SAX handler that builds nlohmann::json while it tracks depth and the JSON path. nlohmann's SAX parser
// is iterative, so refusing deep nesting here keeps the stack bounded on hostile input ("[[[[...").
#include "io/bounded_json.hpp"
#include "io/message_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

namespace splinelab {
namespace {

using nlohmann::json;

std::string lineColumn(std::string_view text, std::size_t offset) {
    std::size_t line = 1, column = 1;
    if (offset > text.size()) offset = text.size();
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Byte offset of the bracket that opens level maxDepth + 1 (outside strings), or text.size().
std::size_t offsetBeyondDepth(std::string_view text, int maxDepth) {
    int depth = 0;
    bool inString = false, escaped = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char ch = text[i];
        if (inString) {
            if (escaped) escaped = false;
            else if (ch == '\\') escaped = true;
            else if (ch == '"') inString = false;
        } else if (ch == '"') {
            inString = true;
        } else if (ch == '[' || ch == '{') {
            if (++depth > maxDepth) return i;
        } else if (ch == ']' || ch == '}') {
            --depth;
        }
    }
    return text.size();
}

class BoundedDomBuilder final : public nlohmann::json_sax<json> {
public:
    enum class Failure { None, Parser, Overflow, Depth, Duplicate };

    BoundedDomBuilder(int maxDepth, bool packPoints) : maxDepth_(maxDepth), packPoints_(packPoints) {}

    bool null() override {
        if (packing()) {
            Frame& f = frames_.back();
            if (!pendingOpen_ && f.tangents) return appendPacked(std::numeric_limits<double>::quiet_NaN(), 0, 0);
            if (!unpack()) return false;
        }
        return value(json(nullptr));
    }
    bool boolean(bool v) override { return unpack() && value(json(v)); }
    bool number_integer(number_integer_t v) override { return packNumber(static_cast<double>(v)) || (unpack() && value(json(v))); }
    bool number_unsigned(number_unsigned_t v) override { return packNumber(static_cast<double>(v)) || (unpack() && value(json(v))); }
    bool number_float(number_float_t v, const string_t&) override { return packNumber(v) || (unpack() && value(json(v))); }
    bool string(string_t& v) override { return unpack() && value(json(std::move(v))); }
    bool binary(binary_t&) override { return unpack() && value(json(nullptr)); }  // not produced by the JSON parser

    bool start_object(std::size_t) override { return unpack() && open(json::object()); }
    bool start_array(std::size_t) override {
        if (packing() && !pendingOpen_ && static_cast<int>(frames_.size()) < maxDepth_) {
            pendingOpen_ = true;  // an entry [x, y(, z)]: its numbers go to the packed bytes, not the DOM
            pendingCount_ = 0;
            return true;
        }
        if (!unpack()) return false;
        if (!open(json::array())) return false;
        // curves[i].points / .tangents of a document: packed while every entry fits.
        if (packPoints_ && frames_.size() == 4 && frames_[0].node->is_object() && frames_[0].hasKey &&
            frames_[0].key == "curves" && frames_[1].node->is_array() && frames_[2].node->is_object() &&
            frames_[2].hasKey && (frames_[2].key == "points" || frames_[2].key == "tangents")) {
            frames_.back().pack = true;
            frames_.back().tangents = frames_[2].key == "tangents";
        }
        return true;
    }
    bool end_object() override { return unpack() && close(); }
    bool end_array() override {
        if (packing()) {
            Frame& f = frames_.back();
            if (pendingOpen_) {
                const int n = pendingCount_;
                if ((n == 2 || n == 3) && (f.packDim == 0 || f.packDim == n)) {
                    pendingOpen_ = false;
                    f.packDim = n;
                    return appendPacked(pending_[0], pending_[1], n == 3 ? pending_[2] : 0.0);
                }
                if (!unpack()) return false;  // the entry's frame exists now: close it as the DOM would
                return close();
            }
            // The packed array itself ends: all of its entries fitted.
            if (f.packDim == 0) {
                if (!unpack()) return false;
            } else {
                const auto subtype = static_cast<std::uint64_t>(f.packDim);
                *f.node = json::binary(std::move(f.packed), subtype);
            }
        }
        return close();
    }

    bool key(string_t& k) override {
        if (!unpack()) return false;
        Frame& f = frames_.back();
        if (f.node->contains(k)) {
            f.hasKey = false;
            path_ = currentPath();
            message_ = "duplicate key \"" + printableInMessage(k) + "\"";
            failure_ = Failure::Duplicate;
            return false;
        }
        f.key = k;
        f.hasKey = true;
        return true;
    }

    bool parse_error(std::size_t position, const std::string& lastToken, const nlohmann::detail::exception& ex) override {
        unpack();  // the path names the entry being read, as it would without packing
        position_ = position;
        tokenLength_ = lastToken.size();
        path_ = currentPath();
        if (ex.id == 406) {  // out_of_range.406: a number too large for a double (1e999)
            failure_ = Failure::Overflow;
            message_ = lastToken + " is out of range for a number";
        } else {
            // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ..." -> "syntax error ..."
            failure_ = Failure::Parser;
            std::string what = ex.what();
            if (const auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
            message_ = "not valid JSON: " + what;
        }
        return false;
    }

    Failure failure() const { return failure_; }
    std::size_t position() const { return position_; }
    std::size_t tokenLength() const { return tokenLength_; }
    const std::string& message() const { return message_; }
    const std::string& path() const { return path_; }
    json& root() { return root_; }

private:
    struct Frame {
        json* node = nullptr;
        std::size_t count = 0;  // arrays: elements finished so far, i.e. the index of the element being read
        std::string key;        // objects: the key of the value being read
        bool hasKey = false;
        bool pack = false;      // entries go to packed while they fit (see parseBoundedJson)
        bool tangents = false;  // null entries fit too
        int packDim = 0;        // 2 or 3 once an entry is packed
        json::binary_t::container_type packed;
    };

    bool packing() const { return !frames_.empty() && frames_.back().pack; }

    // A number of an entry being packed (false: it does not fit, and the caller puts it in the DOM).
    bool packNumber(double v) {
        if (!packing() || !pendingOpen_ || pendingCount_ >= 3) return false;
        pending_[pendingCount_++] = v;
        return true;
    }
    bool appendPacked(double x, double y, double z) {
        Frame& f = frames_.back();
        const double xyz[3] = {x, y, z};
        const std::size_t at = f.packed.size();
        f.packed.resize(at + PackedPoints::kEntryBytes);
        std::memcpy(f.packed.data() + at, xyz, sizeof xyz);
        ++f.count;
        return true;
    }
    // Something that does not fit: the entries packed so far (and the one being read) become DOM nodes, and
    // the array is read on as the DOM always reads it. Returns false only when that hits the depth limit.
    bool unpack() {
        if (!packing()) return true;
        Frame& f = frames_.back();
        f.pack = false;
        const json::binary_t::container_type packed = std::move(f.packed);
        const int dim = f.packDim;
        f.count = 0;
        for (std::size_t at = 0; at < packed.size(); at += PackedPoints::kEntryBytes) {
            double xyz[3];
            std::memcpy(xyz, packed.data() + at, sizeof xyz);
            if (std::isnan(xyz[0])) f.node->push_back(json(nullptr));
            else if (dim == 3) f.node->push_back(json::array({xyz[0], xyz[1], xyz[2]}));
            else f.node->push_back(json::array({xyz[0], xyz[1]}));
            ++f.count;
        }
        if (pendingOpen_) {
            pendingOpen_ = false;
            if (!open(json::array())) return false;
            for (int k = 0; k < pendingCount_; ++k) value(json(pending_[k]));
        }
        return true;
    }

    json* place(json&& v) {
        if (frames_.empty()) {
            root_ = std::move(v);
            return &root_;
        }
        Frame& f = frames_.back();
        if (f.node->is_array()) {
            f.node->push_back(std::move(v));
            return &f.node->back();
        }
        json& slot = (*f.node)[f.key];
        slot = std::move(v);
        return &slot;
    }
    void finishedOne() {
        if (frames_.empty()) return;
        Frame& f = frames_.back();
        if (f.node->is_array()) ++f.count;
        else f.hasKey = false;
    }
    bool value(json&& v) {
        place(std::move(v));
        finishedOne();
        return true;
    }
    bool open(json&& container) {
        if (static_cast<int>(frames_.size()) >= maxDepth_) {
            failure_ = Failure::Depth;
            message_ = "nested deeper than " + std::to_string(maxDepth_) + " levels";
            return false;
        }
        json* node = place(std::move(container));
        Frame frame;
        frame.node = node;
        frames_.push_back(std::move(frame));
        return true;
    }
    bool close() {
        frames_.pop_back();
        finishedOne();
        return true;
    }
    std::string currentPath() const {
        std::string p;
        for (const Frame& f : frames_) {
            if (f.node->is_array()) {
                p += '[' + std::to_string(f.count) + ']';
            } else if (f.hasKey) {
                if (!p.empty()) p += '.';
                p += printableInMessage(f.key);
            }
        }
        return p;
    }

    int maxDepth_;
    bool packPoints_ = false;
    bool pendingOpen_ = false;  // inside an entry [x, y(, z)] of a packed array
    int pendingCount_ = 0;
    double pending_[3] = {0, 0, 0};
    json root_;
    std::vector<Frame> frames_;
    Failure failure_ = Failure::None;
    std::size_t position_ = 0;
    std::size_t tokenLength_ = 0;
    std::string message_;
    std::string path_;
};

}  // namespace

BoundedJsonResult parseBoundedJson(std::string_view text, int maxDepth, bool packPoints) {
    if (auto quick = parseWellFormedJson(text, maxDepth, packPoints)) {
        BoundedJsonResult result;
        result.value = std::move(quick);
        return result;
    }
    return parseBoundedJsonFully(text, maxDepth, packPoints);
}

BoundedJsonResult parseBoundedJsonFully(std::string_view text, int maxDepth, bool packPoints) {
    BoundedJsonResult result;
    BoundedDomBuilder builder(maxDepth, packPoints);
    bool ok = false;
    try {
        ok = json::sax_parse(text.data(), text.data() + text.size(), &builder, nlohmann::detail::input_format_t::json,
                             /*strict=*/true);
    } catch (const std::exception& e) {  // bad_alloc: still a value, not a throw
        result.error = std::string("cannot read the JSON: ") + e.what();
        return result;
    }
    if (ok) {
        result.value = std::move(builder.root());
        return result;
    }
    // nlohmann's position counts the bytes read, the offending one included.
    const std::size_t at = builder.position() == 0 ? 0 : builder.position() - 1;
    switch (builder.failure()) {
        case BoundedDomBuilder::Failure::Overflow:
            result.error = (builder.path().empty() ? std::string() : builder.path() + ": ") + builder.message() + " (" +
                           lineColumn(text, builder.position() - std::min(builder.position(), builder.tokenLength())) + ")";
            break;
        case BoundedDomBuilder::Failure::Duplicate:
            result.error = (builder.path().empty() ? std::string() : builder.path() + ": ") + builder.message();
            break;
        case BoundedDomBuilder::Failure::Depth:
            result.error = lineColumn(text, offsetBeyondDepth(text, maxDepth)) + ": " + builder.message();
            break;
        case BoundedDomBuilder::Failure::Parser:
        case BoundedDomBuilder::Failure::None:
            result.error = lineColumn(text, at) + ": " + builder.message();
            break;
    }
    return result;
}

}  // namespace splinelab
