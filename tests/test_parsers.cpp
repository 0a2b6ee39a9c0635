// Parsers against malformed-but-plausible input: text encodings, other separators, quoted and
// empty fields, names holding the separator characters ('+', '#', ','), patterns with two runs
// of #s, empty flag values. Each case is either read as meant or rejected with a message that
// names the file, line or flag.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "io/csv_pairs.h"
#include "batch/pipeline.h"
#include "support/cli_run.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;

namespace facet::test {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_pairs_csv(text, "p.csv");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Parsers, CsvPairsInTheFormsSpreadsheetsWrite) {
  const std::string pair = "0,0,1,0.6,0,0.8\n";
  struct Case {
    const char* what;
    std::string text;
  } readable[] = {
      {"UTF-8 BOM before a header", "\xef\xbb\xbfwi_x,wi_y,wi_z,wo_x,wo_y,wo_z\n" + pair},
      {"UTF-8 BOM before a pair", "\xef\xbb\xbf" + pair},
      {"CRLF line ends", "0,0,1,0.6,0,0.8\r\n"},
      {"quoted fields", "\"0\",\"0\",\"1\",\"0.6\",\"0\",\"0.8\"\n"},
      {"blanks around fields", " 0 , 0 ,1, 0.6,0 , 0.8 \n"},
  };
  for (const auto& c : readable) {
    const Directions d = parse_pairs_csv(c.text, "p.csv");
    ASSERT_EQ(d.size(), 1u) << c.what;
    EXPECT_EQ(d.lz[0], 1.0) << c.what;
    EXPECT_DOUBLE_EQ(d.vx[0], 0.6) << c.what;
  }
}

TEST(Parsers, CsvPairsThatMeanSomethingElseAreRejectedByLine) {
  struct Case {
    std::string text, expect;
  } cases[] = {
      {"0;0;1;0.6;0;0.8\n", "p.csv:1: expected 6 comma-separated numbers wi_x,wi_y,wi_z,wo_x,wo_y,wo_z, got 1 field (';' separates them? use ',')"},
      {"0\t0\t1\t0.6\t0\t0.8\n", "got 1 field ('\\t' separates them? use ',')"},
      {"a;b;c\n0;0;1;0;0;1\n", "p.csv:1: expected 6 comma-separated numbers"},
      {"0,5;0;1;0;0;1\n", "p.csv:1: expected 6 comma-separated numbers"},  // decimal commas
      {"0,0,1,0.6,0,0.8,\n", "got 7 fields"},
      {"0,,1,0.6,0,0.8\n", "p.csv:1: field 2 '' is not a number"},
      {"0,0,1\xc3\xa9,0.6,0,0.8\n", "field 3 '1\\xc3\\xa9' is not a number"},
      {"wi_x,wi_y,wi_z,wo_x,wo_y,wo_z\nwi_x,wi_y,wi_z,wo_x,wo_y,wo_z\n", "p.csv:2: field 1 'wi_x' is not a number"},
      {"0,nan,1,0.6,0,0.8\n", "p.csv:1: wi (0, nan, 1) is invalid"},
      {"0,0,1,0,0,1e400\n", "p.csv:1: wo (0, 0, inf) is invalid"},  // beyond double
      {std::string("\xff\xfe" "0\0,\0", 6), "p.csv: is UTF-16; save it as UTF-8"},
      {std::string("0,0,1\0,0,0,1\n", 13), "p.csv: holds a NUL byte at offset 5"},
      {"", "p.csv: no direction pairs"},
      {"wi_x,wi_y,wi_z,wo_x,wo_y,wo_z\n", "p.csv: no direction pairs"},
  };
  for (const auto& c : cases) EXPECT_NE(error_of(c.text).find(c.expect), std::string::npos) << c.text << "\n" << error_of(c.text);
}

std::string frames_error(const std::vector<std::string>& inputs, const std::string& output) {
  try {
    expand_frames(inputs, output);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// A file whose name holds '+' or '#' is that file, not passes or a sequence; a pattern has one
// run of #s; an empty pass name is an error.
TEST(Parsers, FileNamesWithTheSeparatorCharacters) {
  const fs::path d = fresh_dir("parsers", "names");
  for (const char* n : {"a+b.exr", "take#2.exr", "c,d.exr", "g.0001.exr", "g.0002.exr", "n.0001.exr"})
    std::ofstream(d / n) << "x";
  auto one = [&](const std::string& name) {
    const auto frames = expand_frames({(d / name).string()}, (d / "out").string() + "/");
    EXPECT_EQ(frames.size(), 1u) << name;
    if (frames.empty()) return;
    ASSERT_EQ(frames[0].inputs.size(), 1u) << name;
    EXPECT_EQ(frames[0].inputs[0], d / name);
  };
  one("a+b.exr");
  one("take#2.exr");
  one("c,d.exr");
  // Passes are still joined where no file has the whole name.
  auto joined = expand_frames({(d / "g.0001.exr").string() + "+" + (d / "n.0001.exr").string()}, (d / "o.exr").string());
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_EQ(joined[0].inputs.size(), 2u);
  EXPECT_EQ(expand_frames({(d / "g.####.exr").string()}, (d / "o.####.exr").string()).size(), 2u);

  EXPECT_NE(frames_error({(d / "g.####.exr").string()}, (d / "o.##.##.exr").string())
                .find("output '" + (d / "o.##.##.exr").string() + "': has more than one run of #s"),
            std::string::npos);
  EXPECT_NE(frames_error({(d / "g.##.##.exr").string()}, (d / "out").string() + "/").find("has more than one run of #s"),
            std::string::npos);
  EXPECT_NE(frames_error({(d / "g.0001.exr").string() + "+"}, (d / "o.exr").string()).find("an empty pass file name"),
            std::string::npos);
}

// Every option that takes a value refuses an empty one, naming the flag (it would otherwise mean
// the default, or fail later with a vaguer message).
TEST(Parsers, EmptyFlagValuesNameTheFlag) {
  for (const auto& [args, flag] : std::vector<std::pair<std::string, std::string>>{
           {"eval --alpha ''", "--alpha"},
           {"shade g.exr --scene s.json -o o.exr --compression ''", "--compression"},
           {"shade g.exr --scene '' -o o.exr", "--scene"},
           {"shade '' --scene s.json -o o.exr", "inputs"},
           {"integrate albedo --tol ''", "--tol"},
       }) {
    const CliRun r = facet_here(args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_NE(r.out.find(flag + ": an empty value"), std::string::npos) << args << "\n" << r.out;
  }
}

}  // namespace
}  // namespace facet::test
