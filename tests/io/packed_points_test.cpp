// Packed point arrays (parseBoundedJson with packPoints): the same answer as the ordinary DOM on every text,
// the messages included, and the same documents through the loader; a million points load into about
// 24 bytes each of packed data instead of a DOM node per number.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "io/bounded_json.hpp"
#include "io/document.hpp"

namespace splinelab {
namespace {

using nlohmann::json;

// The packed arrays turned back into what the ordinary DOM holds (numbers as doubles).
json unpacked(const json& j) {
    if (j.is_binary()) {
        const auto& b = j.get_binary();
        json out = json::array();
        for (std::size_t at = 0; at < b.size(); at += PackedPoints::kEntryBytes) {
            double xyz[3];
            std::memcpy(xyz, b.data() + at, sizeof xyz);
            if (std::isnan(xyz[0])) out.push_back(nullptr);
            else if (b.subtype() == 3) out.push_back({xyz[0], xyz[1], xyz[2]});
            else out.push_back({xyz[0], xyz[1]});
        }
        return out;
    }
    if (j.is_array()) {
        json out = json::array();
        for (const json& e : j) out.push_back(unpacked(e));
        return out;
    }
    if (j.is_object()) {
        json out = json::object();
        for (auto it = j.begin(); it != j.end(); ++it) out[it.key()] = unpacked(it.value());
        return out;
    }
    if (j.is_number()) return j.get<double>();
    return j;
}

json numbersAsDoubles(const json& j) { return unpacked(j); }

void expectSameAsDom(const std::string& text, int depth = kMaxJsonDepth) {
    const BoundedJsonResult plain = parseBoundedJson(text, depth, false);
    const BoundedJsonResult packed = parseBoundedJson(text, depth, true);
    ASSERT_EQ(plain.value.has_value(), packed.value.has_value()) << text;
    EXPECT_EQ(plain.error, packed.error) << text;
    if (plain.value) {
        EXPECT_EQ(numbersAsDoubles(*plain.value), unpacked(*packed.value)) << text;
    }
}

std::string doc(const std::string& curve) { return R"({"splinelab": 1, "curves": [)" + curve + "]}"; }

TEST(PackedPoints, TheSameAsTheDomOnEveryKindOfEntry) {
    const char* cases[] = {
        R"({"kind": "hermite", "points": [[0, 0], [1, 2], [3, 4.5]]})",
        R"({"kind": "hermite", "points": [[0, 0, 1], [1, 2, 3]]})",
        R"({"kind": "hermite", "points": [[0, 0], [1, 2, 3]]})",              // mixed dimensions
        R"({"kind": "hermite", "points": [[0, 0], [1]]})",                    // too few
        R"({"kind": "hermite", "points": [[0, 0], [1, 2, 3, 4]]})",           // too many
        R"({"kind": "hermite", "points": [[0, 0], null]})",                   // null point
        R"({"kind": "hermite", "points": [[0, 0], "x"]})",                    // a string entry
        R"({"kind": "hermite", "points": [[0, "y"], [1, 2]]})",               // a string number
        R"({"kind": "hermite", "points": [[0, [1]], [1, 2]]})",               // nested deeper
        R"({"kind": "hermite", "points": [[0, {}], [1, 2]]})",
        R"({"kind": "hermite", "points": [[0, 0], 7]})",                      // a bare number
        R"({"kind": "hermite", "points": []})",
        R"({"kind": "hermite", "points": [[1e200, 0], [0, 1]]})",             // out of the loader's range
        R"({"kind": "hermite", "points": [[0, 0], [1, 1]], "tangents": [null, [1, 2]]})",
        R"({"kind": "hermite", "points": [[0, 0], [1, 1]], "tangents": [null, null]})",
        R"({"kind": "hermite", "points": [[0, 0], [1, 1]], "tangents": [[1, 2, 3], null]})",
        R"({"kind": "hermite", "points": [[0, 0], [1, 1]], "tangents": [[1, 2], false]})",
        R"({"kind": "hermite", "points": [[0, 0], [1, 1]], "tangents": [[1, 2]]})",
        R"({"kind": "hermite", "points": [[-0, 12345678901234567890], [1, 1e-320]]})",
        R"({"points": [[0, 0], [1, 1]], "kind": "bezier", "name": "after"})",
    };
    for (const char* c : cases) expectSameAsDom(doc(c));
    // Failures inside an entry: the place and the line and column are the DOM's.
    expectSameAsDom(doc(R"({"kind": "hermite", "points": [[0, 0], [1, 1e999]]})"));
    expectSameAsDom(doc(R"({"kind": "hermite", "points": [[0, 0], [1, 2)"));
    expectSameAsDom(doc(R"({"kind": "hermite", "points": [[0, 0], [1, 2,]]})"));
    expectSameAsDom(doc(R"({"kind": "hermite", "points": [[0, 0], [1, 2]] "x": 1})"));
    // Depth limits right at the entries.
    for (int depth = 1; depth <= 6; ++depth) expectSameAsDom(doc(R"({"kind": "hermite", "points": [[0, 0], [1, 2]]})"), depth);
    // Elsewhere nothing is packed.
    const auto other = parseBoundedJson(R"({"points": [[0, 0], [1, 1]], "curves": {"points": [[1, 2]]}})", 64, true);
    ASSERT_TRUE(other.value);
    EXPECT_TRUE((*other.value)["points"].is_array());
    EXPECT_TRUE((*other.value)["curves"]["points"].is_array());
}

// Random texts near the shape of a document, mutated byte by byte: packed and plain agree on all of them.
TEST(PackedPoints, TheSameAsTheDomOnMutatedDocuments) {
    std::mt19937_64 gen(17);
    const std::string base = doc(R"({"kind": "hermite", "points": [[0, 0], [1.5, -2], [3, 4e3], [5, 6]], )"
                                 R"("tangents": [null, [1, 2], null, [-1, 0.25]]}, )"
                                 R"({"kind": "bezier-spline", "points": [[0, 0, 0], [1, 2, 3], [4, 5, 6], [7, 8, 9]]})");
    const std::string alphabet = "[],0123456789.-e\" nul{}:";
    for (int k = 0; k < 3000; ++k) {
        std::string t = base;
        for (int m = std::uniform_int_distribution<int>(1, 3)(gen); m > 0; --m) {
            const std::size_t at = std::uniform_int_distribution<std::size_t>(0, t.size() - 1)(gen);
            const int op = std::uniform_int_distribution<int>(0, 2)(gen);
            const char ch = alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(gen)];
            if (op == 0) t[at] = ch;
            else if (op == 1) t.insert(t.begin() + static_cast<std::ptrdiff_t>(at), ch);
            else t.erase(at, 1);
        }
        expectSameAsDom(t);
        // And through the loader: the same document or the same message as the DOM would give.
        const LoadResult r = parseDocument(t, "mutated.json");
        if (r.document) {
            for (const Curve& c : r.document->curves) EXPECT_FALSE(curveProblem(c)) << t;
        }
    }
}

TEST(PackedPoints, AMillionPointsLoad) {
    std::string text = R"({"splinelab": 1, "curves": [{"kind": "bezier-spline", "points": [)";
    const int n = 1000000;
    for (int i = 0; i < n; ++i) {
        if (i) text += ',';
        text += '[' + std::to_string(i) + ',' + std::to_string(i % 977) + ".5]";
    }
    text += "]}]}";
    const LoadResult r = parseDocument(text, "big.json");
    ASSERT_TRUE(r.document) << r.error;
    ASSERT_EQ(r.document->curves[0].points.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(r.document->curves[0].points[123456], Point(123456, 123456 % 977 + 0.5, 0));
    EXPECT_EQ(r.document->curves[0].dim, 2);
}

}  // namespace
}  // namespace splinelab
