#include "batch/frames.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <map>
#include <regex>
#include <stdexcept>

#include <fmt/format.h>

#include "core/field_error.h"
#include "core/parse.h"
#include "io/exr_image.h"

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
bool has_one_run(const std::string& s) {
  const size_t a = s.find('#');
  if (a == std::string::npos) return true;
  const size_t b = s.find_first_not_of('#', a);
  return b == std::string::npos || s.find('#', b) == std::string::npos;
}
constexpr const char* kOneRun = "has more than one run of #s; a pattern has one, the frame number (e.g. shaded.####.exr)";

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
          "#-pattern, or the output as a folder)",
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
  if (!has_one_run(output)) throw FieldError("output", fmt::format("'{}': {}", output, kOneRun));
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
      if (!has_one_run(part)) throw std::invalid_argument(fmt::format("input '{}': {}", part, kOneRun));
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
    check_exr_output_name(f.output);
    const fs::path out = canonical(f.output);
    if (auto it = inputs.find(out); it != inputs.end())
      throw std::invalid_argument(fmt::format("{}: the output {} is an input (of {}): it would replace the G-buffer",
                                              f.name, f.output.string(), it->second->name));
    if (auto [it, fresh] = outputs.emplace(out, &f); !fresh)
      throw std::invalid_argument(fmt::format("{} and {} both map to the output {}: give the output a #-pattern or a "
                                              "folder that tells them apart",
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


}  // namespace facet
