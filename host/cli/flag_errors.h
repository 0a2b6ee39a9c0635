#pragma once
// The library names what it rejects by field ("samples", "alpha_y", material "f0[1]"); the
// command line names flags. This is the one place that turns the one into the other.
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

namespace facet::cli {

// The option named flag ("--alpha") of the app or of the subcommand that ran, or nullptr.
const CLI::Option* find_flag(const CLI::App& app, const std::string& flag);

// e's message, with a ParameterError's or FieldError's field spelt as the flag that set it
// ("--f0 1.5 (channel g) is out of range: ..."), where the command that ran has that flag.
std::string flag_message(const std::exception& e, const CLI::App& app);

}  // namespace facet::cli
