// Random sequences of every edit the editor makes, on random documents of every kind, driven through the editor's
// own entry points, with the properties checked after each step: the one home of the property test
// (edit_property_test.cpp) and the fuzzer (tests/fuzz/edit_fuzz.cpp), which differ only in where the choices come from.
//
// After each step: the document saves and loads back to itself (the same bytes again); a history id names one
// document, so a state reached again by undo or redo has the bytes it had; every curve is valid; the stroke cache,
// the pick index, the cursor readout's arc-length table and the measure worker's marks answer as ones made from
// scratch. At the end, undo of every step gives back the original bytes and redo of every step the last ones.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <span>
#include <string>

namespace splinelab::test {

// Where the sequence's choices come from. below(n) is in [0, n), real(a, b) in [a, b].
class EditChoices {
public:
    virtual ~EditChoices() = default;
    virtual std::uint64_t below(std::uint64_t n) = 0;  // n >= 1
    virtual double real(double a, double b) = 0;
    virtual bool exhausted() const { return false; }  // no more choices: the sequence ends
    bool chance(int percent) { return below(100) < static_cast<std::uint64_t>(percent); }
    int integer(int lo, int hi) { return lo + static_cast<int>(below(static_cast<std::uint64_t>(hi - lo + 1))); }
};

// A seeded generator: the same seed, the same sequence.
class SeededChoices final : public EditChoices {
public:
    explicit SeededChoices(std::uint64_t seed) : gen_(seed) {}
    std::uint64_t below(std::uint64_t n) override { return std::uniform_int_distribution<std::uint64_t>(0, n - 1)(gen_); }
    double real(double a, double b) override { return std::uniform_real_distribution<double>(a, b)(gen_); }

private:
    std::mt19937_64 gen_;
};

// The fuzzer's input read as the choices: as few bytes as each choice needs; zeros once it is used up (a short
// input is a short sequence: exhausted() ends it).
class ByteChoices final : public EditChoices {
public:
    explicit ByteChoices(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
    std::uint64_t below(std::uint64_t n) override;
    double real(double a, double b) override;
    bool exhausted() const override { return pos_ >= bytes_.size(); }

private:
    std::uint64_t take(int count);
    std::span<const std::uint8_t> bytes_;
    std::size_t pos_ = 0;
};

// The kinds of edit a step chooses among (drags, inserts, conversions, parameters, typed values, undo storms, ...).
inline constexpr int kEditKinds = 27;

struct SequenceOptions {
    int maxSteps = 24;          // edits per sequence (each may be a whole gesture)
    int maxCurves = 3;          // curves in a random document (a bundled document has its own)
    // For the test of the checks themselves: after the first step, a point moves 50 units behind the editor's back
    // (no noteEdit, no history step), which the checks must report.
    bool sabotage = false;
};

struct SequenceResult {
    std::optional<std::string> failure;  // what failed, where, and the steps up to it; nullopt: every property held
    int steps = 0;                       // edits tried
    int recorded = 0;                    // undo steps they made
    int refused = 0;                     // edits the editor refused (the status said why)
    std::array<int, kEditKinds> taken{};  // per kind of edit (the cases of the driver's step), those that changed the document
};

// One random document, one random sequence of edits on it, every property checked.
SequenceResult runEditSequence(EditChoices& in, const SequenceOptions& options = {});

}  // namespace splinelab::test
