// Shading throughput and batch cost at 1920×1080, in one process:
//   build/bench_shade [--frames N] [--only CASE[,CASE...]]
// CASE: kernel, batch, env-precompute, env-kernel, env-reference, env-batch (default: all).
// - kernel only, Mpixel/s (device time), specialized (all materials GGX) against generic;
// - end to end: `run_batch` over N demo G-buffer frames (ZIP EXR, 14 channels) to RGBA half
//   EXRs, against the I/O floor: every channel of each frame decoded once and an RGBA half EXR
//   written, with the same overlap of reading the next frame while writing;
// - environment lighting (the demo's G-buffer under the procedural 2048×1024 sky): the
//   prefiltered estimator's precomputation (16 levels, irradiance, albedo tables; no disk cache),
//   its kernel rate and its end to end against the same I/O floor; the reference estimator's
//   Mpixel·pass/s and its samples/s (3 a pass) against a hemisphere integral's samples/s of the same
//   model (Integrator, rqmc-vndf albedo of GGX).
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <future>

#include <fmt/format.h>
#include <unistd.h>

#include "cl/session.h"
#include "io/atomic_file.h"
#include "io/exr_image.h"
#include "batch/pipeline.h"
#include "integrate/integrator.h"
#include "shade/demo.h"
#include "environment/precompute.h"
#include "environment/sky.h"

using namespace facet;
namespace fs = std::filesystem;

namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

int main(int argc, char** argv) {
  int frames = 6;
  std::string only;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--frames") == 0) frames = std::max(1, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--only") == 0) only = "," + std::string(argv[i + 1]) + ",";
  }
  auto want = [&](const char* c) { return only.empty() || only.find("," + std::string(c) + ",") != std::string::npos; };
  const fs::path dir = fs::temp_directory_path() / ("facet-bench-shade-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const int W = 1920, H = 1080;
  const DemoGBuffer d = make_demo_gbuffer(W, H);
  Image g;
  g.width = W, g.height = H, g.channels = d.channels, g.pixels = d.pixels;
  for (int f = 0; f < frames; ++f) write_exr(dir / fmt::format("gbuf.{:04d}.exr", f), g);
  const fs::path scene_path = dir / "scene.json";
  std::ofstream(scene_path) << demo_scene_json();
  Scene scene = read_scene(scene_path);

  Session session;
  Shader shader(session.rt, session.cache);
  fmt::print("device: {}\n", session.rt.info.name);

  // Kernel only.
  const GBuffer gb = read_gbuffer(dir / "gbuf.0000.exr", scene.channels);
  Scene uniform = scene;
  for (auto& [id, m] : uniform.materials) m.ndf = FACET_NDF_GGX, m.masking = FACET_MASKING_SMITH_CORRELATED, m.fresnel = FACET_FRESNEL_SCHLICK;
  auto kernel_rate = [&](const Scene& s, bool specialized) {
    ShadeOptions o;
    o.specialized = specialized;
    shader.shade(s, gb, o);  // warm-up: build, first launch
    double best = 1e30;
    for (int k = 0; k < 5; ++k) best = std::min(best, shader.shade(s, gb, o).seconds);
    return double(W) * H / best * 1e-6;
  };
  const double spec = kernel_rate(uniform, true);
  if (want("kernel")) {
    const double gen = kernel_rate(uniform, false), mixed = kernel_rate(scene, true);
    fmt::print("kernel, 1920x1080, 2 lights (best of 5, device time):\n  specialized (all GGX): {:.1f} Mpixel/s\n"
             "  generic (same scene):  {:.1f} Mpixel/s   specialized/generic {:.2f}x\n"
             "  demo scene (3 models, one launch per model): {:.1f} Mpixel/s   mixed/one model {:.2f}x\n",
               spec, gen, spec / gen, mixed, mixed / spec);
  }

  // End to end.
  std::vector<Frame> fr;
  for (int f = 0; f < frames; ++f)
    fr.push_back({{dir / fmt::format("gbuf.{:04d}.exr", f)}, dir / fmt::format("out.{:04d}.exr", f), ""});
  auto pipeline = [&](const Scene& s, const ShadeOptions& so) {
    BatchOptions o;
    o.force = true;
    o.shade = so;
    run_batch(shader, s, {fr[0]}, o);  // warm-up
    const double t0 = now();
    const BatchReport r = run_batch(shader, s, fr, o);
    if (r.failed) fmt::print("warning: {} frames failed\n", r.failed);
    return now() - t0;
  };
  // I/O floor: decode every channel of each input once (read_exr) and write an RGBA half EXR,
  // overlapping the next decode with this frame's encode as the pipeline does.
  auto io_floor = [&] {
    const double t0 = now();
    auto load = [&](int f) { return read_exr(fr[f].inputs[0]); };
    std::future<Image> next = std::async(std::launch::async, load, 0);
    for (int f = 0; f < frames; ++f) {
      Image cur = next.get();
      if (f + 1 < frames) next = std::async(std::launch::async, load, f + 1);
      Image out;
      out.width = W, out.height = H, out.channels = {"R", "G", "B", "A"};
      out.pixels.resize(size_t(4) * W * H);
      const size_t nc = cur.channels.size();
      for (size_t i = 0; i < size_t(W) * H; ++i)
        for (int c = 0; c < 4; ++c) out.pixels[4 * i + c] = c < 3 ? cur.pixels[i * nc + size_t(c)] : 1.0f;
      write_exr(dir / fmt::format("floor.{:04d}.exr", f), out, {true, "zip"});
    }
    return now() - t0;
  };
  const double floor = want("batch") || want("env-batch") ? io_floor() : 0.0;
  if (want("batch")) {
    const double batch = pipeline(scene, {});
    fmt::print("end to end, {} frames of 1920x1080 (14-channel ZIP G-buffer → RGBA half ZIP):\n"
               "  facet shade pipeline: {:.2f} frames/s ({:.3f} s)\n  I/O floor (read + write only): {:.2f} frames/s "
               "({:.3f} s)\n  ratio {:.2f}x of the floor\n",
               frames, frames / batch, batch, frames / floor, floor, batch / floor);
  }

  // Environment lighting.
  setenv("FACET_CACHE_DIR", (dir / "cache").c_str(), 1);  // a fresh cache: the precomputation runs
  const fs::path sky = dir / "sky.exr";
  write_exr(sky, procedural_sky(2048), {false, "zip"});
  Scene lit = uniform;
  lit.lights.clear();
  lit.has_environment = true;
  lit.environment.map = sky;
  if (want("env-precompute")) {
    const EnvironmentMap env = load_environment(lit.environment);
    Prefilter pf(session.rt, session.cache);
    pf.levels(env, FACET_NDF_BECKMANN);  // warm-up: the program build
    fs::remove_all(dir / "cache");
    double t = now();
    const LevelImage levels = pf.levels(env, FACET_NDF_GGX);
    const double levels_wall = now() - t;
    t = now();
    const LevelImage irr = pf.irradiance(env);
    const double irr_wall = now() - t;
    double table_seconds = 0;
    bool cached = true;
    t = now();
    pf.albedo_tables(uniform.materials.begin()->second, &table_seconds, &cached);
    const double table_wall = now() - t;
    size_t texels = 0;
    for (size_t k = 1; k < levels.width.size(); ++k) texels += size_t(levels.width[k]) * levels.width[k] / 2;
    fmt::print("environment, prefiltered precomputation of a 2048x1024 map (no disk cache):\n"
               "  {} GGX levels ({} to {} wide, {:.2f} Mtexel): {:.3f} s wall ({:.3f} s device)\n"
               "  irradiance ({} wide): {:.3f} s wall ({:.3f} s device)\n"
               "  albedo tables of one material (2 x {}x{} integrals): {:.3f} s wall ({:.3f} s device)\n",
               levels.width.size(), levels.width.back(), levels.width[1], texels * 1e-6, levels_wall, levels.seconds,
               irr.width[0], irr_wall, irr.seconds, FACET_PF_TABLE_SIZE, FACET_PF_TABLE_SIZE, table_wall, table_seconds);
  }
  auto env_kernel = [&](const ShadeOptions& o) {
    shader.shade(lit, gb, o);  // warm-up: build, precomputation
    double best = 1e30;
    for (int k = 0; k < 3; ++k) best = std::min(best, shader.shade(lit, gb, o).environment->seconds);
    return best;
  };
  ShadeOptions pf_opts, ref_opts;
  pf_opts.env.method = EnvMethod::Prefiltered;
  ref_opts.env.spp = 8, ref_opts.env.randomizations = 2;
  const double px = double(W) * H;
  double pf_s = 0;
  if (want("env-kernel") || want("env-reference")) {
    pf_s = env_kernel(pf_opts);
    fmt::print("environment, kernel, 1920x1080 (all GGX, best of 3, device time):\n"
               "  prefiltered: {:.1f} Mpixel/s ({:.4f} s), {:.2f}x the two-light kernel of this run\n",
               px / pf_s * 1e-6, pf_s, px / pf_s * 1e-6 / spec);
  }
  if (want("env-reference")) {
    const double ref_s = env_kernel(ref_opts), ref_rate = px * ref_opts.env.spp / ref_s;
    Integrator integ(session.rt, session.cache);
    Integral albedo;
    albedo.quantity = FACET_QUANTITY_ALBEDO;
    albedo.material = uniform.materials.begin()->second;
    albedo.o = {std::sin(0.6), 0, std::cos(0.6)};
    const Estimator vndf = parse_estimator("rqmc-vndf");
    integ.run(albedo, vndf, size_t(1) << 22);  // warm-up
    const Estimate e = integ.run(albedo, vndf, size_t(1) << 22);
    const double integrate_rate = double(e.samples) / e.seconds;
    fmt::print("  reference, {} passes: {:.2f} Mpixel·pass/s ({:.3f} s), {:.1f} Msamples/s (3 a pass)\n"
               "  hemisphere integral (rqmc-vndf albedo, same model): {:.1f} Msamples/s   shading/integral {:.2f}x a sample\n"
               "  prefiltered/reference at {} passes: {:.0f}x faster\n",
               ref_opts.env.spp, ref_rate * 1e-6, ref_s, 3 * ref_rate * 1e-6, integrate_rate * 1e-6,
               3 * ref_rate / integrate_rate, ref_opts.env.spp, ref_s / pf_s);
  }
  if (want("env-batch")) {
    const double env_batch = pipeline(lit, pf_opts);
    fmt::print("environment, end to end, prefiltered, {} frames: {:.2f} frames/s ({:.3f} s), {:.2f}x of the I/O floor\n",
               frames, frames / env_batch, env_batch, env_batch / floor);
  }
  fs::remove_all(dir);
  return 0;
}
