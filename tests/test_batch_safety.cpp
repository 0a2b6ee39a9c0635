// Batches never lose a frame: outputs that would collide or replace an input are refused before
// any work; the up-to-date check is a key of the inputs and options stored in each output;
// temporaries are unique per writer and the leftovers of dead processes are removed; SIGTERM
// stops at a frame boundary (exit 143), and a batch killed at a random moment resumes with
// exactly the missing frames, every output readable.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <OpenImageIO/imageio.h>

#include "io/atomic_file.h"
#include "io/exr_image.h"
#include "support/cli_run.h"
#include "support/temp_dir.h"

extern char** environ;

namespace fs = std::filesystem;

namespace facet::test {
namespace {

const std::string kData = std::string(FACET_TEST_DATA) + "/blender/";
const std::string kScene = kData + "material_row.scene.json";

std::string frame_name(const std::string& stem, int f) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s.%04d.exr", stem.c_str(), f);
  return buf;
}

size_t temporaries_in(const fs::path& d) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(d)) n += e.path().filename().string().find(".facet-tmp-") != std::string::npos;
  return n;
}

TEST(BatchSafety, CollidingOutputsAreRefusedBeforeAnyWork) {
  const fs::path d = fresh_dir("safety", "collide");
  fs::create_directories(d / "a"), fs::create_directories(d / "b"), fs::create_directories(d / "in");
  for (const char* f : {"a/g.exr", "b/g.exr", "in/x.exr", "in/y.exr"}) fs::copy_file(kData + "material_row.exr", d / f);
  const std::string sc = " --scene " + kScene;
  // The README's old example: a folder of frames into a #-pattern.
  CliRun r = facet("shade " + (d / "in").string() + sc + " -o " + (d / "shaded.####.exr").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("has #s for a frame number"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("x.exr"), std::string::npos) << r.out;
  // Two inputs with the same stem into one folder, and one input given twice.
  // The rest in this process (support/cli_run.h): the same code as the binary's, without its start.
  r = facet_here("shade " + (d / "a/g.exr").string() + " " + (d / "b/g.exr").string() + sc + " -o " + (d / "out").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("a/g.exr and " + (d / "b/g.exr").string() + " both map to"), std::string::npos) << r.out;
  r = facet_here("shade " + (d / "a/g.exr").string() + " " + (d / "a/g.exr").string() + sc + " -o " +
                 (d / "out").string() + " --jobs 1");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("both map to"), std::string::npos) << r.out;
  // The output is the input.
  r = facet_here("shade " + (d / "a/g.exr").string() + sc + " -o " + (d / "a/g.exr").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("is an input"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "out")) << "nothing is written when the frames are refused";
  EXPECT_EQ(read_exr(d / "a/g.exr").channels, read_exr(kData + "material_row.exr").channels);
}

TEST(BatchSafety, OtherOptionsOrInputsShadeAgain) {
  const fs::path d = fresh_dir("safety", "key");
  for (int f = 1; f <= 2; ++f) fs::copy_file(kData + "material_row.exr", d / frame_name("g", f));
  const std::string args =
      "shade " + (d / "g.####.exr").string() + " --scene " + kScene + " -o " + (d / "o.####.exr").string() + " --json";
  auto run = [&](const std::string& extra) {
    const CliRun r = facet(args + extra);
    EXPECT_EQ(r.status, 0) << r.out;
    return nlohmann::json::parse(r.out);
  };
  EXPECT_EQ(run("")["shaded"], 2);
  EXPECT_EQ(run("")["skipped"], 2);
  EXPECT_EQ(run(" --aov")["shaded"], 2) << "other output options";
  EXPECT_EQ(run(" --aov")["skipped"], 2);
  EXPECT_EQ(run(" --aov --float")["shaded"], 2);
  EXPECT_EQ(run(" --aov --float --generic")["shaded"], 2) << "another kernel";
  // An input replaced by another file (same size, later time) is shaded again; the other is not.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  fs::copy_file(kData + "material_row.exr", d / frame_name("g", 1), fs::copy_options::overwrite_existing);
  const auto j = run(" --aov --float --generic");
  EXPECT_EQ(j["shaded"], 1);
  EXPECT_EQ(j["skipped"], 1);
  // A corrupt output is not up to date.
  std::ofstream(d / frame_name("o", 2), std::ios::trunc) << "not an EXR";
  EXPECT_EQ(run(" --aov --float --generic")["shaded"], 1);
  EXPECT_EQ(read_exr(d / frame_name("o", 2)).channels.size(), 13u);
}

// The host part of a temporary's name, as atomic_file.cpp spells it.
std::string host_tag() {
  char buf[256] = {};
  gethostname(buf, sizeof buf - 1);
  std::string s;
  for (const char* p = buf; *p && s.size() < 64; ++p) s += std::isalnum(static_cast<unsigned char>(*p)) ? *p : '_';
  return s.empty() ? "host" : s;
}

pid_t dead_pid() {
  const pid_t p = fork();
  if (p == 0) _exit(0);
  waitpid(p, nullptr, 0);
  return p;
}

TEST(BatchSafety, LeftoversOfDeadProcessesAreRemovedOthersKept) {
  const fs::path d = fresh_dir("safety", "stale");
  fs::copy_file(kData + "material_row.exr", d / "g.exr");
  const pid_t dead = dead_pid();
  const std::string h = host_tag();
  const std::vector<std::string> stale = {".o.facet-tmp-" + h + "-" + std::to_string(dead) + "-0.exr",
                                          ".o.facet-tmp-" + std::to_string(dead) + ".exr"};  // the older form
  const std::vector<std::string> kept = {".o.facet-tmp-" + h + "-" + std::to_string(::getpid()) + "-7.exr",  // live
                                         ".o.facet-tmp-otherhost-" + std::to_string(dead) + "-0.exr",         // elsewhere
                                         "notes.facet-tmp-1.txt"};                                            // not ours
  for (const auto& n : stale) std::ofstream(d / n) << "partial";
  for (const auto& n : kept) std::ofstream(d / n) << "partial";
  const CliRun r = facet("shade " + (d / "g.exr").string() + " --scene " + kScene + " -o " + (d / "o.exr").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("removed 2 temporary file(s)"), std::string::npos) << r.out;
  for (const auto& n : stale) EXPECT_FALSE(fs::exists(d / n)) << n;
  for (const auto& n : kept) EXPECT_TRUE(fs::exists(d / n)) << n;
}

TEST(BatchSafety, ConcurrentWritersOfOneNameGetTheirOwnTemporaries) {
  const fs::path d = fresh_dir("safety", "concurrent");
  std::vector<std::thread> writers;
  std::vector<std::string> seen(8);
  for (int k = 0; k < 8; ++k)
    writers.emplace_back([&, k] {
      write_atomically(d / "same.txt", [&](const fs::path& tmp) {
        seen[size_t(k)] = tmp.string();
        std::this_thread::sleep_for(std::chrono::milliseconds(20));  // all eight in flight at once
        std::ofstream(tmp) << k;
      });
    });
  for (auto& t : writers) t.join();
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(std::unique(seen.begin(), seen.end()), seen.end()) << "a temporary shared by two writers";
  EXPECT_EQ(temporaries_in(d), 0u);
  std::ifstream in(d / "same.txt");
  int v = -1;
  in >> v;
  EXPECT_GE(v, 0);  // one whole write won
}

// Starts facet with args (split on spaces), stdout and stderr to log.
pid_t spawn_facet(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> all = {FACET_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, FACET_BINARY, &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

int outputs_in(const fs::path& d, int frames) {
  int n = 0;
  for (int f = 1; f <= frames; ++f) n += fs::exists(d / frame_name("o", f));
  return n;
}

// 20 frames; a signal at a random moment; then the resume. Every output present is whole, and
// the resume shades exactly the frames without one.
void kill_and_resume(int sig, const std::string& name) {
  const fs::path d = fresh_dir("safety", name);
  const int frames = 20;
  for (int f = 1; f <= frames; ++f) fs::copy_file(kData + "material_row.exr", d / frame_name("g", f));
  const std::vector<std::string> args = {"shade", (d / "g.####.exr").string(), "--scene", kScene,
                                         "-o", (d / "o.####.exr").string(), "--jobs", "2"};
  // A first, uninterrupted frame gives the time per frame and warms the kernel cache.
  const CliRun warm = facet("shade " + (d / frame_name("g", 1)).string() + " --scene " + kScene + " -o " +
                            (d / "warm.exr").string());
  ASSERT_EQ(warm.status, 0) << warm.out;
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = spawn_facet(args, d / "full.log");
  int status = 0;
  waitpid(pid, &status, 0);
  const double full = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(d / "full.log");
  for (int f = 1; f <= frames; ++f) fs::remove(d / frame_name("o", f));

  // The signal follows the k-th finished output by a random part of one frame's time, so it
  // lands inside the batch however fast this machine runs it (a random moment of a timed first
  // batch can come after a faster second one has ended).
  std::random_device rd;
  const unsigned seed = rd();
  std::mt19937 rng(seed);
  const int k = std::uniform_int_distribution<int>(0, frames * 3 / 5)(rng);
  const double after = std::uniform_real_distribution<double>(0.0, 1.0)(rng) * full / frames;
  SCOPED_TRACE("signal " + std::to_string(sig) + " " + std::to_string(after) + " s after output " +
               std::to_string(k) + " of a " + std::to_string(full) + " s batch (seed " + std::to_string(seed) + ")");
  pid = spawn_facet(args, d / "killed.log");
  bool ended = false;
  while (!ended && outputs_in(d, frames) < k) {
    ended = waitpid(pid, &status, WNOHANG) == pid;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_FALSE(ended) << "the batch ended before its " << k << "-th output was seen";
  std::this_thread::sleep_for(std::chrono::duration<double>(after));
  kill(pid, sig);
  waitpid(pid, &status, 0);
  const std::string log = slurp(d / "killed.log");
  if (sig == SIGTERM && WIFSIGNALED(status)) {
    // The signal came before main() installed the handler: while the shared libraries load
    // (OpenImageIO's many; most of a second on a slow machine). Then nothing was started.
    EXPECT_EQ(WTERMSIG(status), SIGTERM);
    EXPECT_EQ(log, "") << "killed by SIGTERM after it had begun";
    for (int f = 1; f <= frames; ++f) EXPECT_FALSE(fs::exists(d / frame_name("o", f))) << frame_name("o", f);
  } else if (sig == SIGTERM) {
    ASSERT_TRUE(WIFEXITED(status)) << log;
    if (WEXITSTATUS(status) != 0) {  // 0: the signal came while the last frame was being shaded
      EXPECT_EQ(WEXITSTATUS(status), 143) << log;
      EXPECT_NE(log.find("interrupted by"), std::string::npos) << log;
    }
    EXPECT_EQ(temporaries_in(d), 0u) << "an orderly stop leaves no temporary";
  } else {
    EXPECT_TRUE(WIFSIGNALED(status)) << log;
  }
  int present = 0;
  for (int f = 1; f <= frames; ++f)
    if (fs::exists(d / frame_name("o", f))) {
      ++present;
      EXPECT_NO_THROW(read_exr(d / frame_name("o", f))) << frame_name("o", f) << " is not whole";
    }
  const CliRun r = facet("shade " + (d / "g.####.exr").string() + " --scene " + kScene + " -o " +
                         (d / "o.####.exr").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["skipped"], present);
  EXPECT_EQ(j["shaded"], frames - present);
  for (int f = 1; f <= frames; ++f) EXPECT_NO_THROW(read_exr(d / frame_name("o", f))) << f;
  EXPECT_EQ(temporaries_in(d), 0u) << "the resume removes what a killed process left";
}

int channel_of(const Image& img, const std::string& name) {
  for (size_t c = 0; c < img.channels.size(); ++c)
    if (img.channels[c] == name) return int(c);
  ADD_FAILURE() << "no channel " << name;
  return 0;
}

// Every pixel is counted once: shaded, background, or its reason; unknown ids per id; values
// beyond half's range are clamped and counted; --strict fails the frame and writes nothing.
TEST(BatchSafety, EveryPixelIsAccountedFor) {
  const fs::path d = fresh_dir("safety", "pixels");
  Image img = read_exr(kData + "material_row.exr");
  const size_t nc = img.channels.size(), n = size_t(img.width) * img.height;
  const int m = channel_of(img, "ViewLayer.IndexMA.X"), px = channel_of(img, "ViewLayer.Position.X");
  size_t expect_bg = 0, id7 = 0, id9 = 0, bad_pos = 0;
  for (size_t i = 0; i < n; ++i) {
    float* p = &img.pixels[i * nc];
    if (p[m] < 0.5f) {
      ++expect_bg;
      continue;
    }
    if (i % 11 == 0) p[m] = 7, ++id7;
    else if (i % 13 == 0) p[m] = 9, ++id9;
    else if (i % 17 == 0) p[px] = NAN, ++bad_pos;
  }
  write_exr(d / "g.exr", img);
  std::ifstream src(kScene);
  auto scene = nlohmann::json::parse(src);
  scene["lights"][0]["irradiance"] = 1e9;  // lit pixels beyond half's 65504
  std::ofstream(d / "bright.json") << scene.dump();
  const std::string base = "shade " + (d / "g.exr").string() + " -o " + (d / "o.exr").string();
  CliRun r = facet(base + " --scene " + (d / "bright.json").string() + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  auto f = nlohmann::json::parse(r.out)["frames"][0];
  const auto& pixels = f["pixels"];
  size_t total = 0;
  for (const auto& [k, v] : pixels.items()) total += v.get<size_t>();
  EXPECT_EQ(total, n);
  EXPECT_EQ(pixels["background"], expect_bg);
  EXPECT_EQ(pixels["unknown material"], id7 + id9);
  EXPECT_EQ(f["unknown_material_ids"]["7"], id7);
  EXPECT_EQ(f["unknown_material_ids"]["9"], id9);
  EXPECT_EQ(pixels["bad position"], bad_pos);
  EXPECT_GT(f["clamped_to_half"].get<size_t>(), 1000u);
  EXPECT_NE(f["message"].get<std::string>().find("material id 7, which the scene does not define"), std::string::npos);
  const Image out = read_exr(d / "o.exr");
  float peak = 0;
  for (float v : out.pixels) {
    ASSERT_TRUE(std::isfinite(v));
    peak = std::max(peak, v);
  }
  EXPECT_EQ(peak, 65504.0f);
  // The text report warns; --strict fails the frame and leaves no output.
  r = facet(base + " --scene " + (d / "bright.json").string() + " --force");
  EXPECT_NE(r.out.find("warning"), std::string::npos) << r.out;
  fs::remove(d / "o.exr");
  r = facet(base + " --scene " + (d / "bright.json").string() + " --strict");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("--strict: not written"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "o.exr"));
  // A clean frame passes --strict.
  r = facet("shade " + kData + "material_row.exr -o " + (d / "clean.exr").string() + " --scene " + kScene + " --strict");
  EXPECT_EQ(r.status, 0) << r.out;
}

// A frame whose declared size does not fit the budget is refused from its header, naming the
// file, the size and the flag; the rest of the batch goes on; a bad size is a flag error.
TEST(BatchSafety, FramesBeyondTheMemoryBudgetAreRefusedFromTheirHeader) {
  const fs::path d = fresh_dir("safety", "memory");
  fs::copy_file(kData + "material_row.exr", d / "g.exr");
  const std::string base = "shade " + (d / "g.exr").string() + " --scene " + kScene + " -o " + (d / "o.exr").string();
  CliRun r = facet(base + " --max-memory 1M");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("g.exr: declares 320x240 pixels"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(--max-memory)"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "o.exr"));
  r = facet_here(base + " --max-memory 64M");
  EXPECT_EQ(r.status, 0) << r.out;
  for (const char* bad : {"0", "-5G", "8X", "lots"}) {
    r = facet_here(base + " --force --max-memory " + bad);
    EXPECT_NE(r.status, 0) << bad;
    EXPECT_NE(r.out.find("--max-memory"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("expected a size"), std::string::npos) << r.out;
  }
}

// A 1 MB file whose header declares a huge image (its dataWindow and displayWindow patched) is
// refused from the header, before any plane is allocated: at 30000² with a budget, and at
// 100000² with the default budget (half the machine's memory, far below the 480 GB it needs).
TEST(BatchSafety, AHugeDeclaredSizeIsRefusedBeforeAllocation) {
  const fs::path d = fresh_dir("safety", "huge");
  std::ifstream in(kData + "material_row.exr", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto patched = [&](int32_t side) {
    std::string b = bytes;
    int found = 0;
    for (const std::string attr : {std::string("dataWindow\0box2i\0", 17), std::string("displayWindow\0box2i\0", 20)}) {
      const size_t at = b.find(attr);
      if (at == std::string::npos) continue;
      const int32_t box[4] = {0, 0, side - 1, side - 1};
      std::memcpy(&b[at + attr.size() + 4], box, sizeof box);  // after the attribute's size field
      ++found;
    }
    EXPECT_EQ(found, 2);
    return b;
  };
  for (const auto& [side, flag] : {std::pair<int32_t, std::string>{30000, " --max-memory 4G"}, {100000, ""}}) {
    const fs::path g = d / ("g" + std::to_string(side) + ".exr");
    std::ofstream(g, std::ios::binary) << patched(side);
    const auto t0 = std::chrono::steady_clock::now();
    const CliRun r = facet("shade " + g.string() + " --scene " + kScene + " -o " + (d / "o.exr").string() + flag);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_NE(r.status, 0);
    const std::string dims = std::to_string(side) + "x" + std::to_string(side);
    EXPECT_NE(r.out.find(g.string() + ": declares " + dims + " pixels"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(--max-memory)"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(d / "o.exr"));
    // Not a timing test: a read of the planes would take minutes, a refusal from the header
    // takes a program build.
    EXPECT_LT(seconds, 60.0) << r.out;
  }
}

// Mistakes a user makes on the way in get a message that names the thing, before any work.
TEST(BatchSafety, ClearMessagesForCommonMistakes) {
  const fs::path d = fresh_dir("safety", "messages");
  fs::copy_file(kData + "material_row.exr", d / "g.exr");
  std::ofstream(d / "file") << "x";
  const std::string cam = R"("camera": {"position": [0, 0, 1]}, "lights": [{"type": "point", "position": [0, 0, 1], "intensity": 1}])";
  std::ofstream(d / "dup.json") << "{" << cam << R"(, "materials": {"1": {"ndf": "ggx", "ndf": "beckmann"}}})";
  std::ofstream(d / "same_id.json") << "{" << cam << R"(, "materials": {"1": {"ndf": "ggx"}, "01": {"ndf": "beckmann"}}})";
  std::ofstream(d / "u16.json", std::ios::binary) << std::string("\xff\xfe{\0}\0", 6);
  struct Case {
    std::string args, expect;
  } cases[] = {
      {"frobnicate", "unknown subcommand 'frobnicate'; expected one of: devices, eval"},
      {"shade " + (d / "g.exr").string() + " --scene " + d.string() + " -o " + (d / "o.exr").string(),
       d.string() + ": is a folder, not a file"},
      {"shade " + (d / "g.exr").string() + " --scene " + kScene + " -o " + (d / "file/o.exr").string(),
       "output folder " + (d / "file").string() + " cannot be created"},
      {"integrate table --mu-size 4 --alpha-size 4 -o " + d.string() + "/", "is a folder; -o takes a file prefix"},
      {"integrate table --mu-size 4 --alpha-size 4 -o " + (d / "nowhere/t").string(), "does not exist"},
      {"shade " + (d / "g.exr").string() + " --scene " + (d / "dup.json").string() + " -o " + (d / "o.exr").string(),
       "dup.json: materials.1.ndf appears twice"},
      {"shade " + (d / "g.exr").string() + " --scene " + (d / "same_id.json").string() + " -o " + (d / "o.exr").string(),
       "is the same material id as materials.01 (1)"},
      {"shade " + (d / "g.exr").string() + " --scene " + (d / "u16.json").string() + " -o " + (d / "o.exr").string(),
       "u16.json: is UTF-16; save it as UTF-8"},
  };
  for (const auto& c : cases) {
    const CliRun r = &c == &cases[0] ? facet(c.args) : facet_here(c.args);
    EXPECT_NE(r.status, 0) << c.args;
    EXPECT_NE(r.out.find(c.expect), std::string::npos) << c.args << "\n" << r.out;
  }
}

// A material id stored as a UINT channel (OpenEXR's integer type) is read as its value, not as
// OpenImageIO's normalized float: the image matches the float-id G-buffer's.
TEST(BatchSafety, IntegerChannelsAreReadAsTheirValues) {
  const fs::path d = fresh_dir("safety", "uint");
  const Image img = read_exr(kData + "material_row.exr");
  const int m = channel_of(img, "ViewLayer.IndexMA.X");
  const size_t nc = img.channels.size(), n = size_t(img.width) * img.height;
  OIIO::ImageSpec spec(img.width, img.height, int(nc), OIIO::TypeDesc::FLOAT);
  spec.channelnames = img.channels;
  spec.channelformats.assign(nc, OIIO::TypeDesc::FLOAT);
  spec.channelformats[size_t(m)] = OIIO::TypeDesc::UINT;
  std::vector<uint32_t> native(n * nc);  // every channel 4 bytes: floats as their bits, the id as an integer
  for (size_t i = 0; i < n * nc; ++i) {
    if (i % nc == size_t(m)) native[i] = uint32_t(img.pixels[i]);
    else std::memcpy(&native[i], &img.pixels[i], 4);
  }
  const std::string path = (d / "uint_ids.exr").string();
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->open(path, spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UNKNOWN, native.data()));
  ASSERT_TRUE(out->close());
  auto in = OIIO::ImageInput::open(path);
  ASSERT_EQ(in->spec().channelformat(m), OIIO::TypeDesc::UINT);
  in.reset();
  for (const auto& [src, dst] : {std::pair{path, "a.exr"}, {kData + "material_row.exr", "b.exr"}}) {
    const CliRun r = facet("shade " + src + " --scene " + kScene + " -o " + (d / dst).string() + " --float");
    ASSERT_EQ(r.status, 0) << r.out;
  }
  const Image a = read_exr(d / "a.exr"), b = read_exr(d / "b.exr");
  double lit = 0;
  for (size_t i = 0; i < n; ++i) lit += b.pixels[4 * i + 3];
  EXPECT_GT(lit, 5000);
  EXPECT_EQ(a.pixels, b.pixels);
}

TEST(BatchSafety, SigtermStopsAtAFrameBoundaryAndTheResumeFinishes) { kill_and_resume(SIGTERM, "term"); }
TEST(BatchSafety, SigkillAtARandomMomentLosesNoFrame) { kill_and_resume(SIGKILL, "kill"); }

// An output that is one of the job's inputs other than the G-buffer (the scene, its environment
// map; eval's CSV of pairs) is refused before any work, and the input is left as it was.
TEST(BatchSafety, AnOutputThatIsAnotherInputIsRefused) {
  const fs::path d = fresh_dir("safety", "inputs");
  const std::string env = std::string(FACET_TEST_DATA) + "/blender_env/";
  for (const char* f : {"env_spheres.exr", "env_spheres.scene.json", "environment.exr"}) fs::copy_file(env + f, d / f);
  const auto map_size = fs::file_size(d / "environment.exr");
  const std::string run = "shade " + (d / "env_spheres.exr").string() + " --scene " + (d / "env_spheres.scene.json").string();
  CliRun r = facet_here(run + " -o " + (d / "environment.exr").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("environment.exr: is the environment map of this job"), std::string::npos) << r.out;
  EXPECT_EQ(fs::file_size(d / "environment.exr"), map_size);
  std::ofstream(d / "pairs.csv") << "wi_x,wi_y,wi_z,wo_x,wo_y,wo_z\n0,0,1,0,0,1\n";
  r = facet_here("eval --csv " + (d / "pairs.csv").string() + " -o " + (d / "pairs.csv").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("pairs.csv: is the CSV of pairs of this job"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace facet::test
