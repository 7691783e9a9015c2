// The desktop's own file chooser (zenity, else kdialog), run as a child process that the editor's frame loop
// polls, so the window keeps drawing while the user chooses. The built-in browser (file_browser.hpp) is used
// when neither is installed, when there is no display, and always when SPLINELAB_FILE_CHOOSER=builtin (tests).
#pragma once

#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace splinelab {

struct ChooserRequest {
    bool save = false;                    // choose a new file's name (else an existing file to open)
    std::string title;
    std::string start;                    // the file or folder the chooser starts at
    std::vector<std::string> extensions;  // ".json": the files listed
};

// argv of the desktop chooser for request, or nothing when the built-in browser is to be used: when
// SPLINELAB_FILE_CHOOSER is "builtin", when neither DISPLAY nor WAYLAND_DISPLAY is set, or when neither zenity
// nor kdialog is on PATH. SPLINELAB_FILE_CHOOSER=zenity or =kdialog picks one.
std::optional<std::vector<std::string>> desktopChooserCommand(const ChooserRequest& request);

struct ChooserResult {
    enum class Outcome { Chosen, Cancelled, Failed } outcome = Outcome::Failed;
    std::string path;   // Chosen: the path the chooser printed
    std::string error;  // Failed: why (the built-in browser is then used)
};

// One chooser process at a time. poll() never blocks: nothing while the chooser is open.
class ChooserProcess {
public:
    ChooserProcess() = default;
    ChooserProcess(const ChooserProcess&) = delete;
    ChooserProcess& operator=(const ChooserProcess&) = delete;
    ~ChooserProcess();  // a chooser still open is closed (SIGTERM) and reaped

    bool start(const std::vector<std::string>& argv, std::string& error);
    bool running() const { return pid_ > 0; }
    std::optional<ChooserResult> poll();

private:
    void stop();
    pid_t pid_ = -1;
    int out_ = -1;  // the read end of the child's stdout
    std::string text_;
};

}  // namespace splinelab
