// The file dialogs: Open, Save as, Export, the unsaved-changes question and the recovery offer, and the
// requests (from the menu, the keys, a dropped file) that open them or ask about unsaved changes first.
#include "editor/files/document_files.hpp"
#include "editor/tour/tour.hpp"
#include "editor/ui/file_dialogs.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace splinelab {

namespace {

constexpr const char* kFormatNames[] = {"csv", "json", "svg", "obj"};
constexpr ExportFormat kFormats[] = {ExportFormat::Csv, ExportFormat::Json, ExportFormat::Svg, ExportFormat::Obj};

int formatIndex(ExportFormat f) {
    for (int k = 0; k < 4; ++k)
        if (kFormats[k] == f) return k;
    return 0;
}

// The types a dialog's browser lists, and whether it names a new file.
void startBrowser(EditorUi& ui, EditorDialog d) {
    if (d == EditorDialog::Open) ui.files.browser.start(ui.files.pathField, false, {".json"});
    if (d == EditorDialog::SaveAs) ui.files.browser.start(ui.files.pathField, true, {".json"});
    if (d == EditorDialog::Export)
        ui.files.browser.start(ui.files.pathField, true, {std::string(".") + kFormatNames[formatIndex(ui.files.exportOptions.format)]});
}

// Open and Save as in the desktop's chooser, when there is one; false: use the built-in browser.
bool startDesktopChooser(EditorUi& ui, EditorDialog d) {
    if (ui.headless || (d != EditorDialog::Open && d != EditorDialog::SaveAs)) return false;
    ChooserRequest request;
    request.save = d == EditorDialog::SaveAs;
    request.title = request.save ? "Save the document as" : "Open a splinelab document";
    std::error_code ec;
    request.start = ui.files.pathField.empty() ? std::string() : std::filesystem::absolute(ui.files.pathField, ec).string();
    request.extensions = {".json"};
    const std::optional<std::vector<std::string>> argv = desktopChooserCommand(request);
    if (!argv) return false;
    auto chooser = std::make_shared<ChooserProcess>();
    std::string error;
    if (!chooser->start(*argv, error)) return false;
    ui.files.chooser = std::move(chooser);
    return true;
}

void openDialog(EditorUi& ui, EditorDialog d) {
    ui.files.dialog = d;
    ui.files.dialogJustOpened = true;
    startBrowser(ui, d);
    if (!startDesktopChooser(ui, d)) ui.files.chooser.reset();
}

// While the desktop's chooser is open: its answer once it gives one. nullopt: still open, cancelled (the dialog
// closes) or failed (the built-in browser takes over).
std::optional<std::string> desktopChooserAnswer(EditorUi& ui) {
    const std::optional<ChooserResult> r = ui.files.chooser->poll();
    if (!r) return std::nullopt;
    ui.files.chooser.reset();
    switch (r->outcome) {
        case ChooserResult::Outcome::Chosen: ui.files.dialog = EditorDialog::None; return r->path;
        case ChooserResult::Outcome::Cancelled: ui.files.dialog = EditorDialog::None; return std::nullopt;
        case ChooserResult::Outcome::Failed: ui.files.browser.message = r->error; return std::nullopt;
    }
    return std::nullopt;
}

// Where a dialog starts when the document gives it no file: the browser's last folder, else the working folder.
std::filesystem::path startFolder(const EditorUi& ui) {
    std::error_code ec;
    if (!ui.remembered.folder.empty() && std::filesystem::is_directory(ui.remembered.folder, ec)) return ui.remembered.folder;
    return std::filesystem::current_path(ec);
}

std::string withExtension(const EditorUi& ui, const std::string& path, const char* ext) {
    if (path.empty()) return (startFolder(ui) / (std::string("curves.") + ext)).string();
    return std::filesystem::path(path).replace_extension(ext).string();
}

void keepRemembered(EditorUi& ui) {
    if (!ui.rememberedPath.empty()) writeRemembered(ui.rememberedPath, ui.remembered);  // best effort: a memory, not work
}

// The browser's folder once a dialog chose a file there.
void rememberFolder(EditorUi& ui, const std::filesystem::path& file) {
    ui.remembered.folder = file.parent_path().string();
    keepRemembered(ui);
}

bool openAndRemember(EditorState& s, EditorUi& ui, const std::string& path) {
    if (!openDocument(s, path)) return false;
    rememberFile(ui, path);
    return true;
}

// Runs what waited for the unsaved-changes question.
void runPending(EditorState& s, EditorUi& ui) {
    const PendingAction p = ui.files.pending;
    ui.files.pending = PendingAction::None;
    switch (p) {
        case PendingAction::Quit: ui.files.quitNow = true; break;
        case PendingAction::Open:
            ui.files.pathField = !ui.remembered.folder.empty() || s.path.empty() ? startFolder(ui).string() : s.path;
            openDialog(ui, EditorDialog::Open);
            break;
        case PendingAction::OpenPath: openAndRemember(s, ui, ui.files.pendingPath); break;
        case PendingAction::New: newDocument(s); break;
        case PendingAction::None: break;
    }
}

}  // namespace

void rememberFile(EditorUi& ui, const std::string& path) {
    noteRecentFile(ui.remembered, path);
    keepRemembered(ui);
}

void requestQuit(EditorState& s, EditorUi& ui) {
    ui.files.pending = PendingAction::Quit;
    if (anyTourStopDirty(s)) openDialog(ui, EditorDialog::Unsaved);
    else runPending(s, ui);
}

void requestOpen(EditorState& s, EditorUi& ui, const std::string& path) {
    ui.files.pending = path.empty() ? PendingAction::Open : PendingAction::OpenPath;
    ui.files.pendingPath = path;
    if (anyTourStopDirty(s)) openDialog(ui, EditorDialog::Unsaved);
    else runPending(s, ui);
}

void requestSaveAs(EditorState& s, EditorUi& ui) {
    ui.files.pathField = s.path.empty() ? (startFolder(ui) / "curves.json").string() : s.path;
    openDialog(ui, EditorDialog::SaveAs);
}

void requestExport(EditorState& s, EditorUi& ui) {
    ui.files.pathField = withExtension(ui, s.path, kFormatNames[formatIndex(ui.files.exportOptions.format)]);
    openDialog(ui, EditorDialog::Export);
}

bool requestSave(EditorState& s, EditorUi& ui) {
    if (s.path.empty()) {
        requestSaveAs(s, ui);
        return false;
    }
    if (!saveDocument(s)) return false;
    rememberFile(ui, s.path);
    return true;
}

void requestNew(EditorState& s, EditorUi& ui) {
    ui.files.pending = PendingAction::New;
    if (anyTourStopDirty(s)) openDialog(ui, EditorDialog::Unsaved);
    else runPending(s, ui);
}

void openRecentMenu(EditorState& s, EditorUi& ui) {
    if (!ImGui::BeginMenu("Open Recent", !ui.remembered.recent.empty())) return;
    std::string chosen;
    for (const std::string& path : ui.remembered.recent) {
        std::error_code ec;
        const bool there = std::filesystem::is_regular_file(path, ec);  // a missing file is shown greyed
        if (ImGui::MenuItem(path.c_str(), nullptr, false, there)) chosen = path;
    }
    ImGui::EndMenu();
    if (!chosen.empty()) requestOpen(s, ui, chosen);
}

void fontSizeMenu(EditorUi& ui) {
    if (!ImGui::BeginMenu("Font size")) return;
    for (FontSize size : kAllFontSizes) {
        std::string label(fontSizeName(size));
        label[0] = static_cast<char>(label[0] - 'a' + 'A');
        if (ImGui::MenuItem(label.c_str(), nullptr, ui.remembered.fontSize == size) && ui.remembered.fontSize != size) {
            ui.remembered.fontSize = size;
            keepRemembered(ui);
        }
    }
    ImGui::EndMenu();
}

namespace {

// The Export dialog's format and sampling, laid out as the command line's options. Typing a value picks its
// placement, so that a value can be given from the keyboard alone (Tab from the name field). True when Enter was
// pressed in one of its fields: the dialog's action.
bool exportChoices(EditorUi& ui) {
    bool enter = false;
    auto enterIn = [&] {
        if (ImGui::IsItemDeactivated() && (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
                                           ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter))))
            enter = true;
    };
    ExportOptions& o = ui.files.exportOptions;
    ImGui::TextUnformatted("Format");
    int format = formatIndex(o.format);
    for (int k = 0; k < 4; ++k) {
        ImGui::SameLine();
        if (ImGui::RadioButton(kFormatNames[k], format == k) && format != k) {
            o.format = kFormats[k];
            std::filesystem::path name(ui.files.browser.name.empty() ? "curves" : ui.files.browser.name);
            ui.files.browser.name = name.replace_extension(kFormatNames[k]).string();
            ui.files.browser.extensions = {std::string(".") + kFormatNames[k]};
            ui.files.browser.refresh();
        }
    }
    const bool svg = o.format == ExportFormat::Svg;
    auto placement = [&](const char* label, ExportPlacement p, bool enabled = true) {
        ImGui::BeginDisabled(!enabled);
        if (ImGui::RadioButton(label, o.placement == p)) o.placement = p;
        ImGui::EndDisabled();
    };
    if (svg && (o.placement == ExportPlacement::Spacing || o.placement == ExportPlacement::ArcLengthSamples))
        o.placement = ExportPlacement::DefaultTolerance;  // svg keeps the exact path: no arc-length placement
    placement("tolerance from the view (the command line's default)", ExportPlacement::DefaultTolerance);
    const float field = ImGui::GetFontSize() * 8;
    placement("--tolerance T", ExportPlacement::Tolerance);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(field);
    if (ImGui::InputDouble("##tolerance", &o.tolerance, 0, 0, "%.6g")) o.placement = ExportPlacement::Tolerance;
    enterIn();
    placement("--samples N", ExportPlacement::Samples);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(field);
    if (ImGui::InputInt("##samples", &o.samples, 0, 0) && o.placement != ExportPlacement::ArcLengthSamples)
        o.placement = ExportPlacement::Samples;
    enterIn();
    ImGui::SameLine();
    placement("--arc-length", ExportPlacement::ArcLengthSamples, !svg);
    placement("--spacing D", ExportPlacement::Spacing, !svg);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(field);
    ImGui::BeginDisabled(svg);
    if (ImGui::InputDouble("##spacing", &o.spacing, 0, 0, "%.6g")) o.placement = ExportPlacement::Spacing;
    enterIn();
    ImGui::EndDisabled();
    if (svg) ImGui::TextDisabled("svg keeps the exact path: points by arc length are for csv, json and obj");
    return enter;
}

// The built-in browser inside a dialog: the folder, its subfolders and files, the name field (any path may be
// typed there: a folder is entered, a file chosen). Returns the file chosen this frame, if any.
std::optional<std::filesystem::path> browserBody(EditorUi& ui, bool exporting) {
    FileBrowser& b = ui.files.browser;
    std::optional<std::filesystem::path> chosen;
    if (ImGui::Button("Up")) b.up();
    ImGui::SameLine();
    if (ImGui::Button("Home")) b.home();
    ImGui::SameLine();
    ImGui::TextUnformatted(b.folder.string().c_str());
    const ImGuiStyle& style = ImGui::GetStyle();
    const float line = ImGui::GetFrameHeightWithSpacing();
    const float footer = line * (exporting ? 7.3f : 2.2f) + style.ItemSpacing.y;  // the name field, the choices, the buttons
    ImGui::BeginChild("##listing", ImVec2(0, std::max(line * 3, ImGui::GetContentRegionAvail().y - footer)), true);
    if (!b.listing.error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.84f, 0.19f, 0.15f, 1));
        ImGui::TextWrapped("%s", b.listing.error.c_str());
        ImGui::PopStyleColor();
    }
    std::string enter;
    for (const std::string& f : b.listing.folders)
        if (ImGui::Selectable((f + "/").c_str())) enter = f;
    for (const std::string& f : b.listing.files) {
        if (ImGui::Selectable(f.c_str(), b.name == f, ImGuiSelectableFlags_AllowDoubleClick)) {
            b.name = f;
            if (ImGui::IsMouseDoubleClicked(0)) chosen = b.fileIn(f);
        }
    }
    if (b.listing.folders.empty() && b.listing.files.empty() && b.listing.error.empty())
        ImGui::TextDisabled("no folders and no %s files here", b.extensions.empty() ? "" : b.extensions.front().c_str());
    ImGui::EndChild();
    if (!enter.empty()) b.enter(enter);
    if (ui.files.dialogJustOpened) ImGui::SetKeyboardFocusHere();
    ui.files.dialogJustOpened = false;
    ImGui::SetNextItemWidth(-1);
    if (ImGui::InputTextWithHint("##name", "a file name, or any path", &b.name, ImGuiInputTextFlags_EnterReturnsTrue)) {
        chosen = b.accept();
        if (!chosen) ImGui::SetKeyboardFocusHere(-1);  // a folder was entered: keep typing
    }
    return chosen;
}

// A dialog that chooses a path with the browser (Open, Save as, Export). Returns the accepted path, closing it.
std::optional<std::string> pathDialog(const char* title, EditorUi& ui, const char* action, bool exporting) {
    std::optional<std::string> accepted;
    if (ui.files.chooser) {
        accepted = desktopChooserAnswer(ui);
        if (accepted) rememberFolder(ui, *accepted);
        return accepted;
    }
    const ImGuiIO& io = ImGui::GetIO();
    const float em = ImGui::GetFontSize();
    ImGui::SetNextWindowSize(ImVec2(std::min(io.DisplaySize.x * 0.92f, em * 44), std::min(io.DisplaySize.y * 0.9f, em * (exporting ? 36.0f : 30.0f))),
                             ImGuiCond_Appearing);
    if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_NoSavedSettings)) return accepted;
    std::optional<std::filesystem::path> chosen = browserBody(ui, exporting);
    if (exporting) {
        if (exportChoices(ui)) chosen = ui.files.browser.accept();
    }
    if (ImGui::Button(action)) chosen = ui.files.browser.accept();
    ImGui::SameLine();
    const bool cancel = ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
    if (!ui.files.browser.message.empty()) {
        ImGui::SameLine();
        ImGui::TextUnformatted(ui.files.browser.message.c_str());
    }
    if (chosen) {
        accepted = chosen->string();
        ui.files.pathField = *accepted;
        rememberFolder(ui, *chosen);
    }
    if (cancel || accepted) {
        ui.files.dialog = EditorDialog::None;
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
    return accepted;
}

bool exportWithOptions(EditorState& s, EditorUi& ui, const std::string& path) {
    if (const std::string problem = exportOptionsProblem(ui.files.exportOptions); !problem.empty()) {
        setStatus(s, problem, true);
        return false;
    }
    // A name typed with a format's extension ("out.svg") picks that format, as choosing it would.
    const std::string ext = std::filesystem::path(path).extension().string();
    if (const std::optional<ExportFormat> f = exportFormatFromName(ext.empty() ? "" : ext.substr(1))) ui.files.exportOptions.format = *f;
    return exportTo(s, path, ui.files.exportOptions.format, exportSamplingOf(ui.files.exportOptions));
}

// The Unsaved dialog's last row, for the tour's stops and for a document alike: discard the edits and go on with
// the pending action, or Cancel (Escape too) and forget it.
void discardOrCancel(EditorState& s, EditorUi& ui, const char* discard) {
    if (ImGui::Button(discard)) {
        ImGui::CloseCurrentPopup();
        ui.files.dialog = EditorDialog::None;
        runPending(s, ui);
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
        ImGui::CloseCurrentPopup();
        ui.files.dialog = EditorDialog::None;
        ui.files.pending = PendingAction::None;
    }
}

}  // namespace

void drawFileDialogs(EditorState& s, EditorUi& ui) {
    const char* names[] = {"", "Save as", "Open", "Export", "Unsaved changes", "Recover unsaved changes"};
    const char* name = names[static_cast<int>(ui.files.dialog)];
    if (ui.files.dialog != EditorDialog::None && !ui.files.chooser && !ImGui::IsPopupOpen(name)) ImGui::OpenPopup(name);
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.45f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    switch (ui.files.dialog) {
        case EditorDialog::SaveAs:
            if (ui.files.saveStop >= 0) {  // one stop of the unsaved-changes list; then back to the list, or on
                const std::optional<std::string> path = pathDialog(name, ui, "Save", false);
                if (path && saveTourStopAs(s, ui.files.saveStop, *path)) {
                    rememberFile(ui, *path);
                    ui.files.saveStop = -1;
                    if (!editedTourStops(s).empty()) openDialog(ui, EditorDialog::Unsaved);
                    else runPending(s, ui);
                } else if (ui.files.dialog == EditorDialog::None) {
                    ui.files.saveStop = -1;
                    if (ui.files.pending != PendingAction::None) openDialog(ui, EditorDialog::Unsaved);
                }
                break;
            }
            if (const std::optional<std::string> path = pathDialog(name, ui, "Save", false); path && saveDocumentAs(s, *path)) {
                rememberFile(ui, *path);
                if (ui.files.pending != PendingAction::None) runPending(s, ui);
            }
            break;
        case EditorDialog::Open:
            if (const std::optional<std::string> path = pathDialog(name, ui, "Open", false)) openAndRemember(s, ui, *path);
            break;
        case EditorDialog::Export:
            if (const std::optional<std::string> path = pathDialog(name, ui, "Export", true)) exportWithOptions(s, ui, *path);
            break;
        case EditorDialog::Unsaved:
            if (ImGui::BeginPopupModal(name, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
                const std::vector<int> edited = editedTourStops(s);
                if (!edited.empty()) {  // the tour: every edited stop, each with its own Save
                    ImGui::TextUnformatted(edited.size() == 1 ? "This stop of the tour has unsaved edits:"
                                                              : "These stops of the tour have unsaved edits:");
                    for (int i : edited) {
                        const TourStop& t = s.tour[static_cast<size_t>(i)];
                        ImGui::PushID(i);
                        if (ImGui::Button("Save as...")) {
                            ui.files.saveStop = i;
                            const std::string file = std::filesystem::path(t.path.empty() ? t.sourceName : t.path).filename().string();
                            ui.files.pathField = t.path.empty() ? (std::filesystem::current_path() / file).string() : t.path;
                            ImGui::CloseCurrentPopup();
                            openDialog(ui, EditorDialog::SaveAs);
                        }
                        ImGui::SameLine();
                        ImGui::TextUnformatted(t.title.c_str());
                        ImGui::PopID();
                    }
                    if (ui.files.folderField.empty()) ui.files.folderField = (std::filesystem::current_path() / "splinelab-tour").string();
                    ImGui::SetNextItemWidth(22.5f * ImGui::GetFontSize());  // 360 px at 16 px, scale 1
                    ImGui::InputText("##folder", &ui.files.folderField);
                    ImGui::SameLine();
                    if (ImGui::Button("Save all into this folder") && saveEditedTourStopsInto(s, ui.files.folderField)) {
                        ImGui::CloseCurrentPopup();
                        ui.files.dialog = EditorDialog::None;
                        runPending(s, ui);
                    }
                    discardOrCancel(s, ui, "Discard all");
                    ImGui::EndPopup();
                    break;
                }
                ImGui::TextUnformatted((s.displayName + " has unsaved changes.").c_str());
                if (s.dirty()) {
                    if (ImGui::Button(s.path.empty() ? "Save as..." : "Save")) {
                        ImGui::CloseCurrentPopup();
                        ui.files.dialog = EditorDialog::None;
                        if (s.path.empty()) requestSaveAs(s, ui);  // the pending action runs after saving
                        else if (saveDocument(s)) runPending(s, ui);
                    }
                    ImGui::SameLine();
                }
                discardOrCancel(s, ui, "Discard changes");
                ImGui::EndPopup();
            }
            break;
        case EditorDialog::Recover:
            // No Cancel: editing on would overwrite the copy, so the user decides now. Enter recovers.
            if (ImGui::BeginPopupModal(name, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
                ImGui::TextUnformatted(recoveryQuestion(ui.files.recovery).c_str());
                ImGui::TextUnformatted("The file itself is unchanged until you save.");
                const bool enter = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
                                   ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter));
                const bool recover = ImGui::Button("Recover") || enter;
                ImGui::SameLine();
                const bool discard = !recover && ImGui::Button("Discard");
                if (recover || discard) {
                    if (recover) applyRecoveries(s, ui.files.recovery);
                    if (discard) {
                        removeRecoveries(ui.files.recovery);
                        setStatus(s, ui.files.recovery.size() == 1 ? "discarded the recovery copy" : "discarded the recovery copies");
                    }
                    ui.files.recovery.clear();
                    ImGui::CloseCurrentPopup();
                    ui.files.dialog = EditorDialog::None;
                }
                ImGui::EndPopup();
            }
            break;
        case EditorDialog::None: break;
    }
}

}  // namespace splinelab
