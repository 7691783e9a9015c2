// The last thing the process does when a library's assertion fails or an exception escapes: one line on stderr,
// then the user's work saved (the editor writes its recovery copy), and only then the end of the program.
#pragma once

#include <functional>

namespace splinelab {

// While one lives, a failed assert() anywhere in the process (Dear ImGui's IM_ASSERT is compiled into Debian's
// libimgui.a, asserts on; our own code's only in debug builds) and std::terminate print
// "splinelab: internal error: <what> (<file>:<line>, <function>)", call saveWork once, then abort. A saveWork that
// fails in turn ends the program at once. One at a time (the newest wins); unregistered by its destructor.
class LastResort {
public:
    explicit LastResort(std::function<void()> saveWork);
    ~LastResort();
    LastResort(const LastResort&) = delete;
    LastResort& operator=(const LastResort&) = delete;
};

}  // namespace splinelab
