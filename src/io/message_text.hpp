// Text from a document quoted in a loader message: one line, bounded length (found by document_fuzz: a key
// "a\nb" in "duplicate key" broke the one-line promise).
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace splinelab {

// Control characters escaped as JSON writes them (\n, \t, \u001b), and text past maxBytes cut at a character
// boundary with "...": a message names a value, it does not repeat a megabyte of it.
inline std::string printableInMessage(std::string_view text, std::size_t maxBytes = 64) {
    std::string out;
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (out.size() >= maxBytes && (c & 0xC0) != 0x80) {
            out += "...";
            break;
        }
        if (c == '\n') out += "\\n";
        else if (c == '\r') out += "\\r";
        else if (c == '\t') out += "\\t";
        else if (c < 0x20 || c == 0x7f) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
            out += escaped;
        } else {
            out += ch;
        }
    }
    return out;
}

}  // namespace splinelab
