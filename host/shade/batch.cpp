#include "shade/batch.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <deque>
#include <future>
#include <regex>
#include <stdexcept>

#include <fmt/format.h>

#include "core/field_error.h"
#include "core/parse.h"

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

std::string substitute(const std::string& pattern, const std::string& number) {
  const size_t a = pattern.find('#');
  if (a == std::string::npos) return pattern;
  size_t b = a;
  while (b < pattern.size() && pattern[b] == '#') ++b;
  return pattern.substr(0, a) + number + pattern.substr(b);
}

fs::path output_for(const std::string& output, const fs::path& first_input, const std::string& number, bool single) {
  if (output.find('#') != std::string::npos) return substitute(output, number);
  if (single && !fs::is_directory(output) && fs::path(output).has_extension()) return output;
  std::string stem = first_input.stem().string();
  return fs::path(output) / (stem + ".shaded.exr");
}

}  // namespace

std::vector<Frame> expand_frames(const std::vector<std::string>& inputs, const std::string& output) {
  if (output.empty()) throw FieldError("output", "is required: a folder, a pattern with #s or a file");
  std::vector<Frame> frames;
  for (const std::string& arg : inputs) {
    const auto parts = split(arg, '+');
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
  return frames;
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

GBuffer read_frame(const Frame& f, const ChannelMap& map) { return read_gbuffer(f.inputs, map); }

namespace {

// An output is finished when it exists and is newer than every input and the scene file.
bool up_to_date(const Frame& f, const std::string& scene_path) {
  std::error_code ec;
  if (!fs::exists(f.output, ec)) return false;
  const auto out = fs::last_write_time(f.output, ec);
  if (ec) return false;
  std::vector<fs::path> deps = f.inputs;
  if (!scene_path.empty()) deps.push_back(scene_path);
  for (const auto& d : deps) {
    const auto t = fs::last_write_time(d, ec);
    if (ec || t > out) return false;
  }
  return true;
}

struct Loaded {
  GBuffer g;
  std::string error;
};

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

BatchReport run_batch(Shader& shader, const Scene& scene, const std::vector<Frame>& frames, const BatchOptions& o,
                      const std::string& scene_path) {
  BatchReport report;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  std::vector<const Frame*> todo;
  for (const auto& f : frames) {
    if (!o.force && up_to_date(f, scene_path)) {
      FrameReport skipped;
      skipped.name = f.name, skipped.output = f.output.string(), skipped.status = "skipped";
      skipped.message = "output is newer than its inputs";
      report.frames.push_back(skipped);
      ++report.skipped;
    } else {
      todo.push_back(&f);
    }
  }
  auto load = [&](const Frame* f) {
    Loaded l;
    try {
      l.g = read_frame(*f, scene.channels);
    } catch (const std::exception& e) {
      l.error = e.what();
    }
    return l;
  };
  // Pipeline: the next frame decodes while this one shades; up to `jobs` frames encode behind.
  std::future<Loaded> next;
  if (!todo.empty()) next = std::async(std::launch::async, load, todo[0]);
  std::deque<std::pair<size_t, std::future<std::string>>> writing;  // report index, error or ""
  auto finish_one = [&] {
    auto& [idx, fut] = writing.front();
    const std::string err = fut.get();
    if (!err.empty()) {
      report.frames[idx].status = "failed", report.frames[idx].message = err;
      --report.shaded, ++report.failed;
    }
    writing.pop_front();
  };
  for (size_t k = 0; k < todo.size(); ++k) {
    const Frame& f = *todo[k];
    Loaded cur = next.get();
    if (k + 1 < todo.size()) next = std::async(std::launch::async, load, todo[k + 1]);
    FrameReport fr;
    fr.name = f.name, fr.output = f.output.string(), fr.status = "shaded";
    if (!cur.error.empty()) {
      fr.status = "failed", fr.message = cur.error;
      report.frames.push_back(fr);
      ++report.failed;
    } else {
      try {
        ShadeResult r = shader.shade(scene, cur.g, o.shade);
        fr.seconds = r.seconds, fr.bad_normals = r.bad_normals, fr.bad_values = r.bad_values;
        fr.kernel = r.variant;
        if (r.bad_normals || r.bad_values)
          fr.message = fmt::format("{} pixels with a zero/NaN/Inf normal and {} with a roughness outside [0, {:g}] or a "
                                   "negative/NaN colour were left transparent",
                                   r.bad_normals, r.bad_values, limits::roughness.hi);
        report.frames.push_back(fr);
        ++report.shaded;
        const size_t idx = report.frames.size() - 1;
        const std::string variant = r.variant;
        auto write = [&, r = std::move(r), out = f.output, variant]() -> std::string {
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
                        {"facet:kernel_variant", variant}};
            if (out.has_parent_path()) fs::create_directories(out.parent_path());
            write_exr(out, img, o.exr);
            return "";
          } catch (const std::exception& e) {
            return e.what();
          }
        };
        writing.emplace_back(idx, std::async(std::launch::async, std::move(write)));
        while (int(writing.size()) > std::max(1, o.jobs)) finish_one();
      } catch (const std::exception& e) {
        fr.status = "failed", fr.message = e.what();
        report.frames.push_back(fr);
        ++report.failed;
      }
    }
    if (o.progress) draw_progress(k + 1, todo.size(), elapsed());
  }
  while (!writing.empty()) finish_one();
  if (o.progress && !todo.empty()) std::fprintf(stderr, "\n");
  report.wall_seconds = elapsed();
  return report;
}

}  // namespace facet
