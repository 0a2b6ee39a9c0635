#pragma once
// Each subcommand registers itself on the app; its callback runs the command.
#include <CLI/CLI.hpp>

#include "cli/options.h"

namespace facet::cli {
void register_devices(CLI::App& app, GlobalOptions& global);
void register_eval(CLI::App& app, GlobalOptions& global);
void register_integrate(CLI::App& app, GlobalOptions& global);
void register_shade(CLI::App& app, GlobalOptions& global);
void register_demo(CLI::App& app, GlobalOptions& global);
void register_check(CLI::App& app, GlobalOptions& global);
}  // namespace facet::cli
