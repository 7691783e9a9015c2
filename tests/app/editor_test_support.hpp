// Helpers for editor tests: small documents with known pixel positions, and a temporary folder.
#pragma once

#include <filesystem>
#include <random>
#include <string>

#include "editor/editor_state.hpp"

namespace splinelab::test {

// A 800 x 600 window on the view [0, 800] x [0, 600]: one world unit per pixel, world (x, y) at pixel
// (x, 600 - y) by the render mapping column = (x - x0) / (x1 - x0) * W, row = (y1 - y) / (y1 - y0) * H.
inline constexpr int kW = 800, kH = 600;
inline glm::dvec2 px(double x, double y) { return {x, kH - y}; }

inline Curve makeCurve(CurveKind kind, std::vector<Point> pts, std::string name = "") {
    Curve c;
    c.kind = kind;
    c.points = std::move(pts);
    c.name = std::move(name);
    return c;
}

inline EditorState stateWith(std::vector<Curve> curves) {
    Document doc;
    doc.view = Box2{{0, 0}, {kW, kH}};
    doc.curves = std::move(curves);
    return makeEditorState(std::move(doc), "", {kW, kH});
}

inline std::filesystem::path tempDir(const std::string& name) {
    std::random_device rd;
    auto dir = std::filesystem::temp_directory_path() / ("splinelab-" + name + "-" + std::to_string(rd()));
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace splinelab::test
