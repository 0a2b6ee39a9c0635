#pragma once
// Batch shading: frames from files, folders, sequences and per-pass files; decoding of the next
// frame, shading of the current one and encoding of finished ones overlap; bad frames are
// reported and skipped; finished outputs are skipped (resumable); shards split a sequence.
#include <filesystem>
#include <array>
#include <functional>
#include <map>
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
// argument when nothing matches, and FieldError "output" when output is empty. Before any work,
// throws std::invalid_argument naming both frames when two map to one output, naming the frame
// when its output is one of the inputs or a #-pattern output meets an input with no frame number.
std::vector<Frame> expand_frames(const std::vector<std::string>& inputs, const std::string& output);
// The output checks of expand_frames, for frames built otherwise.
void check_outputs(const std::vector<Frame>& frames);

// "I/N": keep frames with index % N == I (0 <= I < N). Throws FieldError "shard" on a bad value.
std::vector<Frame> shard(const std::vector<Frame>& frames, const std::string& spec);

// Reads and merges the per-pass files of a frame; all must have the same size.
GBuffer read_frame(const Frame& f, const ChannelMap& map, size_t max_bytes = 0);

struct BatchOptions {
  ShadeOptions shade;
  ExrOptions exr{true, "zip"};
  bool force = false;    // shade again outputs that are up to date
  int jobs = 2;          // frames in flight for encoding
  bool strict = false;   // a frame with rejected or clamped pixels fails (and writes nothing)
  // Bytes for the frames in flight (0: half the machine's memory). A frame's decoded channels
  // may take half of it (the device copy takes as much again); the encodes behind are limited
  // to what the rest holds.
  size_t max_memory = 0;
  bool progress = false; // a progress bar on stderr
};

// The environment estimator on a frame's lit pixels: relative error estimates (median, 90th
// percentile, max), passes per pixel, pixels left above --tol at the cap, repaired texels.
struct EnvironmentReport {
  bool present = false;
  EnvMethod method = EnvMethod::Reference;
  // Reference: the per-pixel relative error estimates over the lit pixels, and the passes.
  // Prefiltered: the precomputation's device time in this frame, and whether it came from disk.
  double seconds = 0, error_median = 0, error_p90 = 0, error_max = 0, passes_mean = 0;
  double precompute_seconds = 0;
  bool from_cache = false;
  size_t passes_max = 0, unconverged = 0, texels_nonfinite = 0, texels_negative = 0;
};

struct FrameReport {
  std::string name, output, status, message;  // status: shaded, skipped, failed, not started
  std::string kernel;                         // the variant that shaded it
  double seconds = 0;                         // device time
  double decode_seconds = 0, shade_seconds = 0, encode_seconds = 0;  // wall, per stage
  size_t bad_normals = 0, bad_values = 0;
  std::array<size_t, FACET_STATUS_COUNT> pixels{};  // per status (ShadeResult::counts)
  std::map<std::string, size_t> unknown_ids;        // pixels per material id the scene lacks
  EnvironmentReport environment;
  size_t clamped = 0;  // pixels with a value beyond half's range, written as ±65504 (half output)
};

struct BatchReport {
  std::vector<FrameReport> frames;
  double wall_seconds = 0;
  size_t shaded = 0, skipped = 0, failed = 0, not_started = 0;
  int interrupted = 0;       // the signal (SIGINT, SIGTERM) that stopped the batch, or 0
  size_t stale_removed = 0;  // temporaries of dead processes removed from the output folders
};

// The key stored in each output's header (facet:output_key): a hash of the inputs (path, size,
// modification time), the scene file, the channel map, the shading and output options and the
// facet version. A frame whose output holds the same key is skipped (resumable batches).
std::string output_key(const Frame& f, const Scene& scene, const BatchOptions& o);

// Shades the frames that are not up to date. On SIGINT/SIGTERM (core/interrupt.h) it starts no
// further frame, finishes the encodes in flight, and reports the rest as "not started".
BatchReport run_batch(Shader& shader, const Scene& scene, const std::vector<Frame>& frames, const BatchOptions& o);

}  // namespace facet
