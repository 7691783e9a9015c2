// A failed assertion or an uncaught exception saves the user's work before the program ends (last_resort.hpp).
// glibc's assert() calls __assert_fail; defining it here, in the executable, takes the calls of every object linked
// statically (libimgui.a among them) ahead of libc's, which would abort at once.
#include "platform/last_resort.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <mutex>

namespace splinelab {

namespace {

std::mutex hookMutex;
std::function<void()>* hook = nullptr;  // the live LastResort's saveWork
std::atomic<bool> ending{false};

[[noreturn]] void endAfterSaving(const char* what, const char* file, unsigned line, const char* function) {
    if (ending.exchange(true)) std::abort();  // failed again while saving: nothing more can be done
    std::fprintf(stderr, "splinelab: internal error: %s (%s:%u, %s)\n", what ? what : "?", file ? file : "?", line,
                 function ? function : "?");
    std::function<void()> save;
    {
        std::lock_guard<std::mutex> lock(hookMutex);
        if (hook) save = *hook;
    }
    if (save) {
        std::fputs("splinelab: writing the recovery copy of the unsaved changes before ending\n", stderr);
        save();
    }
    std::fflush(stderr);
    std::abort();
}

[[noreturn]] void onTerminate() {
    const char* what = "std::terminate";
    try {
        if (std::exception_ptr e = std::current_exception()) std::rethrow_exception(e);
    } catch (const std::exception& e) {
        endAfterSaving(e.what(), "an uncaught exception", 0, "std::terminate");
    } catch (...) {
        what = "an uncaught exception of an unknown type";
    }
    endAfterSaving(what, "std::terminate", 0, "std::terminate");
}

}  // namespace

LastResort::LastResort(std::function<void()> saveWork) {
    std::lock_guard<std::mutex> lock(hookMutex);
    delete hook;
    hook = new std::function<void()>(std::move(saveWork));
    std::set_terminate(onTerminate);
}

LastResort::~LastResort() {
    std::lock_guard<std::mutex> lock(hookMutex);
    delete hook;
    hook = nullptr;
}

}  // namespace splinelab

// glibc's declaration: extern void __assert_fail (const char*, const char*, unsigned int, const char*) __THROW
// __attribute__ ((__noreturn__)). Declared again only here, so nothing else needs <assert.h>'s internals.
extern "C" [[noreturn]] void __assert_fail(const char* assertion, const char* file, unsigned int line,
                                           const char* function) noexcept {
    splinelab::endAfterSaving(assertion, file, line, function);
}
