#pragma once
// The frames of a batch: from files, folders, sequences and per-pass files, each with its output,
// checked before any work; and shards of them for render-farm array jobs.
#include <filesystem>
#include <string>
#include <vector>

#include "shade/gbuffer.h"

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

}  // namespace facet
