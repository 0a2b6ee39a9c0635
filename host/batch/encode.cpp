#include "batch/encode.h"

#include <chrono>

#include "io/atomic_file.h"

namespace facet {

namespace fs = std::filesystem;

void encode_frame(const ShadeResult& r, const fs::path& out, const std::map<std::string, std::string>& meta,
                  const ExrOptions& o, const PixelWindow& window) {
  Image img;
  img.width = r.width, img.height = r.height;
  img.window = window;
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
  img.meta = meta;
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  write_exr(out, img, o);
}

size_t encode_bytes(const ShadeResult& r) { return 2 * (r.rgba.size() + r.aov.size()) * sizeof(float); }

std::vector<EncodeQueue::Outcome> EncodeQueue::push(size_t frame, std::function<void()> encode) {
  std::vector<Outcome> done;
  while (running_.size() >= jobs_) done.push_back(finish_oldest());
  running_.emplace_back(frame, std::async(std::launch::async, [frame, encode = std::move(encode)] {
                          const auto t = std::chrono::steady_clock::now();
                          auto since = [&] {
                            return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
                          };
                          try {
                            encode();
                            return Outcome{frame, "", since(), false};
                          } catch (const NoSpaceError& e) {
                            return Outcome{frame, e.what(), since(), true};
                          } catch (const std::exception& e) {
                            return Outcome{frame, e.what(), since(), false};
                          }
                        }));
  return done;
}

EncodeQueue::Outcome EncodeQueue::finish_oldest() {
  Outcome o = running_.front().second.get();
  running_.pop_front();
  return o;
}

std::vector<EncodeQueue::Outcome> EncodeQueue::collect_done() {
  std::vector<Outcome> done;
  while (!running_.empty() && running_.front().second.wait_for(std::chrono::seconds(0)) == std::future_status::ready)
    done.push_back(finish_oldest());
  return done;
}

std::vector<EncodeQueue::Outcome> EncodeQueue::drain() {
  std::vector<Outcome> done;
  while (!running_.empty()) done.push_back(finish_oldest());
  return done;
}

}  // namespace facet
