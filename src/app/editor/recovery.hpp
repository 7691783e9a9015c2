// Recovery copies of unsaved edits: kept beside nothing the user owns (in the XDG state folder), written
// atomically while the user edits, removed on save and on a clean quit, and offered back after a crash.
//
// [SECTION] The store (one file per document: a header line, then the document as it is saved)
// [SECTION] Keeping a copy while the user edits
// [SECTION] Offering it back
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "editor/editor_state.hpp"
#include "io/atomic_file.hpp"
#include "io/document.hpp"

namespace splinelab {

// ---------------------------------------------------------------------------------------------------------
// [SECTION] The store
// ---------------------------------------------------------------------------------------------------------

inline constexpr int kRecoveryVersion = 1;

struct RecoveryCopy {
    std::string documentPath;   // the file the edits belong to (absolute); empty: an untitled document
    std::int64_t savedAt = 0;   // when the copy was written, seconds since the epoch
    std::int64_t pid = 0;       // the editor that wrote it
    Document document;
    bool operator==(const RecoveryCopy&) const = default;
};

// $XDG_STATE_HOME/splinelab/recovery, else $HOME/.local/state/splinelab/recovery (relative XDG values are
// ignored, as the XDG spec says); empty when neither is usable: then no copies are kept.
std::filesystem::path recoveryFolder();
// "<16 hex digits of FNV-1a over the absolute, normalised path>.json", or "untitled.json" for no path.
std::string recoveryFileName(const std::string& documentPath);
std::string absoluteDocumentPath(const std::string& path);  // what recoveryFileName hashes; empty stays empty

// Line 1: {"splinelab-recovery": 1, "document": "<path>", "saved": <seconds>, "pid": <pid>}; then the
// document exactly as saveDocumentAtomic writes it (so a copy is checked by the document loader).
std::string serializeRecovery(const RecoveryCopy& copy);
struct RecoveryReadResult {
    std::optional<RecoveryCopy> copy;
    std::string error;  // "<file>: line 1: ..." or the loader's placed message; empty when copy is set
};
RecoveryReadResult parseRecovery(std::string_view text, const std::string& sourceName);
RecoveryReadResult readRecovery(const std::filesystem::path& file);

// Writes folder/recoveryFileName(copy.documentPath) atomically, creating the folder (mode 0700: the copy
// holds the user's work). Only ever writes inside folder.
WriteResult writeRecovery(const std::filesystem::path& folder, const RecoveryCopy& copy);
void removeRecovery(const std::filesystem::path& file);  // a missing file is fine

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Keeping a copy while the user edits
// ---------------------------------------------------------------------------------------------------------

inline constexpr double kRecoveryThrottleSeconds = 1.0;

// Called every frame (the editor's loop wakes at least twice a second, so a throttled write also happens
// when the user stops editing). Writes a copy when the document has changes that no copy holds yet and
// the last write is at least throttle seconds ago; removes the copy when the document is clean (saved, or
// undone to the saved state) or when the document's file changed (Save as, Open).
class RecoveryKeeper {
public:
    explicit RecoveryKeeper(std::filesystem::path folder, double throttleSeconds = kRecoveryThrottleSeconds)
        : folder_(std::move(folder)), throttle_(throttleSeconds) {}

    void update(EditorState& s, double nowSeconds);  // a failed write sets the status once (error), is retried
    void discard();                                  // a clean quit, or the user discarded the changes
    const std::filesystem::path& folder() const { return folder_; }
    std::optional<std::filesystem::path> currentFile() const { return written_; }  // the copy on disk, if any

private:
    std::filesystem::path folder_;
    double throttle_;
    std::optional<std::filesystem::path> written_;
    std::uint64_t writtenId_ = 0;
    int writtenTourIndex_ = -1;
    double lastWrite_ = -1e300;
    bool reportedFailure_ = false;
};

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Offering it back
// ---------------------------------------------------------------------------------------------------------

struct RecoveryOffer {
    std::filesystem::path file;
    RecoveryCopy copy;
};
struct RecoveryLookup {
    std::optional<RecoveryOffer> offer;
    std::string warning;  // a damaged copy: "ignored the damaged recovery copy <file>: <reason>"
};

// The copy for documentPath (empty: untitled), if there is one to offer: not when it is damaged (then a
// warning), written for another path (a hash collision), written by an editor that is still running, or
// equal to what is open (nothing to recover; such a copy is removed).
RecoveryLookup findRecovery(const std::filesystem::path& folder, const std::string& documentPath, const Document& open);

// "Recover unsaved changes to doc.json from 2024-05-01 14:03:12?"
std::string recoveryQuestion(const RecoveryOffer& offer);

// The copy's curves and view become the open document as one undo step ("recover unsaved changes"), so the
// document is dirty (the file on disk is not touched until the user saves) and undo shows the file again.
// An untitled copy leaves the tour.
void applyRecovery(EditorState& s, const RecoveryCopy& copy);

}  // namespace splinelab
