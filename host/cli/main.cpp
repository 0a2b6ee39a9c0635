// facet: microfacet BRDFs on OpenCL devices. One binary, git-style subcommands.
#include <cstdlib>
#include <exception>

#include <CLI/CLI.hpp>

#include "cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"facet " FACET_VERSION ": evaluate and integrate microfacet BRDFs on OpenCL devices.\n"
               "eval returns the BRDF f(wi, wo), not f·cosθ. Local frame: normal +z, tangent +x."};
  app.set_help_all_flag("--help-all", "Help for every subcommand");
  app.require_subcommand(1);
  app.fallthrough();  // global options may follow the subcommand
  facet::cli::GlobalOptions global;
  app.add_option("--device", global.device,
                 "OpenCL device: an index from `facet devices` or part of its name "
                 "(default: the first CPU device, else the first device)");
  app.add_flag("-v,--verbose", global.verbose, "Print what is built and run");
  app.add_flag_callback("--version", [] { std::puts("facet " FACET_VERSION); std::exit(0); }, "Print the version");
  facet::cli::register_devices(app, global);
  facet::cli::register_eval(app, global);
  facet::cli::register_integrate(app, global);
  facet::cli::register_shade(app, global);
  facet::cli::register_demo(app, global);
  facet::cli::register_check(app, global);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    facet::cli::print_error(e.what());
    return 1;
  }
  return 0;
}
