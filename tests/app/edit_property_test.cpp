// The editor's edits as a property (edit_sequences.hpp): thousands of random sequences of every edit on random
// documents of every kind, each reproducible from the seed a failure prints.
//   SPLINELAB_PROPERTY_SEED=N       the first seed (default 1)
//   SPLINELAB_PROPERTY_SEQUENCES=K  how many sequences (default 2000; 300 in the sanitizer build)
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>

#include "edit_sequences.hpp"

namespace splinelab::test {
namespace {

#ifdef SPLINELAB_SANITIZED
constexpr int kDefaultSequences = 300;
#else
constexpr int kDefaultSequences = 2000;
#endif

std::uint64_t envNumber(const char* name, std::uint64_t otherwise) {
    const char* v = std::getenv(name);
    return v && *v ? std::strtoull(v, nullptr, 10) : otherwise;
}

TEST(EditProperties, RandomSequencesKeepEveryProperty) {
    const std::uint64_t first = envNumber("SPLINELAB_PROPERTY_SEED", 1);
    const std::uint64_t count = envNumber("SPLINELAB_PROPERTY_SEQUENCES", kDefaultSequences);
    const auto start = std::chrono::steady_clock::now();
    SequenceResult total;
    int failures = 0;
    double slowest = 0;
    std::uint64_t slowestSeed = 0;
    for (std::uint64_t seed = first; seed < first + count && failures < 3; ++seed) {
        SeededChoices in(seed);
        const auto t0 = std::chrono::steady_clock::now();
        const SequenceResult r = runEditSequence(in);
        const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (took > slowest) {
            slowest = took;
            slowestSeed = seed;
        }
        total.steps += r.steps;
        total.recorded += r.recorded;
        total.refused += r.refused;
        for (int k = 0; k < kEditKinds; ++k) total.taken[static_cast<size_t>(k)] += r.taken[static_cast<size_t>(k)];
        if (r.failure) {
            ++failures;
            ADD_FAILURE() << "seed " << seed << " (again alone: SPLINELAB_PROPERTY_SEED=" << seed
                          << " SPLINELAB_PROPERTY_SEQUENCES=1): " << *r.failure;
        }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << count << " sequences from seed " << first << ": " << total.steps << " edits, " << total.recorded
              << " undo steps, " << total.refused << " refused, in " << seconds << " s (the slowest, seed " << slowestSeed
              << ": " << slowest << " s)\n";
    // Every kind of edit changed a document somewhere (the selection, the undo storms and the view change none): a driver that
    // stopped reaching an edit would otherwise pass without testing it.
    if (count >= 200) {
        for (int k = 0; k < kEditKinds; ++k) {
            // 5: clicks and Ctrl+A select, and change no document (before the editor's rooms a click on a point
            // committed an empty drag, which could refresh an auto joint).
            if (k == 5 || k == 25 || k == 26) continue;
            EXPECT_GT(total.taken[static_cast<size_t>(k)], 0) << "edit kind " << k << " never changed a document";
        }
    }
}

// The checks can fail: a point moved behind the editor's back (no history step, no cache told) is found.
TEST(EditProperties, AnEditBehindTheEditorsBackIsFound) {
    int found = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        SeededChoices in(seed);
        SequenceOptions o;
        o.sabotage = true;
        const SequenceResult r = runEditSequence(in, o);
        if (r.failure) ++found;
    }
    EXPECT_EQ(found, 20);
}

}  // namespace
}  // namespace splinelab::test
