// facet shade and facet demo end to end: outputs, metadata, resumable batches, shards, and each
// kind of bad input the batch must report while it goes on with the rest.
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <functional>
#include <iterator>
#include <thread>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/exr_image.h"
#include "support/cli_run.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;

namespace facet::test {
namespace {

const std::string kData = std::string(FACET_TEST_DATA) + "/blender/";

std::string fmt_frame(int f) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "gbuf.%04d.exr", f);
  return buf;
}

fs::path fresh_dir(const std::string& name) { return facet::test::fresh_dir("batch", name); }

// A copy of the Blender G-buffer with some channel values replaced.
void write_modified(const fs::path& path, const std::function<void(Image&)>& edit) {
  Image img = read_exr(kData + "material_row.exr");
  edit(img);
  write_exr(path, img);
}

int channel(const Image& img, const std::string& name) {
  for (size_t c = 0; c < img.channels.size(); ++c)
    if (img.channels[c] == name) return int(c);
  return -1;
}

TEST(Batch, DemoWritesEverything) {
  const fs::path d = fresh_dir("demo");
  const CliRun r = facet("demo --size 160x90 -o " + d.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"demo_gbuffer.exr", "demo_scene.json", "demo_shaded.exr", "demo_shaded.png"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  const Image img = read_exr(d / "demo_shaded.exr");
  EXPECT_EQ(img.channels, (std::vector<std::string>{"R", "G", "B", "A"}));
  double lit = 0;
  for (size_t i = 0; i < size_t(img.width) * img.height; ++i) lit += img.pixels[4 * i + 3];
  EXPECT_GT(lit, 0.5 * img.width * img.height);  // spheres and the plane cover most of the frame
}

TEST(Batch, ShadesASequenceWithMetadataAndResumes) {
  const fs::path d = fresh_dir("seq");
  for (int f = 1; f <= 3; ++f) fs::copy_file(kData + "material_row.exr", d / fmt_frame(f));
  const std::string scene = kData + "material_row.scene.json";
  const std::string args = "shade " + (d / "gbuf.####.exr").string() + " --scene " + scene + " -o " +
                           (d / "out.####.exr").string() + " --json";
  CliRun r = facet(args);
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["shaded"], 3);
  auto in = OIIO::ImageInput::open((d / "out.0002.exr").string());
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.format, OIIO::TypeDesc::HALF);
  EXPECT_EQ(spec.nchannels, 4);
  EXPECT_EQ(spec.get_string_attribute("facet:version"), FACET_VERSION);
  EXPECT_EQ(spec.get_string_attribute("facet:scene_hash").substr(0, 8), "fnv1a64:");
  EXPECT_NE(spec.get_string_attribute("facet:kernel_variant").find("shade.cl"), std::string::npos);
  in.reset();
  // Again: every output is newer than its inputs, so nothing is redone.
  r = facet(args);
  ASSERT_EQ(r.status, 0) << r.out;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["shaded"], 0);
  EXPECT_EQ(j["skipped"], 3);
  r = facet(args + " --force");
  EXPECT_EQ(nlohmann::json::parse(r.out)["shaded"], 3);
  // Shards split the sequence.
  r = facet(args + " --force --shard 1/2");
  j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["frames"].size(), 1u);
  EXPECT_NE(j["frames"][0]["input"].get<std::string>().find("0002"), std::string::npos);
  EXPECT_NE(facet(args + " --shard 2/2").status, 0);
}

TEST(Batch, BadFramesAreReportedAndTheRestGoesOn) {
  const fs::path d = fresh_dir("bad");
  const std::string scene = kData + "material_row.scene.json";
  fs::copy_file(kData + "material_row.exr", d / "a_good.exr");
  {  // truncated EXR
    std::ifstream src(kData + "material_row.exr", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(src)), std::istreambuf_iterator<char>());
    std::ofstream(d / "b_truncated.exr", std::ios::binary) << bytes.substr(0, bytes.size() / 3);
  }
  std::ofstream(d / "c_not_an_exr.exr") << "hello";
  write_modified(d / "d_no_normals.exr", [](Image& img) {
    for (auto& c : img.channels)
      if (c.rfind("ViewLayer.Normal.", 0) == 0) c = "Other" + c.substr(9);
  });
  const CliRun r = facet("shade " + d.string() + " --scene " + scene + " -o " + (d / "out").string() + " --json");
  EXPECT_NE(r.status, 0) << "some frames failed: the exit status must say so";
  // stdout carries the JSON; the error summary goes to stderr (merged into r.out here).
  const auto j = nlohmann::json::parse(r.out.substr(r.out.find('{'), r.out.rfind('}') - r.out.find('{') + 1));
  EXPECT_EQ(j["shaded"], 1);
  EXPECT_EQ(j["failed"], 3);
  for (const auto& f : j["frames"]) {
    const std::string in = f["input"], msg = f["message"];
    if (in.find("a_good") != std::string::npos) EXPECT_EQ(f["status"], "shaded");
    if (in.find("d_no_normals") != std::string::npos) {
      EXPECT_NE(msg.find("ViewLayer.Normal.X"), std::string::npos) << msg;  // what the preset expects
      EXPECT_NE(msg.find("ViewLayer.Position.X"), std::string::npos) << msg;  // and what was found
    }
    if (f["status"] == "failed") EXPECT_NE(msg.find(in), std::string::npos) << "the message names the file: " << msg;
  }
  EXPECT_TRUE(fs::exists(d / "out" / "a_good.shaded.exr"));
  EXPECT_FALSE(fs::exists(d / "out" / "b_truncated.shaded.exr"));
  for (const auto& e : fs::directory_iterator(d / "out"))
    EXPECT_EQ(e.path().filename().string().find(".facet-tmp"), std::string::npos) << "no half-written file";
}

TEST(Batch, BadPixelValuesAreCountedNeverWritten) {
  const fs::path d = fresh_dir("nan");
  write_modified(d / "g.exr", [](Image& img) {
    const int nx = channel(img, "ViewLayer.Normal.X"), r = channel(img, "ViewLayer.roughness.X");
    const int m = channel(img, "ViewLayer.IndexMA.X"), dc = channel(img, "ViewLayer.DiffCol.G");
    const int sc = channel(img, "ViewLayer.GlossCol.B");
    size_t edited = 0;
    for (size_t i = 0; i < size_t(img.width) * img.height && edited < 500; ++i)
      if (img.pixels[i * img.channels.size() + m] > 0.5f) {
        float* px = &img.pixels[i * img.channels.size()];
        switch (edited++ % 5) {
        case 0: px[nx] = NAN; break;
        case 1: px[r] = -0.5f; break;
        case 2: px[r] = 1e30f; break;  // α = r² would overflow float
        case 3: px[dc] = NAN; break;
        default: px[sc] = -1.0f;
        }
      }
  });
  const CliRun r = facet("shade " + (d / "g.exr").string() + " --scene " + kData + "material_row.scene.json -o " +
                      (d / "o.exr").string() + " --float --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"][0]["bad_normals"], 100);
  EXPECT_EQ(j["frames"][0]["bad_values"], 400);
  const Image out = read_exr(d / "o.exr");
  for (float v : out.pixels) ASSERT_TRUE(std::isfinite(v));
}

TEST(Batch, MultiPartInputAovsAndSceneOutputOptions) {
  const fs::path d = fresh_dir("multipart");
  const Image full = read_exr(kData + "material_row.exr");
  // Two parts: the geometry channels in one, everything else in the other.
  std::vector<std::string> geo, rest;
  for (const auto& c : full.channels)
    (c.find("Normal") != std::string::npos || c.find("Position") != std::string::npos ? geo : rest).push_back(c);
  auto part = [&](const std::vector<std::string>& names) {
    std::vector<float> px;
    for (size_t i = 0; i < size_t(full.width) * full.height; ++i)
      for (const auto& n : names) px.push_back(full.pixels[i * full.channels.size() + channel(full, n)]);
    return px;
  };
  {
    const std::string path = (d / "two_parts.exr").string();
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    OIIO::ImageSpec specs[2] = {OIIO::ImageSpec(full.width, full.height, int(geo.size()), OIIO::TypeDesc::FLOAT),
                                OIIO::ImageSpec(full.width, full.height, int(rest.size()), OIIO::TypeDesc::FLOAT)};
    specs[0].channelnames = geo, specs[1].channelnames = rest;
    specs[0].attribute("oiio:subimagename", "geometry");
    specs[1].attribute("oiio:subimagename", "passes");
    ASSERT_TRUE(out->open(path, 2, specs));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, part(geo).data()));
    ASSERT_TRUE(out->open(path, specs[1], OIIO::ImageOutput::AppendSubimage));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, part(rest).data()));
    ASSERT_TRUE(out->close());
  }
  std::ifstream src(kData + "material_row.scene.json");
  auto scene = nlohmann::json::parse(src);
  scene["output"] = {{"float", true}, {"aov", true}, {"compression", "piz"}};
  std::ofstream(d / "scene.json") << scene.dump(2);
  CliRun r = facet("shade " + (d / "two_parts.exr").string() + " --scene " + (d / "scene.json").string() + " -o " +
                   (d / "a.exr").string());
  ASSERT_EQ(r.status, 0) << r.out;
  r = facet("shade " + kData + "material_row.exr --scene " + (d / "scene.json").string() + " -o " + (d / "b.exr").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const Image a = read_exr(d / "a.exr"), b = read_exr(d / "b.exr");
  EXPECT_EQ(a.channels.size(), 13u);  // RGBA + diffuse, specular, D, G, F
  EXPECT_NE(std::find(a.channels.begin(), a.channels.end(), "specular.R"), a.channels.end());
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  EXPECT_EQ(a.pixels, b.pixels) << "a multi-part file shades exactly like the single-part one";
  auto in = OIIO::ImageInput::open((d / "a.exr").string());
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT);
  EXPECT_EQ(in->spec().get_string_attribute("compression"), "piz");
}

TEST(Batch, PerPassFilesMustMatchInSize) {
  const fs::path d = fresh_dir("passes");
  const Image full = read_exr(kData + "material_row.exr");
  auto pass = [&](const std::string& prefix, const fs::path& path, int w) {
    Image p;
    p.width = w, p.height = full.height;
    for (size_t c = 0; c < full.channels.size(); ++c)
      if (full.channels[c].rfind(prefix, 0) == 0) p.channels.push_back(full.channels[c]);
    for (int y = 0; y < p.height; ++y)
      for (int x = 0; x < w; ++x)
        for (const auto& name : p.channels)
          p.pixels.push_back(full.pixels[(size_t(y) * full.width + x) * full.channels.size() + channel(full, name)]);
    write_exr(path, p);
  };
  pass("ViewLayer.Normal", d / "n.exr", full.width);
  pass("ViewLayer.Position", d / "p.exr", full.width);
  pass("ViewLayer.Position", d / "p_small.exr", full.width / 2);
  const std::string scene = " --scene " + kData + "material_row.scene.json";
  CliRun r = facet("shade " + (d / "n.exr").string() + "+" + (d / "p.exr").string() + scene + " -o " + (d / "o.exr").string());
  EXPECT_EQ(r.status, 0) << r.out;
  r = facet("shade " + (d / "n.exr").string() + "+" + (d / "p_small.exr").string() + scene + " -o " +
            (d / "o2.exr").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("must match in size"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "o2.exr"));
}

}  // namespace
}  // namespace facet::test
