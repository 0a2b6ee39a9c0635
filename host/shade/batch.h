#pragma once
// Batch shading: frames from files, folders, sequences and per-pass files; decoding of the next
// frame, shading of the current one and encoding of finished ones overlap; bad frames are
// reported and skipped; finished outputs are skipped (resumable); shards split a sequence.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "shade/shader.h"
#include "io/exr_image.h"

namespace facet {

struct Frame {
  std::vector<std::filesystem::path> inputs;  // one file, or one per pass (merged by channel name)
  std::filesystem::path output;
  std::string name;                           // for messages
};

// Inputs: a file; a folder (its .exr files, sorted); a sequence pattern with #s ("gbuf.####.exr",
// the #s standing for the zero-padded frame number); per-pass files joined by '+' ("n.####.exr+
// p.####.exr"). output: a folder (created; each frame's output is its first input's stem +
// ".shaded.exr"), a pattern with #s, or a file name for a single frame. Throws naming the
// argument when nothing matches, and FieldError "output" when output is empty.
std::vector<Frame> expand_frames(const std::vector<std::string>& inputs, const std::string& output);

// "I/N": keep frames with index % N == I (0 <= I < N). Throws FieldError "shard" on a bad value.
std::vector<Frame> shard(const std::vector<Frame>& frames, const std::string& spec);

// Reads and merges the per-pass files of a frame; all must have the same size.
GBuffer read_frame(const Frame& f, const ChannelMap& map);

struct BatchOptions {
  ShadeOptions shade;
  ExrOptions exr{true, "zip"};
  bool force = false;    // overwrite outputs newer than their inputs
  int jobs = 2;          // frames in flight for encoding
  bool progress = false; // a progress bar on stderr
};

struct FrameReport {
  std::string name, output, status, message;  // status: shaded, skipped, failed
  std::string kernel;                         // the variant that shaded it
  double seconds = 0;                         // device time
  size_t bad_normals = 0, bad_values = 0;
};

struct BatchReport {
  std::vector<FrameReport> frames;
  double wall_seconds = 0;
  size_t shaded = 0, skipped = 0, failed = 0;
};

BatchReport run_batch(Shader& shader, const Scene& scene, const std::vector<Frame>& frames, const BatchOptions& o,
                      const std::string& scene_path);

}  // namespace facet
