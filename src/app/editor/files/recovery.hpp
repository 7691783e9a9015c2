// Recovery copies of unsaved edits: kept beside nothing the user owns (in the XDG state folder), written
// atomically while the user edits, removed on save and on a clean quit, and offered back after a crash.
//
// [SECTION] The store (one file per document: a header line, then the document as it is saved)
// [SECTION] Keeping a copy while the user edits
// [SECTION] Offering it back
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "editor/model/editor_state.hpp"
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

// What a copy belongs to: the document's file (made absolute), or "tour:<source name>" for a stop of the
// bundled tour that has no file of its own yet (each stop its own copy), or "" for an untitled document.
inline constexpr std::string_view kTourKeyPrefix = "tour:";
std::string recoveryKey(const std::string& path, const TourStop* stop);
bool isTourKey(const std::string& key);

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

// Who keeps a copy: the editor holding an exclusive flock on "<copy>.lock" beside it. The kernel releases the lock
// when the holder's descriptor closes, so a killed editor lets go at once, even while it is still a zombie (a pid
// test takes a zombie for a live editor). Released (and the lock file removed) when the RecoveryLock goes.
class RecoveryLock {
public:
    // The lock for copy, or nullptr when a running editor holds it, or when the lock file cannot be made (then
    // error, if given, says why; it stays empty when another editor holds the lock).
    static std::shared_ptr<RecoveryLock> acquire(const std::filesystem::path& copy, std::string* error = nullptr);
    ~RecoveryLock();
    RecoveryLock(const RecoveryLock&) = delete;
    RecoveryLock& operator=(const RecoveryLock&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    RecoveryLock(std::filesystem::path path, int fd) : path_(std::move(path)), fd_(fd) {}
    std::filesystem::path path_;
    int fd_ = -1;
};
std::filesystem::path recoveryLockFile(const std::filesystem::path& copy);  // "<copy>.lock"

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Keeping a copy while the user edits
// ---------------------------------------------------------------------------------------------------------

inline constexpr double kRecoveryThrottleSeconds = 1.0;

// Called every frame (the editor's loop wakes at least twice a second, so a throttled write also happens
// when the user stops editing). Writes a copy when the document has changes that no copy holds yet and
// the last write is at least throttle seconds ago; removes the copy when the document is clean (saved, or
// undone to the saved state) or when the document's file changed (Save as, Open). With the tour open,
// every edited stop keeps its own copy (a stop not shown is written at once if its copy is behind), and a
// stop's copy goes when the stop is saved, undone to its saved state, or the tour is left.
struct RecoveryOffer;

class RecoveryKeeper {
public:
    explicit RecoveryKeeper(std::filesystem::path folder, double throttleSeconds = kRecoveryThrottleSeconds)
        : folder_(std::move(folder)), throttle_(throttleSeconds) {}

    void update(EditorState& s, double nowSeconds);  // a failed write sets the status once (error), is retried
    void discard();                                  // a clean quit, or the user discarded the changes
    // Every copy that is behind written now, throttle or not: the program is about to end (platform/last_resort.hpp).
    void flush(EditorState& s);
    // The accepted offers' copies become this editor's to write over (and their locks its own). A copy that is
    // neither this editor's nor adopted is never written over: it was not offered and refused.
    void adopt(const std::vector<RecoveryOffer>& offers);
    const std::filesystem::path& folder() const { return folder_; }
    std::optional<std::filesystem::path> currentFile() const;  // the shown document's copy on disk, if any
    std::vector<std::filesystem::path> files() const;          // every copy this editor keeps, sorted

private:
    struct Written {
        std::string key;
        std::uint64_t id = 0;
    };
    bool write(EditorState& s, const std::string& key, const Document& doc, std::uint64_t id);
    std::filesystem::path folder_;
    double throttle_;
    std::map<std::filesystem::path, Written> written_;  // file -> what it holds
    std::map<std::filesystem::path, std::shared_ptr<RecoveryLock>> locks_;  // the copies this editor keeps
    std::optional<std::filesystem::path> current_;      // the shown document's file
    double lastWrite_ = -1e300;
    bool reportedFailure_ = false;
};

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Offering it back
// ---------------------------------------------------------------------------------------------------------

struct RecoveryOffer {
    std::filesystem::path file;
    RecoveryCopy copy;
    int tourStop = -1;  // the stop of the open tour the copy belongs to; -1: the open document
    // Held from the moment the copy is found: no other editor offers it or writes over it meanwhile. The
    // keeper adopts it when the offer is accepted; a refused offer's copy is removed and the lock goes with it.
    std::shared_ptr<RecoveryLock> lock;
};
struct RecoveryLookup {
    std::optional<RecoveryOffer> offer;
    std::string warning;  // a damaged copy: "ignored the damaged recovery copy <file>: <reason>"
};
// Everything to offer when the editor starts: with the tour open, the copy of each stop that has one (in
// tour order), else the untitled copy; otherwise the open document's copy. Warnings joined by "; ".
struct RecoveryOffers {
    std::vector<RecoveryOffer> offers;
    std::string warning;
};

// The copy for documentPath (empty: untitled), if there is one to offer: not when it is damaged (then a
// warning), written for another path (a hash collision), kept by an editor that is still running (it holds the
// copy's RecoveryLock), or equal to what is open (nothing to recover; such a copy is removed).
RecoveryLookup findRecovery(const std::filesystem::path& folder, const std::string& documentPath, const Document& open);

RecoveryOffers findRecoveries(const std::filesystem::path& folder, const EditorState& s, const std::string& documentPath);

// "Recover unsaved changes to doc.json from 2024-05-01 14:03:12?"; for several tour stops
// "Recover unsaved changes to stops 1, 5 and 7 of the tour (the latest from ...)?"
std::string recoveryQuestion(const RecoveryOffer& offer);
std::string recoveryQuestion(const std::vector<RecoveryOffer>& offers);

// The copy's curves and view become the open document as one undo step ("recover unsaved changes"), so the
// document is dirty (the file on disk is not touched until the user saves) and undo shows the file again.
// An untitled copy leaves the tour.
void applyRecovery(EditorState& s, const RecoveryCopy& copy);
// Each offer into its own stop (or the open document); the stop shown before stays shown.
void applyRecoveries(EditorState& s, const std::vector<RecoveryOffer>& offers);
void removeRecoveries(const std::vector<RecoveryOffer>& offers);

}  // namespace splinelab
