// Fuzzes the editor's edits: the input, read as choices, makes a document and a sequence of edits, and every
// property of the property test holds after each (tests/app/edit_sequences.hpp, the one home of both).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>

#include "app/edit_sequences.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    splinelab::test::ByteChoices in(std::span<const std::uint8_t>(data, size));
    splinelab::test::SequenceOptions options;
    options.maxSteps = 16;
    const splinelab::test::SequenceResult r = splinelab::test::runEditSequence(in, options);
    if (r.failure) {
        std::fprintf(stderr, "edit_fuzz: %s\n", r.failure->c_str());
        std::abort();
    }
    return 0;
}
