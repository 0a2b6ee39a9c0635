// facet demo: generates a G-buffer, shades it, and writes a PNG preview beside the EXR.
#include <filesystem>
#include <fstream>
#include <memory>

#include <fmt/format.h>

#include "cl/session.h"
#include "cli/commands.h"
#include "io/atomic_file.h"
#include "io/exr_image.h"
#include "batch/pipeline.h"
#include "shade/demo.h"
#include "environment/sky.h"

namespace facet::cli {

namespace {
// The previews are 8-bit sRGB for a display: what is brighter than white is clipped, and said.
std::string clipped_note(size_t clipped) {
  return clipped ? fmt::format(" (8-bit sRGB: {} pixels above 1 clipped to white; the EXR keeps them)", clipped) : "";
}
}  // namespace

void register_demo(CLI::App& app, GlobalOptions& global) {
  auto dir = std::make_shared<std::string>("facet-demo");
  auto size = std::make_shared<std::string>("960x540");
  auto env = std::make_shared<bool>(false);
  auto env_method = std::make_shared<std::string>("prefiltered");
  auto* cmd = app.add_subcommand(
      "demo", "Generate a G-buffer of spheres of increasing roughness on a plane, shade it, write EXRs and a PNG preview");
  cmd->add_option("--output,-o", *dir, "Folder for the files (default facet-demo)");
  cmd->add_option("--size", *size, "WIDTHxHEIGHT (default 960x540)");
  cmd->add_flag("--env", *env,
                "Also light it by a procedural HDR sky (demo_sky.exr, 2048x1024) alone: demo_env_shaded.exr and .png");
  cmd->add_option("--env-method", *env_method, "With --env: prefiltered (default) or reference")
      ->check(CLI::IsMember({"reference", "prefiltered"}));
  cmd->callback([dir, size, env, env_method, &global] {
    int w = 0, h = 0, used = 0;  // %n: sscanf stops at trailing text without saying so
    if (std::sscanf(size->c_str(), "%dx%d%n", &w, &h, &used) != 2 || size_t(used) != size->size() || w < 16 ||
        h < 16 || w > 8192 || h > 8192)
      throw std::invalid_argument(fmt::format("--size '{}': expected WIDTHxHEIGHT, 16 to 8192 each", *size));
    namespace fs = std::filesystem;
    fs::create_directories(*dir);
    const fs::path gpath = fs::path(*dir) / "demo_gbuffer.exr", spath = fs::path(*dir) / "demo_scene.json";
    const fs::path opath = fs::path(*dir) / "demo_shaded.exr", ppath = fs::path(*dir) / "demo_shaded.png";
    const DemoGBuffer d = make_demo_gbuffer(w, h);
    Image g;
    g.width = d.width, g.height = d.height, g.channels = d.channels, g.pixels = d.pixels;
    write_exr(gpath, g);
    write_text_atomically(spath, demo_scene_json());

    const Scene scene = read_scene(spath);
    Session session(global.device);
    Shader shader(session.rt, session.cache);
    BatchOptions o;
    o.force = true;
    const BatchReport r = run_batch(shader, scene, {Frame{{gpath}, opath, gpath.string()}}, o);
    if (r.failed) throw std::runtime_error(r.frames.front().message);
    Image shaded = read_exr(opath);
    const size_t clipped = write_preview(ppath, shaded);
    const std::string variant = shade_variant(scene, o.shade);
    fmt::print("G-buffer {} ({}x{}, {} channels)\nscene    {} (6 materials: GGX, Beckmann, Ward-GMD; sun + point light)\n",
               gpath.string(), w, h, g.channels.size(), spath.string());
    fmt::print("shaded   {} in {:.3f} ms on {} ({})\npreview  {}{}\n", opath.string(), r.frames.front().shading.seconds * 1e3,
               session.rt.info.name, variant, ppath.string(), clipped_note(clipped));
    if (!*env) return;
    const fs::path sky = fs::path(*dir) / "demo_sky.exr", espath = fs::path(*dir) / "demo_env_scene.json";
    const fs::path eopath = fs::path(*dir) / "demo_env_shaded.exr", eppath = fs::path(*dir) / "demo_env_shaded.png";
    write_exr(sky, procedural_sky(2048), {false, "zip"});
    write_text_atomically(espath, demo_env_scene_json("demo_sky.exr"));
    const Scene env_scene = read_scene(espath);
    o.shade.env.method = parse_env_method(*env_method);
    const BatchReport er = run_batch(shader, env_scene, {Frame{{gpath}, eopath, gpath.string()}}, o);
    if (er.failed) throw std::runtime_error(er.frames.front().message);
    const size_t env_clipped = write_preview(eppath, read_exr(eopath));
    const EnvironmentSummary& e = *er.frames.front().shading.environment;
    fmt::print("sky      {} (procedural, 2048x1024) and {}\nenv-lit  {} in {:.3f} s on the device ({}{}), preview {}\n",
               sky.string(), espath.string(), eopath.string(), e.seconds, env_method_name(o.shade.env.method),
               o.shade.env.method == EnvMethod::Prefiltered
                   ? fmt::format("; precomputation {:.2f} s{}", e.precompute_seconds, e.from_cache ? ", from the disk cache" : "")
                   : std::string(),
               eppath.string() + clipped_note(env_clipped));
  });
}

}  // namespace facet::cli
