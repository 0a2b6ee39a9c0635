// The facet command line: its subcommands, flags and error messages (main.cpp runs it; the tests
// run it in their own process too, tests/support/cli_run.h).
#include <algorithm>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli/app.h"
#include "cli/commands.h"
#include "cli/flag_errors.h"

namespace facet::cli {

namespace {

// CLI11 words a value it cannot convert as "Could not convert: --alpha = abc" (CLI11 2.x).
std::string conversion_message(const CLI::App& app, const CLI::ConversionError& e) {
  const std::string what = e.what(), prefix = "Could not convert: ";
  const auto eq = what.find(" = ");
  if (what.rfind(prefix, 0) != 0 || eq == std::string::npos) return what;
  const std::string flag = what.substr(prefix.size(), eq - prefix.size()), value = what.substr(eq + 3);
  const CLI::Option* o = find_flag(app, flag);
  const std::string type = o ? o->get_type_name() : "";
  return fmt::format("{} '{}' is not a valid {}", flag, value, type == "INT" || type == "UINT" ? "integer" : "number");
}

// An empty value ("--compression ''", "--scene ''") is a mistake for every option that takes one:
// each would otherwise mean its default, or fail later with a less clear message.
void refuse_empty_values(CLI::App& app) {
  static const CLI::Validator non_empty(
      [](std::string& v) { return v.empty() ? std::string("an empty value; give one, or leave the flag out") : std::string(); },
      "", "non-empty");
  for (CLI::Option* o : app.get_options())
    if (o->get_type_size() != 0 && o->get_name() != "--help" && o->get_name() != "--help-all") o->check(non_empty);
  for (CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) refuse_empty_values(*sub);
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"facet " FACET_VERSION ": evaluate and integrate microfacet BRDFs on OpenCL devices.\n"
               "eval returns the BRDF f(wi, wo), not f·cosθ. Local frame: normal +z, tangent +x."};
  app.set_help_all_flag("--help-all", "Help for every subcommand");
  app.require_subcommand(1);
  app.fallthrough();  // global options may follow the subcommand
  GlobalOptions global;
  app.add_option("--device", global.device,
                 "OpenCL device: an index from `facet devices` or part of its name "
                 "(default: the first CPU device, else the first device)");
  app.add_flag("-v,--verbose", global.verbose, "Print what is built and run");
  app.add_flag_callback("--version", [] { std::puts("facet " FACET_VERSION); throw CLI::Success(); }, "Print the version");
  register_devices(app, global);
  register_eval(app, global);
  register_integrate(app, global);
  register_shade(app, global);
  register_demo(app, global);
  register_check(app, global);
  refuse_empty_values(app);
  // A first word that is neither an option nor a subcommand: CLI11 would only say that a
  // subcommand is required.
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), std::string(argv[1])) == names.end()) {
      print_error(fmt::format("unknown subcommand '{}'; expected one of: {}", argv[1], fmt::join(names, ", ")));
      return 1;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ConversionError& e) {
    print_error(conversion_message(app, e));
    return 1;
  } catch (const CLI::ValidationError& e) {
    print_error(e.what());
    return 1;
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;  // --help and --help-all exit 0; CLI11's other codes collapse to 1
  } catch (const std::exception& e) {
    print_error(flag_message(e, app));
    return 1;
  }
  return global.exit_status;
}

}  // namespace facet::cli
