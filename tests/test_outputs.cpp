// The one writer (io/atomic_file.h) and what reads its files back: special files at an output
// path are written through or refused, never replaced; a link's target is written; an output
// that is an input is refused; a table's two files are replaced together; only a whole EXR counts
// as written (exr_pixels_intact); the prefiltered cache checks its records and keeps its size.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <set>
#include <regex>
#include <thread>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include "core/field_error.h"
#include "core/memory.h"
#include "environment/cache.h"
#include "environment/map.h"
#include "io/atomic_file.h"
#include "io/exr_header.h"
#include "io/exr_image.h"
#include "io/png_chunks.h"
#include "report/svg_plot.h"
#include "shade/scene.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;

namespace facet::test {
namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(Outputs, ACharacterDeviceIsWrittenThroughNotReplaced) {
  struct stat before {};
  ASSERT_EQ(::stat("/dev/null", &before), 0);
  write_text_atomically("/dev/null", "discarded\n");
  struct stat after {};
  ASSERT_EQ(::stat("/dev/null", &after), 0);
  EXPECT_TRUE(S_ISCHR(after.st_mode));
  EXPECT_EQ(before.st_rdev, after.st_rdev);
  EXPECT_TRUE(resolve_output("/dev/null").stream);
  EXPECT_TRUE(resolve_output("-").stream);
}

TEST(Outputs, AFifoGetsTheWholeFileAndStaysAFifo) {
  const fs::path d = fresh_dir("outputs", "fifo");
  const fs::path fifo = d / "pipe.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string text;
  for (int i = 0; i < 20000; ++i) text += std::to_string(i) + ",x\n";  // more than a pipe's buffer
  auto reader = std::async(std::launch::async, [&] { return slurp(fifo); });
  write_text_atomically(fifo, text);
  EXPECT_EQ(reader.get(), text);
  EXPECT_EQ(fs::symlink_status(fifo).type(), fs::file_type::fifo);
  for (const auto& e : fs::directory_iterator(d)) EXPECT_EQ(e.path(), fifo) << "a leftover: " << e.path();
}

TEST(Outputs, ALinkStaysALinkAndItsTargetIsWritten) {
  const fs::path d = fresh_dir("outputs", "link");
  fs::create_directories(d / "real");
  std::ofstream(d / "real" / "t.csv") << "old\n";
  fs::create_symlink("real/t.csv", d / "link.csv");  // relative, resolved against the link's folder
  write_text_atomically(d / "link.csv", "new\n");
  EXPECT_TRUE(fs::is_symlink(d / "link.csv"));
  EXPECT_EQ(slurp(d / "real" / "t.csv"), "new\n");
  fs::create_symlink("real/fresh.csv", d / "dangling.csv");  // a link to a file not there yet
  write_text_atomically(d / "dangling.csv", "made\n");
  EXPECT_TRUE(fs::is_symlink(d / "dangling.csv"));
  EXPECT_EQ(slurp(d / "real" / "fresh.csv"), "made\n");
  fs::create_symlink("loop.csv", d / "loop.csv");
  EXPECT_NE(error_of([&] { write_text_atomically(d / "loop.csv", "x"); }).find("too many levels of symbolic links"),
            std::string::npos);
}

TEST(Outputs, AFolderIsRefusedByName) {
  const fs::path d = fresh_dir("outputs", "folder");
  fs::create_directories(d / "out.exr");
  const std::string e = error_of([&] { write_text_atomically(d / "out.exr", "x"); });
  EXPECT_NE(e.find((d / "out.exr").string() + ": is a folder"), std::string::npos) << e;
  EXPECT_TRUE(fs::is_directory(d / "out.exr"));
}

TEST(Outputs, AnOutputThatIsAnInputIsRefused) {
  const fs::path d = fresh_dir("outputs", "inputs");
  std::ofstream(d / "sky.exr") << "map";
  fs::create_symlink("sky.exr", d / "alias.exr");
  const std::string e = error_of([&] {
    refuse_inputs_as_outputs({d / "new.exr", d / "alias.exr"}, {{d / "scene.json", "the scene"}, {d / "sky.exr", "the environment map"}});
  });
  EXPECT_EQ(e, (d / "alias.exr").string() + ": is the environment map of this job (" + (d / "sky.exr").string() +
                   "); name another output");
  EXPECT_EQ(slurp(d / "sky.exr"), "map");
}

TEST(Outputs, ATablesFilesAreReplacedTogetherOrNotAtAll) {
  const fs::path d = fresh_dir("outputs", "together");
  std::ofstream(d / "t.csv") << "old csv";
  std::ofstream(d / "t.txt") << "old txt";
  const std::string e = error_of([&] {
    write_together({d / "t.csv", d / "t.txt"}, [&](const std::vector<fs::path>& tmps) {
      write_text_to(tmps[0], "new csv", d / "t.csv");
      throw std::runtime_error("the second writer failed");
    });
  });
  EXPECT_EQ(e, "the second writer failed");
  EXPECT_EQ(slurp(d / "t.csv"), "old csv");
  EXPECT_EQ(slurp(d / "t.txt"), "old txt");
  write_together({d / "t.csv", d / "t.txt"}, [&](const std::vector<fs::path>& tmps) {
    write_text_to(tmps[0], "new csv", d / "t.csv");
    write_text_to(tmps[1], "new txt", d / "t.txt");
  });
  EXPECT_EQ(slurp(d / "t.csv"), "new csv");
  EXPECT_EQ(slurp(d / "t.txt"), "new txt");
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(d)) files += entry.is_regular_file();
  EXPECT_EQ(files, 2u) << "no temporary or backup is left";
}

TEST(Outputs, ImagesAreOpenExrOrRefused) {
  const fs::path d = fresh_dir("outputs", "names");
  Image img;
  img.width = 2, img.height = 1, img.channels = {"R", "G", "B"}, img.pixels = {0.5f, 2, 3, 4, 5, 6};
  const std::string e = error_of([&] { write_exr(d / "x.png", img); });
  EXPECT_NE(e.find("x.png: facet writes images as OpenEXR"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(d / "x.png"));
  write_exr(d / "X.EXR", img);
  EXPECT_EQ(read_exr(d / "X.EXR").pixels, img.pixels);
}

TEST(Outputs, OnlyAWholeExrIsIntact) {
  const fs::path d = fresh_dir("outputs", "intact");
  Image img;
  // Channels out of name order (as the AOVs are): OpenEXR keeps them sorted, a reader may too.
  img.width = 64, img.height = 48, img.channels = {"R", "G", "B", "A", "specular.R", "D.X"};
  for (int i = 0; i < 64 * 48 * 6; ++i) img.pixels.push_back(float(i % 977) * 0.37f + (i % 7 == 0 ? 1e-6f : 0.0f));
  for (bool half : {false, true})
    for (const char* compression : {"zip", "none"}) {
      const fs::path p = d / fmt::format("f-{}-{}.exr", half, compression);
      write_exr(p, img, {half, compression});
      EXPECT_TRUE(exr_pixels_intact(p)) << p;
      const std::string whole = slurp(p);
      // Truncated after the header; then 64 bytes of pixel data overwritten.
      std::ofstream(p, std::ios::binary | std::ios::trunc) << whole.substr(0, whole.size() / 3);
      EXPECT_FALSE(exr_pixels_intact(p)) << p << " truncated";
      std::string damaged = whole;
      for (size_t i = damaged.size() - 200; i < damaged.size() - 136; ++i) damaged[i] = char(damaged[i] ^ 0x5a);
      std::ofstream(p, std::ios::binary | std::ios::trunc) << damaged;
      EXPECT_FALSE(exr_pixels_intact(p)) << p << " overwritten";
    }
  EXPECT_FALSE(exr_pixels_intact(d / "none.exr"));
}

TEST(Outputs, TheDataAndDisplayWindowsAreWrittenBack) {
  const fs::path d = fresh_dir("outputs", "window");
  Image img;
  img.width = 3, img.height = 2, img.channels = {"R", "G", "B"}, img.pixels.assign(18, 0.25f);
  img.window = {10, 20, 0, 0, 64, 48};
  write_exr(d / "w.exr", img);
  const Image back = read_exr(d / "w.exr");
  EXPECT_TRUE(back.window == img.window);
  EXPECT_EQ(back.width, 3);
}

// The fuzzer's find: a 90-byte file whose string attribute declares 1.85 GB took 2.2 GB inside
// OpenEXR before it failed. Refused by the header walk, naming the attribute, before OpenEXR.
TEST(Inputs, AnExrHeaderThatDeclaresMoreThanTheFileHoldsIsRefused) {
  const fs::path hostile = fs::path(FACET_TEST_DATA) / "hostile/attribute_of_1.8GB.exr";
  EXPECT_NE(exr_header_problem(hostile).find("declares 1853383982 bytes where 53 remain"), std::string::npos)
      << exr_header_problem(hostile);
  try {
    read_exr(hostile);
    ADD_FAILURE() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("attribute_of_1.8GB.exr: cannot read: header attribute"), std::string::npos)
        << e.what();
  }
  // A data window of 2^30 scanlines in a 400-byte file: an offset table of 8 GB.
  const fs::path d = fresh_dir("outputs", "header");
  Image img;
  img.width = 4, img.height = 2, img.channels = {"R"}, img.pixels.assign(8, 1.0f);
  write_exr(d / "small.exr", img, {false, "none"});
  std::string bytes = slurp(d / "small.exr");
  const std::string key("dataWindow\0box2i\0", 17);
  const size_t at = bytes.find(key);
  ASSERT_NE(at, std::string::npos);
  const int32_t y_max = 1 << 30;
  std::memcpy(&bytes[at + key.size() + 4 + 12], &y_max, 4);  // after the size: xMin, yMin, xMax, yMax
  std::ofstream(d / "tall.exr", std::ios::binary) << bytes;
  EXPECT_NE(exr_header_problem(d / "tall.exr").find("declare at least 1073741825 chunks"), std::string::npos)
      << exr_header_problem(d / "tall.exr");
}

// G-buffers, pass files and facet's outputs are read as OpenEXR only, by that plugin (not every
// plugin of OpenImageIO in turn): a PNG under an .exr name is refused as what it is.
// The map fuzzer's 355-byte PNG: a text chunk whose length field declares 1.8 GB, which libpng
// allocated (2.1 GB) before reading it. Refused from the chunk walk; a whole PNG passes it.
TEST(Inputs, APngChunkThatDeclaresMoreThanTheFileHoldsIsRefused) {
  const fs::path hostile = fs::path(FACET_TEST_DATA) / "hostile/text_chunk_of_1.8GB.png";
  EXPECT_NE(png_chunks_problem(hostile).find("PNG chunk 'tEXt' declares 1814048045 bytes where"), std::string::npos)
      << png_chunks_problem(hostile);
  EnvironmentSpec spec;
  spec.map = hostile;
  try {
    load_environment(spec);
    ADD_FAILURE() << "loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("text_chunk_of_1.8GB.png: cannot read: PNG chunk 'tEXt' declares"),
              std::string::npos)
        << e.what();
  }
  const fs::path d = fresh_dir("outputs", "png");
  Image img;
  img.width = 8, img.height = 4, img.channels = {"R", "G", "B"}, img.pixels.assign(96, 0.5f);
  write_preview(d / "whole.png", img);
  EXPECT_EQ(png_chunks_problem(d / "whole.png"), "");
}

// The map fuzzer's 703-byte EXR: a ZIP part 16.7M pixels wide, whose decompressor OpenEXR
// allocated (over 2 GB) when it opened the file. Refused by name within the reader's budget.
TEST(Inputs, AnExrChunkOverTheMemoryBudgetIsRefusedBeforeOpenExrAllocatesIt) {
  const fs::path hostile = fs::path(FACET_TEST_DATA) / "hostile/exr_16.7M_pixels_wide.exr";
  const std::string problem = exr_header_problem(hostile, size_t(256) << 20);
  EXPECT_NE(problem.find("part 0 declares chunks that decode to 1.99 GB each"), std::string::npos) << problem;
  EXPECT_EQ(exr_header_problem(hostile, size_t(4) << 30), "") << "a chunk within the budget is OpenEXR's to read";
  EnvironmentSpec spec;
  spec.map = hostile;
  try {
    load_environment(spec, size_t(256) << 20);
    ADD_FAILURE() << "loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("exr_16.7M_pixels_wide.exr: cannot read: part 0 declares chunks"),
              std::string::npos)
        << e.what();
  }
}

TEST(Inputs, AnImageThatIsNotOpenExrIsRefusedAsSuch) {
  const fs::path d = fresh_dir("outputs", "not-exr");
  Image img;
  img.width = 4, img.height = 2, img.channels = {"R", "G", "B"}, img.pixels.assign(24, 0.5f);
  write_preview(d / "x.png", img);
  fs::rename(d / "x.png", d / "x.exr");
  try {
    read_exr(d / "x.exr");
    ADD_FAILURE() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("x.exr: cannot read: not an OpenEXR file"), std::string::npos) << e.what();
  }
}

// Every EXR the tests read, facet's own outputs in each compression, a tiled and a multi-part
// file: none is refused.
TEST(Inputs, TheHeaderWalkPassesWholeFiles) {
  for (const auto& e : fs::recursive_directory_iterator(FACET_TEST_DATA))
    if (e.path().extension() == ".exr" && e.path().parent_path().filename() != "hostile")
      EXPECT_EQ(exr_header_problem(e.path()), "") << e.path();
  const fs::path d = fresh_dir("outputs", "whole");
  Image img;
  img.width = 37, img.height = 29, img.channels = {"R", "G", "B"};
  for (int i = 0; i < 37 * 29 * 3; ++i) img.pixels.push_back(float(i % 13));
  for (const char* c : {"none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"}) {
    write_exr(d / fmt::format("{}.exr", c), img, {true, c});
    EXPECT_EQ(exr_header_problem(d / fmt::format("{}.exr", c)), "") << c;
  }
  OIIO::ImageSpec tiled(37, 29, 3, OIIO::TypeDesc::FLOAT);
  tiled.tile_width = tiled.tile_height = 16;
  auto out = OIIO::ImageOutput::create("exr");
  ASSERT_TRUE(out->open((d / "tiled.exr").string(), tiled) && out->write_image(OIIO::TypeDesc::FLOAT, img.pixels.data()) &&
              out->close());
  EXPECT_EQ(exr_header_problem(d / "tiled.exr"), "");
  OIIO::ImageSpec parts[2] = {OIIO::ImageSpec(37, 29, 3, OIIO::TypeDesc::FLOAT), OIIO::ImageSpec(37, 29, 3, OIIO::TypeDesc::FLOAT)};
  parts[0].attribute("name", "a"), parts[1].attribute("name", "b");
  out = OIIO::ImageOutput::create("exr");
  ASSERT_TRUE(out->open((d / "parts.exr").string(), 2, parts));
  for (int k = 0; k < 2; ++k) {
    if (k) ASSERT_TRUE(out->open((d / "parts.exr").string(), parts[k], OIIO::ImageOutput::AppendSubimage));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, img.pixels.data()));
  }
  ASSERT_TRUE(out->close());
  EXPECT_EQ(exr_header_problem(d / "parts.exr"), "");
  EXPECT_EQ(read_exr(d / "parts.exr").width, 37);
}

class CacheDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir("outputs", ::testing::UnitTest::GetInstance()->current_test_info()->name());
    setenv("FACET_CACHE_DIR", dir_.c_str(), 1);
    unsetenv("FACET_CACHE_MAX");
  }
  void TearDown() override { unsetenv("FACET_CACHE_DIR"), unsetenv("FACET_CACHE_MAX"); }
  fs::path dir_;
};

LevelImage two_levels() {
  LevelImage img;
  img.width = {8, 4};
  img.offset = {0, level_texels(8)};
  img.rgb.resize((level_texels(8) + level_texels(4)) * 3);
  for (size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = 0.001f * float(i);
  return img;
}

TEST_F(CacheDir, ARecordReadsBackAsWritten) {
  const fs::path p = cache_file("record");
  write_cached(p, two_levels());
  LevelImage back;
  ASSERT_TRUE(read_cached(p, back));
  EXPECT_EQ(back.rgb, two_levels().rgb);
  EXPECT_EQ(back.offset, two_levels().offset);
}

TEST_F(CacheDir, ADamagedRecordIsRemovedNotUsed) {
  const fs::path p = cache_file("damaged");
  write_cached(p, two_levels());
  std::string bytes = slurp(p);
  // Overwritten data: the checksum fails.
  bytes[bytes.size() - 7] ^= 0x21;
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
  LevelImage back;
  EXPECT_FALSE(read_cached(p, back));
  EXPECT_FALSE(fs::exists(p));
  EXPECT_TRUE(back.rgb.empty());
  // A small file whose header declares 2^30 floats: refused from its length, before any allocation.
  write_cached(p, two_levels());
  bytes = slurp(p);
  const uint64_t huge = uint64_t(1) << 30;
  std::memcpy(&bytes[8 + 4 + 2 * 4], &huge, 8);
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes.substr(0, 1024);
  EXPECT_FALSE(read_cached(p, back));
  EXPECT_FALSE(fs::exists(p));
}

TEST_F(CacheDir, TheLeastRecentlyUsedRecordsGoFirstBeyondTheLimit) {
  const LevelImage img = two_levels();
  const fs::path a = cache_file("a"), b = cache_file("b"), c = cache_file("c");
  write_cached(a, img);
  const uintmax_t size = fs::file_size(a);
  setenv("FACET_CACHE_MAX", std::to_string(2 * size + size / 2).c_str(), 1);  // room for two
  write_cached(b, img);
  fs::last_write_time(a, fs::file_time_type::clock::now() - std::chrono::hours(2));
  fs::last_write_time(b, fs::file_time_type::clock::now() - std::chrono::hours(3));
  LevelImage back;
  ASSERT_TRUE(read_cached(a, back));  // used now: b is the least recently used
  write_cached(c, img);
  EXPECT_TRUE(fs::exists(a));
  EXPECT_FALSE(fs::exists(b));
  EXPECT_TRUE(fs::exists(c));
}

TEST(Parsers, SixtyFiveThousandMaterialsParseInLinearTime) {
  std::string text = R"({"camera": {"position": [0, 0, 5]}, "lights": [{"type": "directional", "direction": [0, 0, 1],
                          "irradiance": [1, 1, 1]}], "materials": {)";
  for (int id = 1; id <= 65535; ++id)
    text += fmt::format("{}\"{}\": {{\"ndf\": \"ggx\", \"alpha\": 0.5}}", id == 1 ? "" : ", ", id);
  text += "}}";
  const auto t0 = std::chrono::steady_clock::now();
  const Scene s = parse_scene(text, "big.json");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(s.materials.size(), 65535u);
  EXPECT_LT(seconds, 10.0) << "quadratic again? (76 s before the fix)";
  // A key twice is still found, in any object.
  const std::string e = error_of([&] { parse_scene(R"({"camera": {"position": [0,0,1], "position": [0,0,2]}})", "dup.json"); });
  EXPECT_EQ(e, "dup.json: camera.position appears twice; each key may be given once");
}

TEST(Parsers, MemorySizesAreWholeBytes) {
  EXPECT_EQ(parse_memory_size("1", "--max-memory"), 1u);
  EXPECT_EQ(parse_memory_size("1.5K", "--max-memory"), 1536u);
  EXPECT_EQ(parse_memory_size("8G", "--max-memory"), size_t(8) << 30);
  const std::string e = error_of([] { parse_memory_size("1.5", "--max-memory"); });
  EXPECT_NE(e.find("expected a whole number of bytes"), std::string::npos) << e;
}

// An 8-bit map holds display values: mid-grey (128) is 0.216 of white in linear light, not 0.50.
TEST(EnvironmentMaps, EightBitMapsAreLinearized) {
  const fs::path d = fresh_dir("outputs", "png-map");
  const fs::path png = d / "grey.png";
  std::vector<unsigned char> px(8 * 4 * 3, 128);
  auto out = OIIO::ImageOutput::create(png.string());
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(png.string(), OIIO::ImageSpec(8, 4, 3, OIIO::TypeDesc::UINT8)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
  out->close();
  EnvironmentSpec spec;
  spec.map = png;
  const EnvironmentMap map = load_environment(spec);
  const double want = std::pow((128 / 255.0 + 0.055) / 1.055, 2.4);  // the sRGB transfer function
  for (float v : map.rgb) ASSERT_NEAR(v, want, 2e-3);
  // A linear EXR is taken as it is.
  Image img;
  img.width = 8, img.height = 4, img.channels = {"R", "G", "B"}, img.pixels.assign(8 * 4 * 3, 0.5f);
  write_exr(d / "grey.exr", img);
  spec.map = d / "grey.exr";
  for (float v : load_environment(spec).rgb) ASSERT_EQ(v, 0.5f);
}

// The reports' plots: every series in a colour of its own and a marker at each of its points, so
// that a series of one point shows and eleven estimators are told apart (the palette holds ten).
TEST(Outputs, PlotSeriesHaveTheirOwnColourAndMarkers) {
  for (size_t n : {3, 11, 14}) {
    std::vector<Series> series;
    for (size_t k = 0; k < n; ++k)
      series.push_back({fmt::format("s{}", k), k == 0 ? std::vector<double>{1e-3} : std::vector<double>{1e-3, 1e-2},
                        k == 0 ? std::vector<double>{0.5} : std::vector<double>{0.1 * double(k + 1), 0.05}});
    const std::string svg = svg_plot({"t", "x", "y", true, true}, series);
    // The legend's line per series carries its colour: n distinct ones.
    std::set<std::string> colours;
    const std::regex legend(R"re(<line x1="[0-9.]+" y1="[0-9.]+" x2="[0-9.]+" y2="[0-9.]+" stroke="([^"]+)" stroke-width="2"/>)re");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), legend); it != std::sregex_iterator(); ++it)
      colours.insert((*it)[1].str());
    EXPECT_EQ(colours.size(), n) << svg;
    // A marker at each point and one in the legend: 1 + 2 (n − 1) + n; twelve kinds (six shapes,
    // filled and hollow), so the first twelve series differ by marker alone.
    const std::regex mark(R"re(class="marker-([0-9]+)")re");
    size_t marks = 0;
    std::set<std::string> kinds;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), mark); it != std::sregex_iterator(); ++it)
      ++marks, kinds.insert((*it)[1].str());
    EXPECT_EQ(marks, 1 + 2 * (n - 1) + n) << svg;
    EXPECT_EQ(kinds.size(), std::min<size_t>(n, 12)) << svg;
  }
}

}  // namespace
}  // namespace facet::test
