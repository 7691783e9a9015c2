// `splinelab render DOC -o OUT.png`: draws a document headless (an offscreen context) through the same Renderer
// as the editor, and writes a reproducible PNG atomically. Every argument is checked before anything is drawn.
#include <CLI/CLI.hpp>

#include <string>

#include "commands/commands.hpp"
#include "commands/options.hpp"
#include "editor/window/headless_ui.hpp"
#include "io/document.hpp"
#include "io/message_text.hpp"
#include "io/png.hpp"
#include "platform/offscreen_context.hpp"
#include "render/renderer.hpp"

namespace splinelab {

namespace {

constexpr int kMaxImageSide = 16384;
// The scene's layers as layerFields() lists them, and the editor's panels.
std::string layerList() {
    std::string out;
    for (const LayerField& f : layerFields()) (out += f.name) += ", ";
    return out + "ui";
}

// --show: a comma list of layer names, each of the scene's layers or "ui"; the layers not named are off.
Parsed<ShownLayers> parseLayerList(const std::string& text) {
    ShownLayers shown;
    for (const LayerField& f : layerFields()) shown.layers.*f.member = false;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        const std::string name = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (comma == std::string::npos && name.empty()) return {std::nullopt, "empty layer name in '" + text + "'"};
        if (name == "ui")
            shown.ui = true;
        else if (!setLayerByName(shown.layers, name, true))
            return {std::nullopt, "unknown layer '" + name + "' (expected a comma list of " + layerList() + ")"};
        if (comma == std::string::npos) return {shown, {}};
        start = comma + 1;
    }
}

}  // namespace

void addRenderOptions(CLI::App& cmd, RenderArgs& args) {
    cmd.add_option("DOC", args.doc, "The document to draw")->required();
    cmd.add_option("-o,--output", args.output, "The PNG to write (atomically: all of it or nothing)")->required();
    addSizeOption(cmd, "--size", args.size, kMaxImageSide, "Image size WxH in pixels");
    cmd.add_option_function<double>(
           "--mu", [&args](double mu) { args.mu = mu; },
           "Parameter in [0, 1] of de Casteljau's (bspline: de Boor's) construction (shows it by default)")
        ->type_name("M")
        ->check(numberIn("mu", 0, 1));
    addParsedOption<ShownLayers>(cmd, "--show", args.show, parseLayerList,
                                 "Comma list of layers among " + layerList() +
                                     " (default: curve,points,polygon,tangents,grid, plus construction when --mu is given)",
                                 "LAYERS");
    cmd.add_option_function<double>(
           "--comb-scale", [&args](double s) { args.combScale = s; },
           "The comb layer's scale: a tooth is S x |curvature| world units long (default: a tooth at the 90th percentile "
           "of |curvature| is a tenth of the view's shorter side)")
        ->type_name("S")
        ->check(positiveNumber("comb scale", "S > 0"));
    cmd.add_option("--select", args.select,
                   "Select point POINT (an index from 0) of curve CURVE (its name or index), as a click in the editor "
                   "does: ringed, and the influence layer's subject")
        ->type_name("CURVE:POINT")
        ->check(CLI::Validator([](std::string& text) { return pointPickFormError(text); }, ""));
    addChoiceOption<Theme>(
        cmd, "--theme", args.theme, {{"light", Theme::Light}, {"dark", Theme::Dark}},
        [](const std::string& text) { return "expected light or dark, got '" + text + "'"; }, "light (default) or dark",
        "THEME");
}

// Every option was checked while parsing; what is left to fail is the document, the drawing and the output.
int runRender(const RenderArgs& args) {
    SceneStyle style;
    SceneFocus focus;
    style.theme = args.theme;
    if (args.mu) {
        focus.mu = *args.mu;
        style.layers.construction = true;
    }
    if (args.show) style.layers = args.show->layers;
    const bool ui = args.show && args.show->ui;
    if (args.output.empty()) {
        reportError("-o: the output file name is empty");
        return kExitBadInput;
    }
    const std::optional<Document> loaded = loadOrReport(args.doc);
    if (!loaded) return kExitBadInput;
    const Document& doc = *loaded;
    style.combScale = args.combScale ? *args.combScale : defaultCombScale(doc.curves, effectiveView(doc));
    if (args.select) {
        const PointPick pick = pickPoint(doc, *args.select);
        if (!pick.error.empty()) {
            reportError(args.doc + ": --select " + printableInMessage(*args.select) + ": " + pick.error);
            return kExitBadInput;
        }
        focus.selection.curve = static_cast<int>(pick.curve);
        focus.selection.points = {PointRef{static_cast<int>(pick.curve), static_cast<int>(pick.point), false}};
    }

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
    const ImageTarget image(args.size.x, args.size.y);
    const ViewTransform view = ViewTransform::fit(effectiveView(doc), args.size);
    SceneEdits firstDraw;  // "everything is new", so the renderer keeps no copy of the curves either
    firstDraw.all();
    if (ui) drawHeadlessEditor(*renderer, doc, style, focus, image.target(), &firstDraw);  // the editor's window, headless
    else renderer->draw(doc.curves, view, style, focus, image.target(), &firstDraw);
    const std::vector<std::uint8_t> rgba = readPixelsRgba(image.target());
    const WriteResult written = writePngAtomic(args.output, rgba, args.size.x, args.size.y);
    if (!written.ok) {
        reportError(written.error);
        return kExitBadInput;
    }
    return kExitOk;
}

}  // namespace splinelab
