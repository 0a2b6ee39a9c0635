#include "batch/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <future>
#include <set>

#include "batch/encode.h"
#include "batch/resume.h"
#include "core/interrupt.h"
#include "core/memory.h"
#include "io/atomic_file.h"

namespace facet {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Loaded {
  GBuffer g;
  std::string error;
  bool over_budget = false;
  double seconds = 0;  // decode, wall
};

Loaded load(const Frame& f, const ChannelMap& channels, size_t max_bytes) {
  Loaded l;
  const auto t = Clock::now();
  try {
    l.g = read_frame(f, channels, max_bytes);
  } catch (const OverBudget& e) {
    l.error = e.what(), l.over_budget = true;
  } catch (const std::exception& e) {
    l.error = e.what();
  }
  l.seconds = since(t);
  return l;
}

void draw_progress(size_t done, size_t total, double elapsed) {
  const int width = 30;
  const int filled = total ? int(width * done / total) : width;
  const double fps = elapsed > 0 ? done / elapsed : 0;
  const double eta = fps > 0 ? (total - done) / fps : 0;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu frames  %.2f frames/s  ETA %.0f s ", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), done, total, fps, eta);
  std::fflush(stderr);
}

FrameReport report_of(const Frame& f, const char* status, const std::string& message = "") {
  FrameReport r;
  r.name = f.name, r.output = f.output.string(), r.status = status, r.message = message;
  return r;
}

// The batch's bookkeeping: the report, and what the encodes said when they finished.
struct Ledger {
  BatchReport report;
  std::string out_of_space;  // the first encode's no-space message
  void add(const FrameReport& f) {
    report.frames.push_back(f);
    ++(f.status == "shaded" ? report.shaded : f.status == "failed" ? report.failed
       : f.status == "skipped" ? report.skipped : report.not_started);
  }
  void finished(const std::vector<EncodeQueue::Outcome>& done) {
    for (const auto& e : done) {
      FrameReport& f = report.frames[e.frame];
      f.encode_seconds = e.seconds;
      if (!e.error.empty()) {
        f.status = "failed";
        f.message = e.error;
        report.shaded -= 1, report.failed += 1;
      }
      if (e.no_space && out_of_space.empty()) out_of_space = e.error;
    }
  }
};

std::vector<fs::path> outputs_of(const std::vector<Frame>& frames) {
  std::vector<fs::path> out;
  for (const auto& f : frames) out.push_back(f.output);
  return out;
}

// Every file the batch reads: no output may be one of them.
std::vector<JobInput> inputs_of(const Scene& scene, const std::vector<Frame>& frames) {
  std::vector<JobInput> in;
  if (!scene.source.empty()) in.emplace_back(scene.source, "the scene");
  if (scene.has_environment) in.emplace_back(scene.environment.map, "the environment map");
  for (const auto& f : frames)
    for (const auto& g : f.inputs) in.emplace_back(g, f.inputs.size() > 1 ? "a pass file" : "a G-buffer");
  return in;
}

}  // namespace

BatchReport run_batch(Shader& shader, const Scene& scene, const std::vector<Frame>& frames, const BatchOptions& o) {
  const auto t0 = Clock::now();
  Ledger ledger;
  refuse_inputs_as_outputs(outputs_of(frames), inputs_of(scene, frames));  // before any work
  std::set<fs::path> folders;
  for (const auto& f : frames) folders.insert(f.output.has_parent_path() ? f.output.parent_path() : fs::path("."));
  for (const auto& dir : folders) {
    check_writable_folder(dir);  // before any frame is shaded
    ledger.report.stale_removed += remove_stale_temporaries(dir);
  }
  std::vector<std::pair<const Frame*, std::string>> todo;  // and the output key each will carry
  for (const auto& f : frames) {
    const std::string key = output_key(f, scene, o.shade, o.exr);
    if (!o.force && up_to_date(f, key))
      ledger.add(report_of(f, "skipped", "up to date: made from the same inputs, scene and options"));
    else
      todo.emplace_back(&f, key);
  }
  const size_t budget = o.max_memory ? o.max_memory : std::max<size_t>(physical_memory_bytes() / 2, size_t(1) << 30);
  ShadeOptions shading = o.shade;
  shading.env.max_map_bytes = budget / 2;  // the map is held beside the frame being decoded
  EncodeQueue encodes(size_t(std::max(1, o.jobs)));
  // The next frame decodes while this one shades; finished encodes are collected at each frame
  // boundary, so that a full disk stops the batch there.
  auto decode = [&](size_t k) { return std::async(std::launch::async, load, *todo[k].first, scene.channels, std::max<size_t>(1, budget / 2)); };
  std::future<Loaded> next;
  if (!todo.empty()) next = decode(0);
  for (size_t k = 0; k < todo.size(); ++k) {
    ledger.finished(encodes.collect_done());
    if (interrupt_signal() || !ledger.out_of_space.empty()) {
      ledger.report.interrupted = interrupt_signal();
      for (size_t r = k; r < todo.size(); ++r)
        ledger.add(report_of(*todo[r].first, "not started",
                             ledger.report.interrupted ? "interrupted before this frame"
                                                       : "not started: the output device is full"));
      break;
    }
    const auto& [frame, key] = todo[k];
    Loaded cur = next.get();
    if (k + 1 < todo.size()) next = decode(k + 1);
    FrameReport fr = report_of(*frame, "shaded");
    fr.decode_seconds = cur.seconds;
    try {
      if (!cur.error.empty()) throw std::runtime_error(cur.error);
      const auto shade_start = Clock::now();
      const size_t decoded = cur.g.bytes();
      const PixelWindow window = cur.g.window;
      const std::vector<std::string> filled_in = cur.g.warnings;
      ShadeResult r = shader.shade(scene, std::move(cur.g), shading);  // frees the planes as they upload
      fr.shade_seconds = since(shade_start);
      cur.g = GBuffer{};  // the material ids the shader kept for its counts
      fr.shading = summarize(r);
      if (o.exr.half) fr.shading.clamped = clamp_to_half(r);
      fr.message = pixel_warning(fr.shading);
      for (const std::string& w : filled_in) fr.message = fr.message.empty() ? w : w + "; " + fr.message;
      if (o.strict && !fr.message.empty()) {
        fr.status = "failed", fr.strict = true;
      } else {
        if (budget > 2 * decoded && encode_bytes(r) > 0)
          encodes.set_jobs(std::clamp<size_t>((budget - 2 * decoded) / encode_bytes(r), 1, size_t(std::max(1, o.jobs))));
        const std::map<std::string, std::string> meta = {{"facet:version", FACET_VERSION},
                                                         {"facet:scene_hash", scene.source_hash},
                                                         {"facet:kernel_variant", r.variant},
                                                         {"facet:output_key", key}};
        ledger.add(fr);
        ledger.finished(encodes.push(ledger.report.frames.size() - 1,
                                     [r = std::move(r), out = frame->output, meta, exr = o.exr, window] {
                                       encode_frame(r, out, meta, exr, window);
                                     }));
        if (o.progress) draw_progress(k + 1, todo.size(), since(t0));
        continue;
      }
    } catch (const std::exception& e) {
      fr.status = "failed", fr.message = e.what();
    }
    fr.over_budget = cur.over_budget;
    ledger.add(fr);
    if (o.progress) draw_progress(k + 1, todo.size(), since(t0));
  }
  if (next.valid()) next.wait();  // a decode started for a frame that the interrupt left out
  ledger.finished(encodes.drain());
  if (ledger.report.interrupted) remove_live_temporaries();
  if (o.progress && !todo.empty()) std::fprintf(stderr, "\n");
  ledger.report.wall_seconds = since(t0);
  return ledger.report;
}

}  // namespace facet
