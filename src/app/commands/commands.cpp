// What every command shares: how a failure is reported on the command line, and which curve --curve names.
#include "commands/commands.hpp"

#include <charconv>
#include <cstdio>

#include "io/atomic_file.hpp"
#include "io/message_text.hpp"

namespace splinelab {

CurvePick pickCurve(const Document& doc, const std::string& which) {
    if (const std::optional<size_t> index = findCurve(doc, which)) return {*index, {}};
    const size_t n = doc.curves.size();
    return {std::nullopt, "--curve " + printableInMessage(which) + ": no curve has that name" +
                              (n == 0 ? std::string(", and the document has no curves")
                                      : ", and it is not an index from 0 to " + std::to_string(n - 1))};
}

void reportError(const std::string& message) {
    std::string line = message;
    for (char& ch : line)
        if (ch == '\n' || ch == '\r') ch = ' ';
    std::fprintf(stderr, "splinelab: %s\n", line.c_str());
}

std::optional<Document> loadOrReport(const std::string& path) {
    LoadResult loaded = loadDocument(path);
    if (!loaded.document) reportError(loaded.error);
    return std::move(loaded.document);
}

std::optional<std::vector<size_t>> curvesOrReport(const Document& doc, const std::optional<std::string>& which) {
    std::vector<size_t> out;
    if (!which) {
        for (size_t i = 0; i < doc.curves.size(); ++i) out.push_back(i);
        return out;
    }
    const CurvePick pick = pickCurve(doc, *which);
    if (!pick.index) {
        reportError(pick.error);
        return std::nullopt;
    }
    out.push_back(*pick.index);
    return out;
}

bool writeOutputOrReport(const std::string& output, std::string_view text, const char* what) {
    if (output.empty()) {
        if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
            reportError(std::string("cannot write ") + what + " to standard output");
            return false;
        }
        return true;
    }
    const WriteResult w = writeFileAtomic(output, text);
    if (!w.ok) reportError(w.error);
    return w.ok;
}

}  // namespace splinelab
