#pragma once
// The facet command line as a function: parses argv, runs the subcommand, prints its errors as
// "facet: error: ..." on stderr, and returns the exit status (0, 1 for an error, 3 for a
// tolerance not reached, 128 + the signal after an interrupt).
namespace facet::cli {
int run(int argc, char** argv);
}  // namespace facet::cli
