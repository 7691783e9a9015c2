// `splinelab render DOC -o OUT.png`: draws a document headless (an offscreen context) through the same Renderer
// as the editor, and writes a reproducible PNG atomically. Every argument is checked before anything is drawn.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "commands/commands.hpp"
#include "editor/headless_ui.hpp"
#include "io/document.hpp"
#include "io/png.hpp"
#include "platform/offscreen_context.hpp"
#include "render/renderer.hpp"

namespace splinelab {

namespace {

constexpr int kMaxImageSide = 16384;
constexpr const char* kLayerList = "curve, points, polygon, construction, tangents, grid, ui";

std::optional<glm::ivec2> parseSize(const std::string& text) {
    const size_t x = text.find('x');
    if (x == std::string::npos || x == 0 || x + 1 == text.size()) return std::nullopt;
    auto number = [](const std::string& s) -> int {
        if (s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos) return -1;
        return std::atoi(s.c_str());
    };
    const int w = number(text.substr(0, x)), h = number(text.substr(x + 1));
    if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide) return std::nullopt;
    return glm::ivec2(w, h);
}

}  // namespace

void addRenderOptions(CLI::App& cmd, RenderArgs& args) {
    cmd.add_option("DOC", args.doc, "The document to draw")->required();
    cmd.add_option("-o,--output", args.output, "The PNG to write (atomically: all of it or nothing)")->required();
    cmd.add_option("--size", args.size, "Image size WxH in pixels")->capture_default_str();
    cmd.add_option("--mu", args.mu, "Parameter in [0, 1] of de Casteljau's construction (shows it by default)")
        ->check([](const std::string& s) -> std::string {
            char* end = nullptr;
            const double v = std::strtod(s.c_str(), &end);
            if (end == s.c_str() || *end != '\0' || !(v >= 0 && v <= 1)) return "mu must be in [0, 1], got '" + s + "'";
            return {};
        });
    cmd.add_option("--show", args.show,
                   std::string("Comma list of layers among ") + kLayerList +
                       " (default: curve,points,polygon,tangents,grid, plus construction when --mu is given)");
    cmd.add_option("--theme", args.theme, "light (default) or dark");
}

int runRender(const RenderArgs& args) {
    const std::optional<glm::ivec2> size = parseSize(args.size);
    if (!size) {
        reportError("--size: expected WxH with W and H in 1.." + std::to_string(kMaxImageSide) + ", got '" + args.size + "'");
        return kExitBadInput;
    }
    const bool muGiven = args.mu >= 0 || std::isnan(args.mu);
    if (muGiven && !(args.mu >= 0 && args.mu <= 1)) {
        reportError("--mu: must be in [0, 1]");
        return kExitBadInput;
    }
    SceneStyle style;
    if (muGiven) {
        style.mu = args.mu;
        style.layers.construction = true;
    }
    bool ui = false;
    if (!args.show.empty()) {
        style.layers = Layers{false, false, false, false, false, false};
        std::stringstream list(args.show);
        std::string name;
        while (std::getline(list, name, ',')) {
            if (name == "ui") {
                ui = true;
            } else if (!setLayerByName(style.layers, name, true)) {
                reportError("--show: unknown layer '" + name + "' (expected a comma list of " + kLayerList + ")");
                return kExitBadInput;
            }
        }
        if (args.show.back() == ',') {
            reportError("--show: empty layer name in '" + args.show + "'");
            return kExitBadInput;
        }
    }
    if (args.theme == "dark") {
        style.theme = Theme::Dark;
    } else if (!args.theme.empty() && args.theme != "light") {
        reportError("--theme: expected light or dark, got '" + args.theme + "'");
        return kExitBadInput;
    }
    if (args.output.empty()) {
        reportError("-o: the output file name is empty");
        return kExitBadInput;
    }
    const LoadResult loaded = loadDocument(args.doc);
    if (!loaded.document) {
        reportError(loaded.error);
        return kExitBadInput;
    }
    const Document& doc = *loaded.document;

    std::string error;
    const std::unique_ptr<OffscreenContext> context = OffscreenContext::create(error);
    if (!context) {
        reportError("render: " + error);
        return kExitFailure;
    }
    // One draw: keep no strokes for a next one, so memory does not grow with the document.
    RendererOptions once;
    once.keepStrokes = false;
    const std::unique_ptr<Renderer> renderer = Renderer::create(error, once);
    if (!renderer) {
        reportError("render: " + error);
        return kExitFailure;
    }
    const ImageTarget image(size->x, size->y);
    const ViewTransform view = ViewTransform::fit(effectiveView(doc), *size);
    SceneEdits firstDraw;  // "everything is new", so the renderer keeps no copy of the curves either
    firstDraw.all();
    renderer->draw(doc.curves, view, style, image.target(), &firstDraw);
    if (ui) drawHeadlessPanels(doc, style, image.target());  // the editor's panels over the picture
    const std::vector<std::uint8_t> rgba = readPixelsRgba(image.target());
    const WriteResult written = writePngAtomic(args.output, rgba, size->x, size->y);
    if (!written.ok) {
        reportError(written.error);
        return kExitBadInput;
    }
    return kExitOk;
}

}  // namespace splinelab
