#include "batch/resume.h"

#include <filesystem>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/hash.h"
#include "environment/map.h"

namespace facet {

namespace fs = std::filesystem;

std::string output_key(const Frame& f, const Scene& scene, const ShadeOptions& shade, const ExrOptions& exr) {
  std::string s = fmt::format("facet {}|scene {}|aov {}|specialized {}|half {}|compression {}", FACET_VERSION,
                              scene.source_hash, shade.aovs, shade.specialized, exr.half, exr.compression);
  for (const auto& [role, names] : scene.channels.names) s += fmt::format("|role {}:{}", int(role), fmt::join(names, ","));
  if (scene.has_environment)
    s += shade.env.method == EnvMethod::Prefiltered
             ? fmt::format("|environment {}|prefiltered", environment_key(scene.environment))
             : fmt::format("|environment {}|spp {} {} tol {:.17g} cap {}", environment_key(scene.environment),
                           shade.env.spp, shade.env.randomizations, shade.env.tol, shade.env.max_spp);
  for (const auto& in : f.inputs) {
    std::error_code ec;
    const auto size = fs::file_size(in, ec);
    const auto mtime = fs::last_write_time(in, ec).time_since_epoch().count();
    s += fmt::format("|input {} {} {}", fs::weakly_canonical(in, ec).string(), size, mtime);
  }
  return fmt::format("fnv1a64:{:016x}", fnv1a(s));
}

bool up_to_date(const Frame& f, const std::string& key) {
  std::error_code ec;
  if (!fs::is_regular_file(f.output, ec)) return false;
  try {
    const auto meta = read_exr_attributes(f.output);
    const auto it = meta.find("facet:output_key");
    // The key says what made it; only a full decode says that all of it is there.
    return it != meta.end() && it->second == key && exr_pixels_intact(f.output);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace facet
