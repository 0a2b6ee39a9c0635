#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cl/runtime.h"
#include "cli/commands.h"

namespace facet::cli {

void register_devices(CLI::App& app, GlobalOptions& global) {
  auto* cmd = app.add_subcommand("devices", "List OpenCL platforms and devices (the index is what --device takes)");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print JSON");
  cmd->callback([json, &global] {
    const auto devices = list_devices();
    const DeviceInfo chosen = select_device(global.device);
    if (*json) {
      nlohmann::json out = nlohmann::json::array();
      for (const auto& d : devices)
        out.push_back({{"index", d.index}, {"platform", d.platform_name}, {"name", d.name},
                       {"version", d.version}, {"opencl_c", d.c_version}, {"cpu", d.is_cpu},
                       {"fp64", d.has_fp64}, {"compute_units", d.compute_units},
                       {"selected", d.index == chosen.index}});
      fmt::print("{}\n", out.dump(2));
      return;
    }
    for (const auto& d : devices)
      fmt::print("{} {:>2}  {}  [{}]  {}, {}, {} compute units, fp64 {}\n", d.index == chosen.index ? '*' : ' ',
                 d.index, d.name, d.platform_name, d.version, d.c_version, d.compute_units,
                 d.has_fp64 ? "yes" : "no");
  });
}

}  // namespace facet::cli
