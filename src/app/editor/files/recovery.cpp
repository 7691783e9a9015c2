// Recovery copies: where they live, their one-line header, the throttled keeper, and giving a copy back.
#include "editor/files/recovery.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <limits>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "editor/files/state_folder.hpp"
#include "io/bounded_json.hpp"
#include "editor/model/view.hpp"
#include "editor/tools/gestures.hpp"
#include "editor/files/document_files.hpp"
#include "editor/tour/tour.hpp"

namespace splinelab {

// ---------------------------------------------------------------------------------------------------------
// [SECTION] The store
// ---------------------------------------------------------------------------------------------------------

std::filesystem::path recoveryFolder() {
    const std::filesystem::path state = stateFolder();
    return state.empty() ? state : state / "recovery";
}

bool isTourKey(const std::string& key) { return key.rfind(kTourKeyPrefix, 0) == 0; }

std::string recoveryKey(const std::string& path, const TourStop* stop) {
    if (!path.empty()) return absoluteDocumentPath(path);
    if (stop) return std::string(kTourKeyPrefix) + stop->sourceName;
    return {};
}

std::string absoluteDocumentPath(const std::string& path) {
    if (path.empty() || isTourKey(path)) return path;
    std::error_code ec;
    std::filesystem::path p = std::filesystem::absolute(path, ec);
    if (ec) p = path;
    return p.lexically_normal().string();
}

std::string recoveryFileName(const std::string& documentPath) {
    if (documentPath.empty()) return "untitled.json";
    std::uint64_t h = 14695981039346656037ull;  // FNV-1a, 64 bits
    for (const unsigned char ch : absoluteDocumentPath(documentPath)) {
        h ^= ch;
        h *= 1099511628211ull;
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return std::string(hex) + ".json";
}

std::string serializeRecovery(const RecoveryCopy& copy) {
    nlohmann::ordered_json header;  // in this order: the format's name first
    header["splinelab-recovery"] = kRecoveryVersion;
    header["document"] = copy.documentPath;
    header["saved"] = copy.savedAt;
    header["pid"] = copy.pid;
    // dump() escapes control characters, so the header stays on its one line; invalid UTF-8 in a path is
    // replaced rather than thrown on.
    return header.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n" + serializeDocument(copy.document);
}

RecoveryReadResult parseRecovery(std::string_view text, const std::string& sourceName) {
    RecoveryReadResult r;
    auto fail = [&](const std::string& message) {
        r.error = sourceName + ": " + message;
        return r;
    };
    const std::size_t newline = text.find('\n');
    if (newline == std::string_view::npos) return fail("line 1: not a splinelab recovery copy (no header line)");
    const BoundedJsonResult header = parseBoundedJson(text.substr(0, newline), 4);
    if (!header.value) return fail("header: " + header.error);
    const nlohmann::json& h = *header.value;
    if (!h.is_object() || !h.contains("splinelab-recovery")) return fail("line 1: not a splinelab recovery copy");
    const nlohmann::json& version = h["splinelab-recovery"];
    if (!version.is_number_integer() || version.get<std::int64_t>() != kRecoveryVersion)
        return fail("line 1: splinelab-recovery: expected version " + std::to_string(kRecoveryVersion));
    if (!h.contains("document") || !h["document"].is_string()) return fail("line 1: document: expected the document's path (a string)");
    if (!h.contains("saved") || !h["saved"].is_number_integer()) return fail("line 1: saved: expected seconds since the epoch");
    if (!h.contains("pid") || !h["pid"].is_number_integer()) return fail("line 1: pid: expected a process id");
    RecoveryCopy copy;
    copy.documentPath = h["document"].get<std::string>();
    copy.savedAt = h["saved"].get<std::int64_t>();
    copy.pid = h["pid"].get<std::int64_t>();
    // The document part has its own lines; the loader's "line N" counts from the line after the header.
    LoadResult doc = parseDocument(text.substr(newline + 1), sourceName + " (after the header)");
    if (!doc.document) {
        r.error = doc.error;
        return r;
    }
    copy.document = std::move(*doc.document);
    r.copy = std::move(copy);
    return r;
}

RecoveryReadResult readRecovery(const std::filesystem::path& file) {
    // The document loader's checks (size, folder, read errors) apply to the whole file.
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec)) return {std::nullopt, file.string() + ": it is a folder, not a recovery copy"};
    const auto size = std::filesystem::file_size(file, ec);
    if (ec) return {std::nullopt, file.string() + ": cannot read: " + ec.message()};
    if (size > (256u << 20)) return {std::nullopt, file.string() + ": larger than the 256 MiB a document may be"};
    std::ifstream in(file, std::ios::binary);
    if (!in) return {std::nullopt, file.string() + ": cannot read"};
    std::stringstream buf;
    buf << in.rdbuf();
    return parseRecovery(buf.str(), file.string());
}

WriteResult writeRecovery(const std::filesystem::path& folder, const RecoveryCopy& copy) {
    if (folder.empty()) return {false, "cannot keep a recovery copy: neither XDG_STATE_HOME nor HOME is set"};
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) return {false, "cannot create the recovery folder " + folder.string() + ": " + ec.message()};
    ::chmod(folder.c_str(), 0700);
    return writeFileAtomic((folder / recoveryFileName(copy.documentPath)).string(), serializeRecovery(copy));
}

void removeRecovery(const std::filesystem::path& file) {
    std::error_code ec;
    std::filesystem::remove(file, ec);
}

std::filesystem::path recoveryLockFile(const std::filesystem::path& copy) {
    std::filesystem::path p = copy;
    p += ".lock";
    return p;
}

std::shared_ptr<RecoveryLock> RecoveryLock::acquire(const std::filesystem::path& copy, std::string* error) {
    const std::filesystem::path path = recoveryLockFile(copy);
    // A holder removes the lock file before it lets go, so a lock won on a file that is no longer at the path
    // is a lock on nothing: try the path again.
    for (int attempt = 0; attempt < 8; ++attempt) {
        const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);
        if (fd < 0) {
            if (error) *error = "cannot create " + path.string() + ": " + std::strerror(errno);
            return nullptr;
        }
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
            ::close(fd);
            return nullptr;  // a running editor keeps this copy
        }
        struct stat held{}, named{};
        if (::fstat(fd, &held) == 0 && ::stat(path.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
            held.st_ino == named.st_ino)
            return std::shared_ptr<RecoveryLock>(new RecoveryLock(path, fd));
        ::close(fd);
    }
    return nullptr;
}

RecoveryLock::~RecoveryLock() {
    ::unlink(path_.c_str());  // while still held: whoever opens the path next makes a new lock file
    ::close(fd_);
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Keeping a copy while the user edits
// ---------------------------------------------------------------------------------------------------------

bool RecoveryKeeper::write(EditorState& s, const std::string& key, const Document& doc, std::uint64_t id) {
    const std::filesystem::path file = folder_ / recoveryFileName(key);
    if (!locks_.count(file)) {
        auto fail = [&](const std::string& why) {
            if (!reportedFailure_) setStatus(s, why, true);
            reportedFailure_ = true;
            return false;
        };
        std::error_code ec;
        std::filesystem::create_directories(folder_, ec);
        if (ec) return fail("cannot keep a recovery copy of the unsaved changes: cannot create the recovery folder " +
                            folder_.string() + ": " + ec.message());
        ::chmod(folder_.c_str(), 0700);
        std::string why;
        std::shared_ptr<RecoveryLock> lock = RecoveryLock::acquire(file, &why);
        if (!lock && !why.empty()) return fail("cannot keep a recovery copy of the unsaved changes: " + why);
        if (!lock) return fail("another splinelab that is running keeps the recovery copy of this document: this editor keeps none");
        if (std::filesystem::exists(std::filesystem::symlink_status(file, ec)) && !written_.count(file))
            return fail("kept the recovery copy an earlier session left (" + file.string() +
                        "): open the document again to be offered it; until then these changes have no copy");
        locks_[file] = std::move(lock);
    }
    RecoveryCopy copy;
    copy.documentPath = key;
    copy.savedAt = static_cast<std::int64_t>(std::time(nullptr));
    copy.pid = static_cast<std::int64_t>(::getpid());
    copy.document = doc;
    const WriteResult w = writeRecovery(folder_, copy);
    if (!w.ok) {
        if (!reportedFailure_) setStatus(s, "cannot keep a recovery copy of the unsaved changes: " + w.error, true);
        reportedFailure_ = true;
        return false;
    }
    reportedFailure_ = false;
    written_[file] = Written{key, id};
    return true;
}

void RecoveryKeeper::flush(EditorState& s) { update(s, std::numeric_limits<double>::infinity()); }

void RecoveryKeeper::adopt(const std::vector<RecoveryOffer>& offers) {
    for (const RecoveryOffer& o : offers) {
        if (!o.lock) continue;
        locks_[o.file] = o.lock;
        written_.emplace(o.file, Written{o.copy.documentPath, 0});  // id 0: behind any edit, so the next one writes
    }
}

void RecoveryKeeper::update(EditorState& s, double nowSeconds) {
    if (folder_.empty()) return;
    const bool inTour = s.tourIndex >= 0 && s.tourIndex < static_cast<int>(s.tour.size());
    const std::string key = recoveryKey(s.path, inTour ? &s.tour[static_cast<size_t>(s.tourIndex)] : nullptr);
    const std::filesystem::path file = folder_ / recoveryFileName(key);
    current_ = file;

    // Every copy this editor should hold now: the shown document's, and each edited stop's not shown.
    std::map<std::filesystem::path, std::uint64_t> wanted;
    if (s.dirty()) wanted[file] = s.history.currentId();
    for (size_t i = 0; i < s.tour.size(); ++i) {
        const TourStop& t = s.tour[i];
        if (static_cast<int>(i) == s.tourIndex || t.history.currentId() == t.savedId) continue;
        const std::string stopKey = recoveryKey(t.path, &t);
        const std::filesystem::path stopFile = folder_ / recoveryFileName(stopKey);
        wanted[stopFile] = t.history.currentId();
        const auto w = written_.find(stopFile);
        if (w == written_.end() || w->second.id != t.history.currentId() || w->second.key != stopKey)
            write(s, stopKey, t.document, t.history.currentId());  // its last edits, before it was stashed
    }
    for (auto it = written_.begin(); it != written_.end();) {  // saved, undone, or no longer open
        if (wanted.count(it->first)) {
            ++it;
            continue;
        }
        removeRecovery(it->first);
        locks_.erase(it->first);
        it = written_.erase(it);
    }
    if (!s.dirty()) return;
    const auto w = written_.find(file);
    if (w != written_.end() && w->second.id == s.history.currentId() && w->second.key == key) return;  // up to date
    if (nowSeconds - lastWrite_ < throttle_) return;
    lastWrite_ = nowSeconds;
    write(s, key, s.doc, s.history.currentId());
}

std::optional<std::filesystem::path> RecoveryKeeper::currentFile() const {
    if (current_ && written_.count(*current_)) return current_;
    return std::nullopt;
}

std::vector<std::filesystem::path> RecoveryKeeper::files() const {
    std::vector<std::filesystem::path> out;
    for (const auto& [file, what] : written_) out.push_back(file);
    return out;
}

void RecoveryKeeper::discard() {
    for (const auto& [file, what] : written_) removeRecovery(file);
    written_.clear();
    locks_.clear();
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Offering it back
// ---------------------------------------------------------------------------------------------------------

namespace {

// The process that wrote a copy no longer runs, or is being torn down: /proc/PID/stat is gone, its state is Z or X,
// or its flags have PF_EXITING (0x4).
bool writerIsEnding(std::int64_t pid) {
    if (pid <= 0) return true;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    if (!std::getline(stat, line)) return true;
    const std::size_t close = line.rfind(')');
    if (close == std::string::npos) return true;
    std::istringstream fields(line.substr(close + 1));
    std::string state;
    long long ppid = 0, pgrp = 0, session = 0, tty = 0, tpgid = 0;
    unsigned long long flags = 0;
    fields >> state >> ppid >> pgrp >> session >> tty >> tpgid >> flags;
    return state == "Z" || state == "X" || (flags & 0x4) != 0;
}

}  // namespace

RecoveryLookup findRecovery(const std::filesystem::path& folder, const std::string& documentPath, const Document& open) {
    RecoveryLookup r;
    if (folder.empty()) return r;
    const std::filesystem::path file = folder / recoveryFileName(documentPath);
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::symlink_status(file, ec)) || ec) return r;
    RecoveryReadResult read = readRecovery(file);
    if (!read.copy) {
        r.warning = "ignored the damaged recovery copy " + read.error;
        return r;
    }
    if (read.copy->documentPath != absoluteDocumentPath(documentPath)) return r;
    std::shared_ptr<RecoveryLock> lock = RecoveryLock::acquire(file);
    // A killed editor holds its lock until the kernel has torn it down (64-224 ms seen under load): while the copy's
    // writer is gone, a zombie or exiting, its lock is about to go, so wait for it (up to 2 s) rather than take the
    // copy for a running editor's.
    for (int i = 0; !lock && i < 100 && writerIsEnding(read.copy->pid); ++i) {
        ::usleep(20000);
        lock = RecoveryLock::acquire(file);
    }
    if (!lock) return r;  // kept by an editor that is running: not a crash's leftover
    if (read.copy->document == open) {
        removeRecovery(file);
        return r;
    }
    r.offer = RecoveryOffer{file, std::move(*read.copy), -1, std::move(lock)};
    return r;
}

RecoveryOffers findRecoveries(const std::filesystem::path& folder, const EditorState& s, const std::string& documentPath) {
    RecoveryOffers r;
    auto add = [&](const std::string& key, const Document& open, int stop) {
        RecoveryLookup one = findRecovery(folder, key, open);
        if (!one.warning.empty()) r.warning += (r.warning.empty() ? "" : "; ") + one.warning;
        if (one.offer) {
            one.offer->tourStop = stop;
            r.offers.push_back(std::move(*one.offer));
        }
    };
    if (s.tour.empty()) {
        add(documentPath, s.doc, -1);
        return r;
    }
    for (size_t i = 0; i < s.tour.size(); ++i) {
        const TourStop& t = s.tour[i];
        const bool shown = static_cast<int>(i) == s.tourIndex;
        add(recoveryKey(shown ? s.path : t.path, &t), shown ? s.doc : t.document, static_cast<int>(i));
    }
    if (r.offers.empty()) add("", s.doc, -1);  // a crash in an untitled document (File > New) while touring
    return r;
}

namespace {

std::string localTime(std::int64_t seconds) {
    char when[64] = "an unknown time";
    const std::time_t t = static_cast<std::time_t>(seconds);
    std::tm local{};
    if (localtime_r(&t, &local)) std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S", &local);
    return when;
}

std::string stopList(const std::vector<RecoveryOffer>& offers) {
    std::string out;
    for (size_t i = 0; i < offers.size(); ++i) {
        if (i > 0) out += i + 1 == offers.size() ? " and " : ", ";
        out += std::to_string(offers[i].tourStop + 1);
    }
    return out;
}

}  // namespace

std::string recoveryQuestion(const RecoveryOffer& offer) {
    const std::string& key = offer.copy.documentPath;
    std::string name;
    if (key.empty())
        name = "an untitled document";
    else if (isTourKey(key))
        name = (offer.tourStop >= 0 ? "stop " + std::to_string(offer.tourStop + 1) + " of the tour (" : "the tour's (") +
               key.substr(kTourKeyPrefix.size()) + ")";
    else
        name = std::filesystem::path(key).filename().string();
    return "Recover unsaved changes to " + name + " from " + localTime(offer.copy.savedAt) + "?";
}

std::string recoveryQuestion(const std::vector<RecoveryOffer>& offers) {
    if (offers.empty()) return {};
    if (offers.size() == 1) return recoveryQuestion(offers.front());
    std::int64_t latest = 0;
    bool allStops = true;
    for (const RecoveryOffer& o : offers) {
        latest = std::max(latest, o.copy.savedAt);
        allStops = allStops && o.tourStop >= 0;
    }
    const std::string what = allStops ? "stops " + stopList(offers) + " of the tour" : std::to_string(offers.size()) + " documents";
    return "Recover unsaved changes to " + what + " (the latest from " + localTime(latest) + ")?";
}

void applyRecovery(EditorState& s, const RecoveryCopy& copy) {
    if (copy.documentPath.empty() && !s.tour.empty()) {  // an untitled copy: not a stop of the tour
        s.tour.clear();
        s.tourIndex = -1;
        adoptDocument(s, Document{}, "");
    }
    if (std::get_if<PointDrag>(&s.gesture)) cancelDrag(s);
    const std::vector<Curve>& from = s.doc.curves;
    const std::vector<Curve>& to = copy.document.curves;
    std::vector<DocumentChange> changes;
    const std::size_t common = std::min(from.size(), to.size());
    for (std::size_t i = 0; i < common; ++i)
        if (!(from[i] == to[i])) changes.push_back(CurveEdit{static_cast<int>(i), from[i], to[i]});
    for (std::size_t i = common; i < to.size(); ++i) changes.push_back(CurveEdit{static_cast<int>(i), std::nullopt, to[i]});
    for (std::size_t i = from.size(); i > common; --i)
        changes.push_back(CurveEdit{static_cast<int>(i - 1), from[i - 1], std::nullopt});
    for (const DocumentChange& c : changes) applyChange(s.doc, c, true);
    noteEdit(s, {});  // the pick index and the renderer start again from the recovered curves
    s.history.record("recover unsaved changes", std::move(changes));
    s.doc.view = copy.document.view;
    validateSelection(s);
    if (s.viewFollowsDocument) fitView(s);
    setStatus(s, "recovered the unsaved changes: save to keep them (Ctrl+S)");
}

void applyRecoveries(EditorState& s, const std::vector<RecoveryOffer>& offers) {
    const int shown = s.tourIndex;
    std::vector<RecoveryOffer> stops;
    for (const RecoveryOffer& o : offers) {
        if (o.tourStop >= 0 && o.tourStop < static_cast<int>(s.tour.size())) {
            stops.push_back(o);
            goToTourStop(s, o.tourStop);
        }
        applyRecovery(s, o.copy);
    }
    if (stops.empty()) return;
    goToTourStop(s, shown);
    setStatus(s, std::string(stops.size() == 1 ? "recovered the unsaved changes to stop " : "recovered the unsaved changes to stops ") +
                     stopList(stops) + ": save to keep them (File > Save As, or save the stops on closing the tour)");
}

void removeRecoveries(const std::vector<RecoveryOffer>& offers) {
    for (const RecoveryOffer& o : offers) removeRecovery(o.file);
}

}  // namespace splinelab
