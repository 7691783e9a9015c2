// A SAX handler that builds nlohmann::json while it tracks depth and the JSON path. nlohmann's SAX parser
// is iterative, so refusing deep nesting here keeps the stack bounded on hostile input ("[[[[...").
#include "io/bounded_json.hpp"
#include "io/message_text.hpp"

#include <algorithm>
#include <cstddef>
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

    explicit BoundedDomBuilder(int maxDepth) : maxDepth_(maxDepth) {}

    bool null() override { return value(json(nullptr)); }
    bool boolean(bool v) override { return value(json(v)); }
    bool number_integer(number_integer_t v) override { return value(json(v)); }
    bool number_unsigned(number_unsigned_t v) override { return value(json(v)); }
    bool number_float(number_float_t v, const string_t&) override { return value(json(v)); }
    bool string(string_t& v) override { return value(json(std::move(v))); }
    bool binary(binary_t&) override { return value(json(nullptr)); }  // not produced by the JSON parser

    bool start_object(std::size_t) override { return open(json::object()); }
    bool start_array(std::size_t) override { return open(json::array()); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }

    bool key(string_t& k) override {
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
    };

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
    json root_;
    std::vector<Frame> frames_;
    Failure failure_ = Failure::None;
    std::size_t position_ = 0;
    std::size_t tokenLength_ = 0;
    std::string message_;
    std::string path_;
};

}  // namespace

BoundedJsonResult parseBoundedJson(std::string_view text, int maxDepth) {
    BoundedJsonResult result;
    BoundedDomBuilder builder(maxDepth);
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
