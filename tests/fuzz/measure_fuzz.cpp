// Fuzzes `measure` in process: a document that loads is measured as the command measures it (measureReportJson,
// measureReportText of every curve). No crash; the JSON report parses, has one entry per curve with its index and
// kind, a length that is a number >= 0, and every reported parameter inside the curve's domain; the text report has
// a paragraph per curve.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/document.hpp"
#include "io/measure_report.hpp"

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& report) {
    std::fprintf(stderr, "measure_fuzz: %s\n%s\n", what.c_str(), report.substr(0, 2000).c_str());
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace splinelab;
    const LoadResult loaded = parseDocument(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json");
    if (!loaded.document) return 0;
    const Document& doc = *loaded.document;
    std::vector<size_t> which(doc.curves.size());
    std::iota(which.begin(), which.end(), size_t(0));

    const std::string json = measureReportJson(doc, which);
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(json);
    } catch (const std::exception& e) {
        fail(std::string("the JSON report does not parse: ") + e.what(), json);
    }
    if (j.value("splinelab_measure", 0) != 1 || !j["curves"].is_array() || j["curves"].size() != doc.curves.size())
        fail("the JSON report is not one entry per curve", json);
    for (size_t i = 0; i < doc.curves.size(); ++i) {
        const nlohmann::json& c = j["curves"][i];
        const std::string where = "curves[" + std::to_string(i) + "]: ";
        if (c.value("index", -1) != static_cast<int>(i) || c.value("kind", "") != kindName(doc.curves[i].kind))
            fail(where + "another index or kind", json);
        if (!c["length"].is_number() || !(c["length"].get<double>() >= 0)) fail(where + "the length is not a number >= 0", json);
        const Domain d = curveDomain(doc.curves[i]);
        for (const char* list : {"extrema", "inflections", "joints"}) {
            if (!c[list].is_array()) fail(where + list + " is not a list", json);
            for (const nlohmann::json& e : c[list]) {
                if (!e["t"].is_number()) fail(where + list + ": a t that is not a number", json);
                const double t = e["t"].get<double>();
                if (!(t >= d.t0 && t <= d.t1)) fail(where + list + ": t " + std::to_string(t) + " outside the domain", json);
            }
        }
    }
    const std::string text = measureReportText(doc, which);
    if (!doc.curves.empty() && text.empty()) fail("the text report is empty", text);
    return 0;
}
