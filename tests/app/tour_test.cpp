// The bundled tour: every stop's document is embedded and loads; the tour description is checked.
#include <gtest/gtest.h>

#include <filesystem>

#include "editor/bundled.hpp"

namespace splinelab {
namespace {

TEST(BundledTour, EveryLectureFigureIsAStopAndLoads) {
    const TourResult t = bundledTour();
    ASSERT_TRUE(t.error.empty()) << t.error;
    size_t figures = 0;
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(SPLINELAB_SOURCE_DIR) / "assets/lecture"))
        if (e.path().extension() == ".json") ++figures;
    EXPECT_EQ(t.stops.size(), figures);
    for (const TourStop& s : t.stops) {
        EXPECT_FALSE(s.title.empty());
        EXPECT_FALSE(s.text.empty()) << s.sourceName;
        EXPECT_FALSE(s.document.curves.empty()) << s.sourceName;
        for (const Curve& c : s.document.curves) EXPECT_FALSE(curveProblem(c)) << s.sourceName;
    }
}

TEST(BundledTour, BadDescriptionsAreNamed) {
    auto none = [](std::string_view) -> std::optional<std::string_view> { return std::nullopt; };
    EXPECT_NE(parseTour("[]", none).error.find("not a JSON object"), std::string::npos);
    EXPECT_NE(parseTour(R"({"splinelab-tour": 1, "stops": [{"document": "x.json"}]})", none).error.find("stops[0].document"),
              std::string::npos);
    auto one = [](std::string_view) -> std::optional<std::string_view> {
        return R"({"splinelab": 1, "curves": [{"kind": "bezier", "points": [[0, 0], [1, 1]]}]})";
    };
    const TourResult ok = parseTour(R"({"splinelab-tour": 1, "stops": [{"document": "x.json", "show": "curve,grid", "mu": 0.75}]})", one);
    ASSERT_TRUE(ok.error.empty()) << ok.error;
    EXPECT_EQ(ok.stops[0].layers, (Layers{true, false, false, false, false, true}));
    EXPECT_EQ(ok.stops[0].mu, 0.75);
    EXPECT_NE(parseTour(R"({"splinelab-tour": 1, "stops": [{"document": "x.json", "show": "curves"}]})", one).error.find(".show"),
              std::string::npos);
}

}  // namespace
}  // namespace splinelab
