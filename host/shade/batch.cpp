#include "shade/batch.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <deque>
#include <future>
#include <map>
#include <set>
#include <regex>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/field_error.h"
#include "core/hash.h"
#include "core/interrupt.h"
#include "core/memory.h"
#include "core/parse.h"
#include "io/atomic_file.h"
#include "shade/environment.h"

namespace facet {

namespace fs = std::filesystem;

namespace {

// "gbuf.####.exr" → regex "gbuf\.(\d{4})\.exr" and the width 4; npos width = no pattern.
bool pattern_regex(const std::string& file, std::regex& re, size_t& width) {
  const size_t a = file.find('#');
  if (a == std::string::npos) return false;
  size_t b = a;
  while (b < file.size() && file[b] == '#') ++b;
  width = b - a;
  std::string esc;
  for (char c : file.substr(0, a)) esc += std::string(std::strchr(".^$|()[]{}*+?\\", c) ? "\\" : "") + c;
  std::string tail;
  for (char c : file.substr(b)) tail += std::string(std::strchr(".^$|()[]{}*+?\\", c) ? "\\" : "") + c;
  re = std::regex(esc + "(\\d{" + std::to_string(width) + "})" + tail);
  return true;
}

// A pattern holds one run of #s, the frame number; "o.##.##.exr" would fill only the first.
void check_one_run(const std::string& what, const std::string& s) {
  const size_t a = s.find('#');
  if (a == std::string::npos) return;
  const size_t b = s.find_first_not_of('#', a);
  if (b != std::string::npos && s.find('#', b) != std::string::npos)
    throw std::invalid_argument(fmt::format("{} '{}': has more than one run of #s; a pattern has one, the frame number "
                                            "(e.g. shaded.####.exr)",
                                            what, s));
}

std::string substitute(const std::string& pattern, const std::string& number) {
  const size_t a = pattern.find('#');
  if (a == std::string::npos) return pattern;
  size_t b = a;
  while (b < pattern.size() && pattern[b] == '#') ++b;
  return pattern.substr(0, a) + number + pattern.substr(b);
}

fs::path output_for(const std::string& output, const fs::path& first_input, const std::string& number, bool single) {
  if (output.find('#') != std::string::npos) {
    if (number.empty())
      throw std::invalid_argument(fmt::format(
          "{}: the output pattern {} has #s for a frame number, but this input has none (give the inputs as a "
          "#-pattern, or -o a folder)",
          first_input.string(), output));
    return substitute(output, number);
  }
  if (single && !fs::is_directory(output) && fs::path(output).has_extension()) return output;
  std::string stem = first_input.stem().string();
  return fs::path(output) / (stem + ".shaded.exr");
}

}  // namespace

std::vector<Frame> expand_frames(const std::vector<std::string>& inputs, const std::string& output) {
  if (output.empty()) throw FieldError("output", "is required: a folder, a pattern with #s or a file");
  check_one_run("--output", output);
  std::vector<Frame> frames;
  for (const std::string& arg : inputs) {
    std::error_code ec;
    if (fs::is_regular_file(arg, ec)) {  // a file of that name wins over '+' and '#' (a+b.exr, take#2.exr)
      frames.push_back({{arg}, {}, arg});
      continue;
    }
    const auto parts = split(arg, '+');
    for (const auto& part : parts) {
      if (part.empty())
        throw std::invalid_argument(fmt::format("{}: an empty pass file name between '+'s; expected a.exr+b.exr", arg));
      check_one_run("input", part);
    }
    const fs::path first(parts[0]);
    std::regex re;
    size_t width = 0;
    if (pattern_regex(first.filename().string(), re, width)) {
      const fs::path dir = first.has_parent_path() ? first.parent_path() : fs::path(".");
      std::vector<std::pair<std::string, fs::path>> found;
      if (fs::is_directory(dir))
        for (const auto& e : fs::directory_iterator(dir)) {
          std::smatch m;
          const std::string name = e.path().filename().string();
          if (std::regex_match(name, m, re)) found.emplace_back(m[1].str(), e.path());
        }
      if (found.empty()) throw std::invalid_argument(fmt::format("{}: no file matches the sequence pattern", arg));
      std::sort(found.begin(), found.end());
      for (const auto& [number, path] : found) {
        Frame f;
        f.inputs.push_back(path);
        for (size_t k = 1; k < parts.size(); ++k) f.inputs.push_back(substitute(parts[k], number));
        f.name = path.string();
        f.output = output_for(output, path, number, false);
        frames.push_back(f);
      }
    } else if (parts.size() == 1 && fs::is_directory(first)) {
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(first))
        if (e.path().extension() == ".exr" && e.path().string().find(".shaded.exr") == std::string::npos)
          files.push_back(e.path());
      if (files.empty()) throw std::invalid_argument(fmt::format("{}: the folder holds no .exr file", arg));
      std::sort(files.begin(), files.end());
      for (const auto& p : files) frames.push_back({{p}, output_for(output, p, "", false), p.string()});
    } else {
      Frame f;
      for (const auto& p : parts) f.inputs.push_back(p);
      f.name = arg;
      frames.push_back(f);
    }
  }
  const bool single = frames.size() == 1;
  for (auto& f : frames)
    if (f.output.empty()) f.output = output_for(output, f.inputs[0], "", single);
  check_outputs(frames);
  return frames;
}

void check_outputs(const std::vector<Frame>& frames) {
  auto canonical = [](const fs::path& p) {
    std::error_code ec;
    const fs::path c = fs::weakly_canonical(p, ec);
    return ec ? fs::absolute(p).lexically_normal() : c;
  };
  std::map<fs::path, const Frame*> inputs, outputs;
  for (const auto& f : frames)
    for (const auto& in : f.inputs) inputs.emplace(canonical(in), &f);
  for (const auto& f : frames) {
    const fs::path out = canonical(f.output);
    if (auto it = inputs.find(out); it != inputs.end())
      throw std::invalid_argument(fmt::format("{}: the output {} is an input (of {}): it would replace the G-buffer",
                                              f.name, f.output.string(), it->second->name));
    if (auto [it, fresh] = outputs.emplace(out, &f); !fresh)
      throw std::invalid_argument(fmt::format("{} and {} both map to the output {}: give -o a #-pattern or a folder "
                                              "that tells them apart",
                                              it->second->name, f.name, f.output.string()));
  }
}

namespace {
// Digits only (no sign, no blank), at most 9 so that the value fits a long.
bool parse_shard_number(const std::string& s, long& out) {
  if (s.empty() || s.size() > 9 || !std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); }))
    return false;
  out = std::stol(s);
  return true;
}
}  // namespace

std::vector<Frame> shard(const std::vector<Frame>& frames, const std::string& spec) {
  const auto slash = spec.find('/');
  long i = 0, n = 0;
  if (slash == std::string::npos || !parse_shard_number(spec.substr(0, slash), i) ||
      !parse_shard_number(spec.substr(slash + 1), n) || i >= n)
    throw FieldError("shard", fmt::format("'{}': expected I/N, two integers with 0 <= I < N", spec));
  std::vector<Frame> out;
  for (size_t k = 0; k < frames.size(); ++k)
    if (long(k % size_t(n)) == i) out.push_back(frames[k]);
  return out;
}

GBuffer read_frame(const Frame& f, const ChannelMap& map, size_t max_bytes) {
  return read_gbuffer(f.inputs, map, max_bytes);
}

namespace {

// An output is finished when its header holds the key of the inputs and settings that made it.
bool up_to_date(const Frame& f, const std::string& key) {
  std::error_code ec;
  if (!fs::is_regular_file(f.output, ec)) return false;
  try {
    const auto meta = read_exr_attributes(f.output);
    const auto it = meta.find("facet:output_key");
    return it != meta.end() && it->second == key;
  } catch (const std::exception&) {
    return false;  // unreadable: shade it again
  }
}

struct Loaded {
  GBuffer g;
  std::string error;
  double seconds = 0;  // decode, wall
};

struct Written {
  std::string error;
  double seconds = 0;     // conversion and encode, wall
  bool no_space = false;  // the output device is full: starting more frames would only fail
};

// The environment estimator's per-pixel errors and passes over the lit pixels, in quantiles.
EnvironmentReport summarize_environment(const ShadeResult& r) {
  EnvironmentReport e;
  e.present = true;
  e.method = r.env_method;
  e.seconds = r.env_seconds;
  e.precompute_seconds = r.env_precompute_seconds, e.from_cache = r.env_from_cache;
  if (r.env_error.empty()) return e;  // prefiltered: no error estimate of its own
  e.unconverged = r.env_unconverged, e.texels_nonfinite = r.env_nonfinite, e.texels_negative = r.env_negative;
  std::vector<float> err;
  double passes = 0;
  for (size_t i = 0; i < r.status.size(); ++i)
    if (r.status[i] == FACET_STATUS_OK) {
      err.push_back(r.env_error[i]);
      passes += r.env_passes[i];
      e.passes_max = std::max<size_t>(e.passes_max, r.env_passes[i]);
    }
  if (err.empty()) return e;
  std::sort(err.begin(), err.end());
  e.passes_mean = passes / double(err.size());
  e.error_median = err[err.size() / 2], e.error_p90 = err[err.size() * 9 / 10], e.error_max = err.back();
  return e;
}

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Half's largest finite value: a lit value beyond it would be written as Inf.
constexpr float kHalfMax = 65504.0f;

// Clamps the output planes to ±kHalfMax; returns how many pixels had a value beyond it.
size_t clamp_to_half(ShadeResult& r) {
  const size_t n = size_t(r.width) * r.height, aov_planes = n ? r.aov.size() / n : 0;
  size_t clamped = 0;
  for (size_t i = 0; i < n; ++i) {
    bool any = false;
    auto fix = [&](float& v) {
      if (std::abs(v) > kHalfMax) v = std::copysign(kHalfMax, v), any = true;
    };
    for (int c = 0; c < 4; ++c) fix(r.rgba[c * n + i]);
    for (size_t c = 0; c < aov_planes; ++c) fix(r.aov[c * n + i]);
    clamped += any;
  }
  return clamped;
}

// "" when every pixel is shaded or background; else what was rejected or clamped, and how often.
std::string pixel_warning(const FrameReport& f) {
  std::vector<std::string> parts;
  for (const auto& [id, count] : f.unknown_ids)
    parts.push_back(fmt::format("{} with material id {}, which the scene does not define", count, id));
  if (size_t c = f.pixels[FACET_STATUS_BAD_NORMAL]) parts.push_back(fmt::format("{} with a zero, NaN or Inf normal", c));
  if (size_t c = f.pixels[FACET_STATUS_BAD_POSITION])
    parts.push_back(fmt::format("{} with a non-finite position (or depth, or view direction)", c));
  if (size_t c = f.pixels[FACET_STATUS_BAD_VALUE])
    parts.push_back(fmt::format("{} with a roughness outside [0, {:g}], a negative or non-finite colour, or a "
                                "non-finite metallic or anisotropy",
                                c, limits::roughness.hi));
  std::string msg;
  if (!parts.empty()) msg = fmt::format("pixels left transparent: {}", fmt::join(parts, "; "));
  if (f.clamped)
    msg += fmt::format("{}{} pixels beyond half's range written as ±{:g} (--float keeps them)", msg.empty() ? "" : "; ",
                       f.clamped, kHalfMax);
  auto add = [&](const std::string& part) { msg += (msg.empty() ? "" : "; ") + part; };
  const EnvironmentReport& e = f.environment;
  if (e.texels_nonfinite || e.texels_negative)
    add(fmt::format("environment map: {} non-finite and {} negative texels set to 0", e.texels_nonfinite,
                    e.texels_negative));
  if (e.unconverged) add(fmt::format("{} pixels above --tol after --max-spp passes", e.unconverged));
  return msg;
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

}  // namespace

std::string output_key(const Frame& f, const Scene& scene, const BatchOptions& o) {
  std::string s = fmt::format("facet {}|scene {}|aov {}|specialized {}|half {}|compression {}", FACET_VERSION,
                              scene.source_hash, o.shade.aovs, o.shade.specialized, o.exr.half, o.exr.compression);
  for (const auto& [role, names] : scene.channels.names) s += fmt::format("|role {}:{}", int(role), fmt::join(names, ","));
  if (scene.has_environment)
    s += o.shade.env.method == EnvMethod::Prefiltered
             ? fmt::format("|environment {}|prefiltered", environment_key(scene.environment))
             : fmt::format("|environment {}|spp {} {} tol {:.17g} cap {}", environment_key(scene.environment),
                           o.shade.env.spp, o.shade.env.randomizations, o.shade.env.tol, o.shade.env.max_spp);
  for (const auto& in : f.inputs) {
    std::error_code ec;
    const auto size = fs::file_size(in, ec);
    const auto mtime = fs::last_write_time(in, ec).time_since_epoch().count();
    s += fmt::format("|input {} {} {}", fs::weakly_canonical(in, ec).string(), size, mtime);
  }
  return fmt::format("fnv1a64:{:016x}", fnv1a(s));
}

BatchReport run_batch(Shader& shader, const Scene& scene, const std::vector<Frame>& frames, const BatchOptions& o) {
  BatchReport report;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  std::set<fs::path> folders;
  for (const auto& f : frames) folders.insert(f.output.has_parent_path() ? f.output.parent_path() : fs::path("."));
  for (const auto& dir : folders) {
    check_writable_folder(dir);  // before any frame is shaded
    report.stale_removed += remove_stale_temporaries(dir);
  }
  std::vector<const Frame*> todo;
  std::vector<std::string> keys;
  for (const auto& f : frames) {
    const std::string key = output_key(f, scene, o);
    if (!o.force && up_to_date(f, key)) {
      FrameReport skipped;
      skipped.name = f.name, skipped.output = f.output.string(), skipped.status = "skipped";
      skipped.message = "up to date: made from the same inputs, scene and options";
      report.frames.push_back(skipped);
      ++report.skipped;
    } else {
      todo.push_back(&f);
      keys.push_back(key);
    }
  }
  const size_t budget = o.max_memory ? o.max_memory : std::max<size_t>(physical_memory_bytes() / 2, size_t(1) << 30);
  size_t jobs = size_t(std::max(1, o.jobs));  // encodes in flight, lowered below to what the budget holds
  auto load = [&](const Frame* f) {
    Loaded l;
    const auto t = std::chrono::steady_clock::now();
    try {
      l.g = read_frame(*f, scene.channels, budget / 2);
    } catch (const std::exception& e) {
      l.error = e.what();
    }
    l.seconds = since(t);
    return l;
  };
  // Pipeline: the next frame decodes while this one shades; up to `jobs` frames encode behind.
  std::future<Loaded> next;
  if (!todo.empty()) next = std::async(std::launch::async, load, todo[0]);
  std::deque<std::pair<size_t, std::future<Written>>> writing;  // report index, outcome
  std::string out_of_space;  // the first encode's no-space message
  auto finish_one = [&] {
    auto& [idx, fut] = writing.front();
    const Written w = fut.get();
    report.frames[idx].encode_seconds = w.seconds;
    if (!w.error.empty()) {
      report.frames[idx].status = "failed", report.frames[idx].message = w.error;
      --report.shaded, ++report.failed;
    }
    if (w.no_space) out_of_space = w.error;
    writing.pop_front();
  };
  // Finished encodes are collected as soon as they are done, so that a full disk stops the batch
  // at the next frame boundary rather than after every remaining frame has been shaded.
  auto collect_done = [&] {
    while (!writing.empty() &&
           writing.front().second.wait_for(std::chrono::seconds(0)) == std::future_status::ready)
      finish_one();
  };
  for (size_t k = 0; k < todo.size(); ++k) {
    collect_done();
    if (interrupt_signal() || !out_of_space.empty()) {  // stop at a frame boundary: encodes in flight finish below
      report.interrupted = interrupt_signal();
      for (size_t r = k; r < todo.size(); ++r) {
        FrameReport fr;
        fr.name = todo[r]->name, fr.output = todo[r]->output.string(), fr.status = "not started";
        fr.message = report.interrupted ? "interrupted before this frame" : "not started: the output device is full";
        report.frames.push_back(fr);
        ++report.not_started;
      }
      break;
    }
    const Frame& f = *todo[k];
    Loaded cur = next.get();
    if (k + 1 < todo.size()) next = std::async(std::launch::async, load, todo[k + 1]);
    FrameReport fr;
    fr.name = f.name, fr.output = f.output.string(), fr.status = "shaded";
    fr.decode_seconds = cur.seconds;
    if (!cur.error.empty()) {
      fr.status = "failed", fr.message = cur.error;
      report.frames.push_back(fr);
      ++report.failed;
    } else {
      try {
        const auto shade_start = std::chrono::steady_clock::now();
        const size_t decoded = cur.g.bytes();
        ShadeResult r = shader.shade(scene, std::move(cur.g), o.shade);  // frees the planes as they upload
        fr.shade_seconds = since(shade_start);
        cur.g = GBuffer{};
        fr.seconds = r.seconds, fr.bad_normals = r.bad_normals, fr.bad_values = r.bad_values;
        fr.kernel = r.variant;
        fr.pixels = r.counts, fr.unknown_ids = r.unknown_ids;
        if (o.exr.half) fr.clamped = clamp_to_half(r);
        if (r.has_environment) fr.environment = summarize_environment(r);
        fr.message = pixel_warning(fr);
        if (o.strict && !fr.message.empty()) {
          fr.status = "failed";
          fr.message += " (--strict: not written)";
          report.frames.push_back(fr);
          ++report.failed;
          if (o.progress) draw_progress(k + 1, todo.size(), elapsed());
          continue;
        }
        report.frames.push_back(fr);
        ++report.shaded;
        const size_t idx = report.frames.size() - 1;
        const std::string variant = r.variant;
        // An encode holds the planar result and its interleaved copy: 2 × channels × 4 bytes a pixel.
        const size_t encode_bytes = 2 * (r.rgba.size() + r.aov.size()) * sizeof(float);
        auto write = [&, r = std::move(r), out = f.output, variant, key = keys[k]]() -> Written {
          const auto t = std::chrono::steady_clock::now();
          try {
            Image img;
            img.width = r.width, img.height = r.height;
            const size_t n = size_t(r.width) * r.height;
            img.channels = {"R", "G", "B", "A"};
#define FACET_AOV_NAME_(e, s) s,
            if (!r.aov.empty())
              for (const char* c : {FACET_AOV_LIST(FACET_AOV_NAME_)}) img.channels.push_back(c);
#undef FACET_AOV_NAME_
            const size_t nc = img.channels.size();
            img.pixels.resize(n * nc);
            for (size_t i = 0; i < n; ++i) {
              for (int c = 0; c < 4; ++c) img.pixels[i * nc + c] = r.rgba[c * n + i];
              for (size_t c = 4; c < nc; ++c) img.pixels[i * nc + c] = r.aov[(c - 4) * n + i];
            }
            img.meta = {{"facet:version", FACET_VERSION}, {"facet:scene_hash", scene.source_hash},
                        {"facet:kernel_variant", variant}, {"facet:output_key", key}};
            if (out.has_parent_path()) fs::create_directories(out.parent_path());
            write_exr(out, img, o.exr);
            return {"", since(t)};
          } catch (const NoSpaceError& e) {
            return {e.what(), since(t), true};
          } catch (const std::exception& e) {
            return {e.what(), since(t)};
          }
        };
        if (encode_bytes > 0 && budget > 2 * decoded)
          jobs = std::clamp<size_t>((budget - 2 * decoded) / encode_bytes, 1, size_t(std::max(1, o.jobs)));
        writing.emplace_back(idx, std::async(std::launch::async, std::move(write)));
        while (writing.size() > jobs) finish_one();
      } catch (const std::exception& e) {
        fr.status = "failed", fr.message = e.what();
        report.frames.push_back(fr);
        ++report.failed;
      }
    }
    if (o.progress) draw_progress(k + 1, todo.size(), elapsed());
  }
  if (next.valid()) next.wait();  // a decode started for a frame that the interrupt left out
  while (!writing.empty()) finish_one();
  if (report.interrupted) remove_live_temporaries();
  if (o.progress && !todo.empty()) std::fprintf(stderr, "\n");
  report.wall_seconds = elapsed();
  return report;
}

}  // namespace facet
