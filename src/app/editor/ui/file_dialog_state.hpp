// What the file dialogs keep between frames: which dialog is open, what waits for the unsaved-changes answer, the
// fields, the built-in browser, the desktop chooser, the Export options, the recovery offer.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "editor/files/desktop_chooser.hpp"
#include "editor/files/file_browser.hpp"
#include "editor/files/recovery.hpp"
#include "editor/files/export_options.hpp"

namespace splinelab {

enum class EditorDialog { None, SaveAs, Open, Export, Unsaved, Recover };
enum class PendingAction { None, Quit, Open, OpenPath, New };  // what waits for the unsaved-changes answer

struct FileDialogs {
    EditorDialog dialog = EditorDialog::None;
    PendingAction pending = PendingAction::None;
    std::string pendingPath;      // for PendingAction::OpenPath (a dropped file)
    bool quitNow = false;         // set when the window may close
    std::string pathField;        // where the file dialog starts: a file's path or a folder
    FileBrowser browser;          // the Open, Save as and Export dialogs' folder, listing and name field
    // Open and Save as through the desktop's own chooser when there is one (desktop_chooser.hpp): while it runs, the
    // dialog is this process, not a popup. Export keeps the built-in dialog: it also chooses format and sampling.
    std::shared_ptr<ChooserProcess> chooser;
    ExportOptions exportOptions;  // the Export dialog's format and sampling, as the command line's options
    bool dialogJustOpened = false;
    std::vector<RecoveryOffer> recovery;  // EditorDialog::Recover: the copies a crash left, offered back
    int saveStop = -1;            // the Save as dialog saves this tour stop (from the unsaved-changes list)
    std::string folderField;      // the unsaved-changes list's "save all into" folder
};

}  // namespace splinelab
