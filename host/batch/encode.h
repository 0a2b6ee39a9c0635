#pragma once
// The encoding of shaded frames: one frame to one EXR, and a queue that encodes frames in the
// background while the next ones shade.
#include <cstddef>
#include <deque>
#include <filesystem>
#include <functional>
#include <future>
#include <map>
#include <string>
#include <vector>

#include "io/exr_image.h"
#include "shade/shader.h"

namespace facet {

// Writes R, G, B, A (and the AOVs, FACET_AOV_LIST, when r has them) with `meta`, whole or not at all
// (io/atomic_file.h) over `window` (the G-buffer's data and display windows); creates the
// output's folder. Throws NoSpaceError on a full device.
void encode_frame(const ShadeResult& r, const std::filesystem::path& out,
                  const std::map<std::string, std::string>& meta, const ExrOptions& o, const PixelWindow& window = {});

// The bytes an encode of r holds at its peak: the planar result and its interleaved copy.
size_t encode_bytes(const ShadeResult& r);

// Encodes in the background, `jobs` at most at once: push waits for the oldest encode while that
// many are in flight (so a full device is met by one write at a time with --jobs 1). Each outcome
// names the frame it was pushed for.
class EncodeQueue {
 public:
  struct Outcome {
    size_t frame = 0;
    std::string error;      // "" when written
    double seconds = 0;     // conversion and encode, wall
    bool no_space = false;  // the output device is full: starting more frames would only fail
  };
  explicit EncodeQueue(size_t jobs) : jobs_(jobs ? jobs : 1) {}
  void set_jobs(size_t jobs) { jobs_ = jobs ? jobs : 1; }
  // Starts encode() for `frame`; the outcomes of the encodes it had to wait for come back.
  std::vector<Outcome> push(size_t frame, std::function<void()> encode);
  std::vector<Outcome> collect_done();  // the encodes already finished, in order, without waiting
  std::vector<Outcome> drain();         // every encode, waiting for each
  bool empty() const { return running_.empty(); }

 private:
  Outcome finish_oldest();
  size_t jobs_;
  std::deque<std::pair<size_t, std::future<Outcome>>> running_;
};

}  // namespace facet
