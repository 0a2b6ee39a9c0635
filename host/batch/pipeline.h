#pragma once
// Batch shading: decoding the next frame, shading this one and encoding finished ones overlap;
// bad frames are reported and the rest go on; up-to-date outputs are skipped (resume.h); a signal
// or a full output device stops the batch at a frame boundary, and nothing half written stays.
#include <string>
#include <vector>

#include "batch/frame_report.h"
#include "batch/frames.h"
#include "io/exr_image.h"
#include "shade/shader.h"

namespace facet {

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
  bool progress = false;  // a progress bar on stderr
};

struct BatchReport {
  std::vector<FrameReport> frames;
  double wall_seconds = 0;
  size_t shaded = 0, skipped = 0, failed = 0, not_started = 0;
  int interrupted = 0;       // the signal (SIGINT, SIGTERM) that stopped the batch, or 0
  size_t stale_removed = 0;  // temporaries of dead processes removed from the output folders
};

// Shades the frames that are not up to date. On SIGINT/SIGTERM (core/interrupt.h) it starts no
// further frame, finishes the encodes in flight, and reports the rest as "not started".
BatchReport run_batch(Shader& shader, const Scene& scene, const std::vector<Frame>& frames, const BatchOptions& o);

}  // namespace facet
