// facet shade: batch-shade G-buffer EXRs with a scene file.
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cl/session.h"
#include "cli/commands.h"
#include "core/interrupt.h"
#include "core/memory.h"
#include "report/env_report.h"
#include "batch/pipeline.h"
#include "report/shade_json.h"

namespace facet::cli {

namespace {
struct ShadeArgs {
  std::vector<std::string> inputs, channels;
  std::string scene, output, shard, compression, max_memory;
  bool aov = false, as_float = false, force = false, json = false, generic = false, strict = false;
  long long jobs = 2, spp = 64, max_spp = 4096;
  double tol = 0;
  std::string env_method = "reference", env_report;
};

// A frame's message as the command line says it: with the flag that decided a failure.
std::string frame_message(const FrameReport& f) {
  if (f.strict) return f.message + " (--strict: not written)";
  if (f.over_budget) return f.message + " (--max-memory)";
  return f.message;
}
}  // namespace

void register_shade(CLI::App& app, GlobalOptions& global) {
  auto a = std::make_shared<ShadeArgs>();
  auto* cmd = app.add_subcommand(
      "shade",
      "Shade G-buffer EXRs with a scene: files, folders, sequences (gbuf.####.exr) or per-pass files joined by '+'");
  cmd->add_option("inputs", a->inputs, "G-buffer EXRs, folders, sequence patterns, or pass files a.exr+b.exr")->required();
  cmd->add_option("--scene", a->scene, "Scene file (JSON): camera, lights, materials, channels")->required();
  cmd->add_option("--output,-o", a->output, "Output folder, pattern with #s, or file (one frame); not with --env-report");
  cmd->add_option("--channel", a->channels, "Channel override ROLE=NAME[,NAME...], e.g. roughness=ViewLayer.roughness.X");
  cmd->add_flag("--aov", a->aov, "Also write diffuse, specular, D, G and F channels");
  cmd->add_flag("--float", a->as_float, "Write float instead of half");
  cmd->add_option("--compression", a->compression,
                  "EXR compression: none, rle, zips, zip (default), piz, pxr24, b44, b44a, dwaa[:LEVEL], "
                  "dwab[:LEVEL] (or the scene's)");
  cmd->add_flag("--force", a->force, "Shade again frames whose output is up to date (same inputs, scene and options)");
  cmd->add_option("--max-memory", a->max_memory,
                  "Memory for the frames in flight, e.g. 8G or 512M (default: half the machine's); a frame that "
                  "cannot fit is refused before it is read");
  cmd->add_flag("--strict", a->strict,
                "Fail a frame (and write nothing) when any pixel is rejected or clamped to half's range");
  cmd->add_option("--jobs", a->jobs, "Frames encoding in parallel behind the one shading, 1 to 64 (default 2)");
  cmd->add_option("--shard", a->shard, "I/N: shade only frames with index % N == I (render-farm array jobs)");
  cmd->add_flag("--generic", a->generic, "Use the generic kernel instead of one specialized to the scene");
  cmd->add_flag("--json", a->json, "Print a JSON report");
  cmd->add_option("--env-method", a->env_method,
                  "Environment estimator: reference (MIS quasi-Monte Carlo, per-pixel error; default) or prefiltered "
                  "(split sum, precomputed once per map and model and cached on disk)");
  cmd->add_option("--spp", a->spp, "Environment: passes per pixel, each a point of the lobe, cosine and map samplers (default 64)");
  cmd->add_option("--tol", a->tol, "Environment: add samples until each pixel's relative error estimate is below this");
  cmd->add_option("--max-spp", a->max_spp, "Environment: the cap on passes per pixel with --tol (default 4096)");
  cmd->add_option("--env-report", a->env_report,
                  "Write DIR/report.html and report.json for one G-buffer: the environment estimators' error against "
                  "device time, against the reference run to --tol (default 3e-3, at most --max-spp passes); errors below 10x "
                  "the reference's own are not plotted");
  cmd->callback([a, &global] {
    install_interrupt_handlers();  // SIGINT/SIGTERM: stop at a frame boundary, report, exit 128 + signal
    Scene scene = read_scene(a->scene);
    for (const auto& c : a->channels) apply_channel_override(scene.channels, c);
    check_integer_range("--jobs", a->jobs, 1, 64);
    ShadeOptions so;
    so.env = environment_options(a->env_method, a->spp, a->tol, a->max_spp);
    so.specialized = !a->generic;
    so.aovs = a->aov || scene.output.aov;  // command-line flags win over the scene file's output options
    so.env.progress = !a->json && isatty(STDERR_FILENO);
    // Checked before any frame is shaded (read_scene checks the scene's own value).
    if (!a->compression.empty()) check_exr_compression(a->compression, "--compression");
    const std::string compression = a->compression.empty() ? scene.output.compression : a->compression;
    if (!a->env_report.empty()) {
      if (!a->output.empty()) throw std::invalid_argument("--env-report writes a report, not images: leave out -o");
      std::vector<Frame> one = expand_frames(a->inputs, (std::filesystem::temp_directory_path() / "facet-env-report").string());
      if (one.size() != 1)
        throw std::invalid_argument(fmt::format("--env-report takes one G-buffer, got {} frames", one.size()));
      if (!scene.has_environment)
        throw std::invalid_argument("--env-report: the scene has no environment (expected \"environment\": {\"map\": ...})");
      Session session(global.device);
      Shader shader(session.rt, session.cache);
      EnvReportOptions ro;
      if (a->tol > 0) ro.tol = a->tol;
      ro.max_spp = int(a->max_spp);
      const GBuffer g = read_gbuffer(one[0].inputs, scene.channels);
      fmt::print("{}", write_env_report(a->env_report, shader, scene, g, so, ro, a->json));
      return;
    }
    if (a->output.empty()) throw std::invalid_argument("--output (-o) is required: an output folder, pattern or file");
    std::vector<Frame> frames = expand_frames(a->inputs, a->output);
    if (!a->shard.empty()) frames = shard(frames, a->shard);
    Session session(global.device);
    Shader shader(session.rt, session.cache);
    BatchOptions o;
    o.shade = so;
    o.exr = {!(a->as_float || scene.output.as_float), compression};
    o.force = a->force;
    o.strict = a->strict;
    if (!a->max_memory.empty()) o.max_memory = parse_memory_size(a->max_memory, "--max-memory");
    o.jobs = int(a->jobs);
    o.progress = !a->json && isatty(STDERR_FILENO);
    const std::string variant = shade_variant(scene, o.shade);
    if (global.verbose && !a->json) fmt::print("kernel   {}\ndevice   {}\nframes   {}\n", variant, session.rt.info.name, frames.size());
    const BatchReport r = run_batch(shader, scene, frames, o);
    if (a->json) {
      nlohmann::json fs = nlohmann::json::array();
      for (const auto& f : r.frames) {
        nlohmann::json j = frame_json(f.shading);
        j.update({{"input", f.name}, {"output", f.output}, {"status", f.status}, {"message", frame_message(f)},
                  {"decode_seconds", f.decode_seconds}, {"shade_seconds", f.shade_seconds},
                  {"encode_seconds", f.encode_seconds}});
        fs.push_back(j);
      }
      fmt::print("{}\n", nlohmann::json{{"kernel", variant}, {"shaded", r.shaded}, {"skipped", r.skipped},
                                        {"failed", r.failed}, {"not_started", r.not_started},
                                        {"interrupted_by", r.interrupted ? strsignal(r.interrupted) : ""},
                                        {"stale_temporaries_removed", r.stale_removed},
                                        {"wall_seconds", r.wall_seconds}, {"frames", fs}}
                             .dump(2));
    } else {
      for (const auto& f : r.frames)
        if (global.verbose && !f.shading.kernel.empty()) fmt::print("{}: {}\n", f.name, f.shading.kernel);
      for (const auto& f : r.frames)
        if (f.status != "not started" && (f.status != "shaded" || !f.message.empty()))
          fmt::print(stderr, "facet: {}: {} {}: {}\n", f.status == "failed" ? "error" : "warning", f.name, f.status,
                     frame_message(f) + (f.status == "skipped" ? " (use --force)" : ""));
      if (r.stale_removed)
        fmt::print(stderr, "facet: removed {} temporary file(s) left by processes that no longer run\n", r.stale_removed);
      fmt::print("{} shaded, {} skipped, {} failed{} in {:.2f} s ({})\n", r.shaded, r.skipped, r.failed,
                 r.interrupted ? fmt::format(", {} not started", r.not_started) : "", r.wall_seconds, variant);
    }
    std::fflush(stdout);  // the report first, then the error line on stderr
    if (r.interrupted) {
      fmt::print(stderr, "facet: interrupted by {}: {} frames shaded and written whole, {} not started; run the "
                         "same command again to finish\n",
                 strsignal(r.interrupted), r.shaded, r.not_started);
      global.exit_status = 128 + r.interrupted;  // 130 for SIGINT, 143 for SIGTERM
      return;
    }
    if (r.failed) throw std::runtime_error(fmt::format("{} of {} frames failed", r.failed, frames.size()));
  });
}

}  // namespace facet::cli
