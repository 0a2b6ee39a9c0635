// Shading throughput and batch cost at 1920×1080, in one process:
//   build/bench_shade [--frames N]
// - kernel only, Mpixel/s (device time), specialized (all materials GGX) against generic;
// - end to end: `run_batch` over N demo G-buffer frames (ZIP EXR, 14 channels) to RGBA half
//   EXRs, against the I/O floor: every channel of each frame decoded once and an RGBA half EXR
//   written, with the same overlap of reading the next frame while writing.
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
#include "shade/batch.h"
#include "shade/demo.h"

using namespace facet;
namespace fs = std::filesystem;

namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

int main(int argc, char** argv) {
  int frames = 6;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--frames") == 0) frames = std::max(1, std::atoi(argv[i + 1]));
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
  const double spec = kernel_rate(uniform, true), gen = kernel_rate(uniform, false), mixed = kernel_rate(scene, true);
  fmt::print("kernel, 1920x1080, 2 lights (best of 5, device time):\n  specialized (all GGX): {:.1f} Mpixel/s\n"
             "  generic (same scene):  {:.1f} Mpixel/s   specialized/generic {:.2f}x\n"
             "  demo scene (3 models, one launch per model): {:.1f} Mpixel/s   mixed/one model {:.2f}x\n",
             spec, gen, spec / gen, mixed, mixed / spec);

  // End to end.
  std::vector<Frame> fr;
  for (int f = 0; f < frames; ++f)
    fr.push_back({{dir / fmt::format("gbuf.{:04d}.exr", f)}, dir / fmt::format("out.{:04d}.exr", f), ""});
  BatchOptions o;
  o.force = true;
  run_batch(shader, scene, {fr[0]}, o);  // warm-up
  double t0 = now();
  const BatchReport r = run_batch(shader, scene, fr, o);
  const double batch = now() - t0;
  if (r.failed) fmt::print("warning: {} frames failed\n", r.failed);

  // I/O floor: decode every channel of each input once (read_exr) and write an RGBA half EXR,
  // overlapping the next decode with this frame's encode as the pipeline does.
  t0 = now();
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
  const double floor = now() - t0;
  fmt::print("end to end, {} frames of 1920x1080 (14-channel ZIP G-buffer → RGBA half ZIP):\n"
             "  facet shade pipeline: {:.2f} frames/s ({:.3f} s)\n  I/O floor (read + write only): {:.2f} frames/s "
             "({:.3f} s)\n  ratio {:.2f}x of the floor\n",
             frames, frames / batch, batch, frames / floor, floor, batch / floor);
  fs::remove_all(dir);
  return 0;
}
