// The checks the commands' options share, each made once as a CLI11 validator: a bad value is a parse error
// ("--size: expected WxH with W and H in 1..16384, got '0x10'"), which main reports with exit status 2.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

namespace splinelab {

// A value read from an option's text, or the message saying why it cannot be (CLI11 puts the option's name
// in front of it).
template <class T>
struct Parsed {
    std::optional<T> value;
    std::string error;  // empty when value is set
};

// An option whose text parse turns into target: parse's error is the option's validation error (so CLI11
// reports it while parsing, before any command runs) and its value is stored once the option has passed.
// Target is T, or a std::optional<T> that stays empty when the option is not given.
template <class T, class Target>
CLI::Option* addParsedOption(CLI::App& app, const std::string& name, Target& target,
                             std::function<Parsed<T>(const std::string&)> parse, const std::string& description,
                             const std::string& typeName) {
    CLI::Option* option = app.add_option_function<std::string>(
        name, [&target, parse](const std::string& text) { target = *parse(text).value; }, description);
    option->type_name(typeName);
    option->check(CLI::Validator([parse](std::string& text) { return parse(text).error; }, ""));
    return option;
}

// ---- Sizes ----

// "WxH" with W and H decimal digits, each in 1..maxSide ("1280x720").
Parsed<glm::ivec2> parseSize(std::string_view text, int maxSide);
std::string formatSize(glm::ivec2 size);
// A WxH option stored in size; its default (shown in --help) is size's value when the option is declared.
CLI::Option* addSizeOption(CLI::App& app, const std::string& name, glm::ivec2& size, int maxSide,
                           const std::string& description);

// ---- Numbers ----

// A finite number > 0; what names the quantity in the message ("tolerance must be a finite number > 0, got 0").
// description is what --help shows beside the option's type ("T > 0").
CLI::Validator positiveNumber(const std::string& what, const std::string& description = "> 0");
// A number in [lo, hi] ("mu must be in [0, 1], got '1.5'").
CLI::Validator numberIn(const std::string& what, double lo, double hi);

// ---- Names ----

// One of the names of choices, stored as its value; message(text) says what was expected.
template <class T, class Target>
CLI::Option* addChoiceOption(CLI::App& app, const std::string& name, Target& target,
                             std::vector<std::pair<std::string, T>> choices,
                             std::function<std::string(const std::string&)> message, const std::string& description,
                             const std::string& typeName) {
    auto parse = [choices = std::move(choices), message = std::move(message)](const std::string& text) {
        for (const auto& [choiceName, value] : choices)
            if (text == choiceName) return Parsed<T>{value, {}};
        return Parsed<T>{std::nullopt, message(text)};
    };
    return addParsedOption<T>(app, name, target, parse, description, typeName);
}

}  // namespace splinelab
