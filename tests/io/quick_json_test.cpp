// The quick JSON reader against the full one: where it answers, the very values the full reader gives (types
// and bits); it answers on well-formed documents (so the fast path is really taken); it gives up on every text
// the full reader refuses, so every message and its place still come from the full reader.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "io/bounded_json.hpp"
#include "io/document.hpp"
#include "io_test_support.hpp"
#include "same_json.hpp"

namespace splinelab {
namespace {

using jsontest::sameJson;

// Where the quick reader answers, the full reader accepts the text and reads the same value; returns whether
// the quick reader answered.
bool quickAgrees(const std::string& text, int depth = kMaxJsonDepth, bool pack = true) {
    const auto quick = parseWellFormedJson(text, depth, pack);
    const BoundedJsonResult full = parseBoundedJsonFully(text, depth, pack);
    if (!quick) return false;
    EXPECT_TRUE(full.value.has_value()) << "quick accepted what the full reader refuses (" << full.error << "): " << text;
    if (full.value) {
        EXPECT_TRUE(sameJson(*quick, *full.value)) << text << "\nquick: " << quick->dump() << "\nfull:  " << full.value->dump();
    }
    return true;
}

std::string doc(const std::string& curves) { return R"({"splinelab": 1, "curves": [)" + curves + "]}"; }

TEST(QuickJson, AnswersWellFormedDocumentsWithTheFullReadersValues) {
    const char* texts[] = {
        R"({"splinelab": 1, "view": {"min": [0, 0], "max": [800, 600.5]}, "curves": []})",
        R"(  {"splinelab": 1, "curves": [{"kind": "hermite", "points": [[0, 0], [1, 2], [3, 4.5]]}]}  )",
        "\xEF\xBB\xBF{\"splinelab\": 1, \"curves\": []}",  // a byte order mark
        R"({"splinelab": 1, "curves": [{"kind": "hermite", "closed": true, "hidden": false, "points": [[0, 0, 1], [1, 2, 3]],
            "tangents": [null, [1, 2, 3]]}]})",
        "{\"splinelab\": 1, \"curves\": [{\"name\": \"caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80 \x7F\", \"kind\": \"bezier\", \"points\": [[0,0],[1,1]]}]}",
        // Numbers at the edges of nlohmann's types: -0 is a signed integer 0 (and +0 once packed), integers
        // beyond 64 bits are doubles, exponents and fractions make doubles.
        R"({"splinelab": -0, "a": [-0, 0, -0.0, 18446744073709551615, 18446744073709551616, -9223372036854775808,
            -9223372036854775809, 1e308, 1.7976931348623157e308, 2.2250738585072014e-308, 1E2, 1e+2, 0.1, 123456789012345678901234567890],
            "curves": [{"points": [[-0, 18446744073709551616], [-9223372036854775809, 0.30000000000000004]]}]})",
        // The spline families' keys (issue 12): plain arrays and numbers, none packed but points.
        R"({"splinelab": 1, "curves": [{"kind": "bspline", "degree": 2, "closed": false, "points": [[1, 0], [1, 1], [0, 1]],
            "knots": [0, 0, 0, 1, 1, 1], "weights": [1, 0.7071067811865476, 1]},
            {"kind": "natural-cubic", "points": [[0, 0, 0], [1, 1, 1]], "end_tangents": [[1, 0, 0], null]},
            {"kind": "natural-cubic", "points": [[0, 0], [1, 1]], "end_tangents": [null, null]},
            {"kind": "catmull-rom", "alpha": 0, "closed": true, "points": [[0, 0], [1, 1], [2, 0]]}]})",
        // Only root.curves[i].points and .tangents are packed.
        R"({"points": [[0, 0], [1, 1]], "curves": [[[1, 2]], {"x": {"points": [[1, 2]]}, "points": {"a": [1, 2]}}]})",
        R"({"curves": {"points": [[1, 2]]}})",
        R"([{"curves": [{"points": [[1, 2]]}]}])",
        R"("just a string")", R"(true)", R"(null)", R"(-12.5e-3)", R"([])", R"({})",
    };
    for (const char* t : texts) EXPECT_TRUE(quickAgrees(t)) << t;
    for (const char* t : texts) EXPECT_TRUE(quickAgrees(t, kMaxJsonDepth, false)) << t;
    // Subnormal results and underflow: whether the quick reader answers is its own business, the value is not.
    for (const char* t : {"4.9e-324", "[2.5e-320, -1e-310]", "1e-400", "-1e-400", "[[1e-320, 0]]"}) quickAgrees(t);
}

TEST(QuickJson, AnswersEveryBundledDocumentAndEverySavedOne) {
    int seen = 0;
    for (const auto& e : std::filesystem::recursive_directory_iterator(std::filesystem::path(SPLINELAB_SOURCE_DIR) / "assets")) {
        if (e.path().extension() != ".json") continue;
        const std::string text = iotest::readText(e.path());
        EXPECT_TRUE(quickAgrees(text)) << e.path();
        const LoadResult loaded = parseDocument(text, e.path().string());
        if (!loaded.document) continue;  // the tour's script, not a document
        EXPECT_TRUE(quickAgrees(serializeDocument(*loaded.document))) << e.path();
        ++seen;
    }
    EXPECT_GE(seen, 10);
}

// The texts the full reader refuses, and those the quick reader leaves to it: the quick reader gives up, so
// parseBoundedJson gives the full reader's message.
TEST(QuickJson, GivesUpWhereTheFullReaderHasSomethingToSay) {
    const std::string texts[] = {
        "", "   ", "\xEF\xBB", "\xEF\xBB\xBE{}", "{", "{\"a\" 1}", "{\"a\": 1,}", "[1, 2,]", "[1 2]", "01", "1.", ".5", "-",
        "1e", "1e+", "+1", "NaN", "Infinity", "tru", "nul", "[1]x", "{\"a\": 1}}", "\"a\nb\"", "\"a\\nb\"", "\"\\u00e9\"",
        std::string("[1, \0]", 6), "\"\xC0\xAF\"", "\"\xED\xA0\x80\"", "\"\xF4\x90\x80\x80\"", "\"\xE2\x82\"",
        R"({"a": 1, "a": 2})", "1e999", "-1e400", R"([1e309])",
        doc(R"({"kind": "hermite", "points": [[0, 0], [1, 2, 3]]})"),  // mixed dimensions: the full reader unpacks
        doc(R"({"kind": "hermite", "points": [[0, 0], [1]]})"),
        doc(R"({"kind": "hermite", "points": [[0, 0], null]})"),
        doc(R"({"kind": "hermite", "points": [[0, 0], [1, 2, 3, 4]]})"),
        doc(R"({"kind": "hermite", "points": [[0, 0], [1, 1e999]]})"),
        std::string(100, '[') + std::string(100, ']'),
    };
    for (const std::string& t : texts) {
        EXPECT_FALSE(parseWellFormedJson(t, kMaxJsonDepth, true)) << t;
        const BoundedJsonResult full = parseBoundedJsonFully(t, kMaxJsonDepth, true);
        const BoundedJsonResult both = parseBoundedJson(t, kMaxJsonDepth, true);
        EXPECT_EQ(both.error, full.error) << t;
        EXPECT_EQ(both.value.has_value(), full.value.has_value()) << t;
    }
}

TEST(QuickJson, DepthLimitsAsTheFullReaders) {
    const std::string t = doc(R"({"kind": "hermite", "points": [[0, 0], [1, 2]], "tangents": [null, [1, 1]]})");
    for (int depth = 1; depth <= 6; ++depth) {
        const bool answered = quickAgrees(t, depth);
        EXPECT_EQ(answered, depth >= 5) << depth;  // the entries of points sit at level 5
        if (!answered) {
            EXPECT_EQ(parseBoundedJson(t, depth, true).error, parseBoundedJsonFully(t, depth, true).error);
        }
    }
    EXPECT_TRUE(quickAgrees(std::string(64, '[') + std::string(64, ']')));
    EXPECT_FALSE(quickAgrees(std::string(65, '[') + std::string(65, ']')));
}

// Every UTF-8 sequence of one to three bytes and a sweep of four-byte ones inside a string: the quick reader
// accepts exactly what nlohmann accepts (RFC 3629's table).
TEST(QuickJson, ReadsUtf8ExactlyAsTheFullReaderDoes) {
    auto check = [](const std::string& bytes) {
        const std::string t = "\"" + bytes + "\"";
        const bool quick = quickAgrees(t);
        if (bytes.find_first_of("\"\\") == std::string::npos) {
            EXPECT_EQ(quick, parseBoundedJsonFully(t).value.has_value()) << testing::PrintToString(bytes);
        }
    };
    for (int a = 0x20; a < 0x100; ++a) {
        check(std::string(1, static_cast<char>(a)));
        for (int b = 0x00; b < 0x100; b += (a >= 0x80 ? 1 : 37)) {
            check({static_cast<char>(a), static_cast<char>(b)});
            if (a >= 0xE0) {
                check({static_cast<char>(a), static_cast<char>(b), '\x80'});
                check({static_cast<char>(a), static_cast<char>(b), '\xBF'});
                check({static_cast<char>(a), static_cast<char>(b), '\xC0'});
                check({static_cast<char>(a), static_cast<char>(b), '\x80', '\x80'});
                check({static_cast<char>(a), static_cast<char>(b), '\xBF', '\xBF'});
            }
        }
    }
}

// Random documents with numbers of every shape, and the same documents mutated byte by byte: where the quick
// reader answers, it agrees with the full one; the unmutated ones it always answers.
TEST(QuickJson, AgreesWithTheFullReaderOnRandomAndMutatedDocuments) {
    std::mt19937_64 gen(29);
    auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(gen); };
    auto number = [&]() -> std::string {
        switch (pick(8)) {
            case 0: return std::to_string(std::uniform_int_distribution<long long>()(gen));
            case 1: return std::to_string(pick(2000) - 1000);
            case 2: { char b[40]; std::snprintf(b, sizeof b, "%.17g", std::uniform_real_distribution<double>(-1e3, 1e3)(gen)); return b; }
            case 3: { char b[40]; std::snprintf(b, sizeof b, "%.3e", std::uniform_real_distribution<double>(-1, 1)(gen) * std::pow(10.0, pick(600) - 300)); return b; }
            case 4: return std::string(pick(2) ? "-" : "") + std::string(1 + pick(30), static_cast<char>('1' + pick(9)));
            case 5: return pick(2) ? "-0" : "0.0";
            case 6: { char b[40]; std::snprintf(b, sizeof b, "%.17g", std::uniform_real_distribution<double>(0, 1)(gen)); return b; }
            default: { char b[40]; std::snprintf(b, sizeof b, "%.6f", std::uniform_real_distribution<double>(-1e6, 1e6)(gen)); return b; }
        }
    };
    const std::string alphabet = "[],0123456789.-+eE\" nul{}:\\\xC3\xA9";
    int answered = 0;
    for (int k = 0; k < 1500; ++k) {
        std::string curves;
        for (int c = pick(4); c >= 0; --c) {
            const int dim = 2 + pick(2), n = 1 + pick(6);
            std::string pts, tans;
            for (int i = 0; i < n; ++i) {
                std::string e = '[' + number();
                for (int d = 1; d < dim; ++d) e += ", " + number();
                e += "]";
                if (i) {
                    pts += ", ";
                    tans += ", ";
                }
                pts += e;
                tans += pick(3) ? e : std::string("null");
            }
            if (!curves.empty()) curves += ", ";
            curves += R"({"name": "c)" + std::to_string(c) + R"(", "kind": "hermite", "points": [)" + pts + "]" +
                      (pick(2) ? ", \"tangents\": [" + tans + "]" : "") + "}";
        }
        const std::string base = R"({"splinelab": )" + number() + R"(, "view": {"min": [)" + number() + ", " + number() +
                                 "], \"max\": [" + number() + ", " + number() + "]}, \"curves\": [" + curves + "]}";
        answered += quickAgrees(base);
        std::string t = base;
        for (int m = 1 + pick(3); m > 0; --m) {
            const std::size_t at = static_cast<std::size_t>(pick(static_cast<int>(t.size())));
            const char ch = alphabet[static_cast<std::size_t>(pick(static_cast<int>(alphabet.size())))];
            const int op = pick(3);
            if (op == 0) t[at] = ch;
            else if (op == 1) t.insert(t.begin() + static_cast<std::ptrdiff_t>(at), ch);
            else t.erase(at, 1);
        }
        quickAgrees(t);
        const BoundedJsonResult both = parseBoundedJson(t, kMaxJsonDepth, true), full = parseBoundedJsonFully(t, kMaxJsonDepth, true);
        EXPECT_EQ(both.error, full.error) << t;
    }
    EXPECT_EQ(answered, 1500);  // no number here is out of a double's normal range
}

}  // namespace
}  // namespace splinelab
