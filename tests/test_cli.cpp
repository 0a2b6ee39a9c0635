// The facet binary end to end: outputs, --json, and bad input (a clear message naming the
// argument or the CSV line, a non-zero exit, and no output file).
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "integrate/integrator.h"
#include "io/exr_image.h"
#include "support/cli_run.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;

namespace facet::test {
namespace {

fs::path temp_dir() { return group_dir("cli-test"); }

// An error run: exit status 1 and each of the messages in its output. In this process
// (facet_here): the binary's own error path is the same code, and the first error of each
// subcommand below is also checked through the binary (expect_binary_error).
void check_error(const CliRun& r, const std::string& args, std::initializer_list<std::string> must_mention) {
  EXPECT_EQ(r.status, 1) << args << "\n" << r.out;
  for (const std::string& m : must_mention)
    EXPECT_NE(r.out.find(m), std::string::npos) << args << " should mention '" << m << "':\n" << r.out;
}
void expect_error(const std::string& args, std::initializer_list<std::string> must_mention) {
  check_error(facet_here(args), args, must_mention);
}
void expect_error(const std::string& args, const std::string& must_mention) { expect_error(args, {must_mention}); }
void expect_binary_error(const std::string& args, const std::string& must_mention) {
  check_error(facet(args), args, {must_mention});
}

TEST(Cli, PairJson) {
  const CliRun r = facet("eval --ndf beckmann --alpha 0.3 --fresnel dielectric --ior 1.5 --wi 0,0,1 --wo 0,0,1 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["D"].get<double>(), 1 / (M_PI * 0.09), 1e-5);
  EXPECT_NEAR(j["F"][0].get<double>(), 0.04, 1e-6);
  EXPECT_EQ(j["model"]["ndf"], "beckmann");
}

TEST(Cli, SliceWritesAnExr) {
  const fs::path out = temp_dir() / "slice.exr";
  const CliRun r = facet("eval --slice " + out.string() + " --size 32 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["stats"]["non_finite"], 0);
  const Image img = read_exr(out);
  EXPECT_EQ(img.width, 32);
  EXPECT_EQ(img.channels.size(), 3u);
  EXPECT_GT(img.pixels[0], 0.0f);  // θh ≈ 0, θd ≈ 0: the peak of the lobe
}

TEST(Cli, CsvRoundTrip) {
  const fs::path dir = temp_dir(), in = dir / "pairs.csv", out = dir / "out.csv";
  std::ofstream(in) << "wi_x,wi_y,wi_z,wo_x,wo_y,wo_z\n0,0,1,0,0,1\n# comment\n0.5,0,1,-0.5,0,1\n";
  const CliRun r = facet("eval --csv " + in.string() + " --output " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream f(out);
  std::string header, line;
  std::getline(f, header);
  EXPECT_EQ(header, "wi_x,wi_y,wi_z,wo_x,wo_y,wo_z,f_r,f_g,f_b");
  int lines = 0;
  while (std::getline(f, line)) ++lines;
  EXPECT_EQ(lines, 2);
}

TEST(Cli, BadInput) {
  expect_binary_error("eval --ndf ggxx --wi 0,0,1 --wo 0,0,1", "--ndf 'ggxx' is unknown");
  expect_error("eval --masking smit --wi 0,0,1 --wo 0,0,1", "--masking 'smit'");
  expect_error("eval --fresnel schlik --wi 0,0,1 --wo 0,0,1", "--fresnel 'schlik'");
  expect_error("eval --alpha -0.1 --wi 0,0,1 --wo 0,0,1", "--alpha -0.1 is out of range: expected a value in [0, 10]");
  expect_error("eval --alpha nan --wi 0,0,1 --wo 0,0,1", "--alpha nan is out of range");
  expect_error("eval --alpha 1e20 --wi 0,0,1 --wo 0,0,1", "--alpha 1e+20 is out of range");
  expect_error("eval --roughness 5 --wi 0,0,1 --wo 0,0,1", "--roughness 5 is out of range: expected a value in [0, 3.16]");
  expect_error("eval --ndf blinn-phong --alpha 1e-5 --wi 0,0,1 --wo 0,0,1", "--alpha 1e-05 is out of range: expected a value in [0.0015, 10]");
  expect_error("eval --exponent 1e39 --ndf blinn-phong --wi 0,0,1 --wo 0,0,1", "--exponent 1e+39 is out of range");
  expect_error("eval --ndf blinn-phong --roughness 0.03 --wi 0,0,1 --wo 0,0,1",
               "--roughness 0.03 gives the blinn-phong width α = r² = 0.0009, outside [0.0015, 10]");
  expect_error("eval --ndf ashikhmin-shirley --masking none --exponent 2e6 --wi 0,0,1 --wo 0,0,1", "--exponent 2000000 is out");
  expect_error("eval --ndf ashikhmin-shirley --masking none --nv 2e6 --wi 0,0,1 --wo 0,0,1", "--nv 2000000 is out");
  // Parameters the model does not read are checked too: a typo must not pass silently.
  expect_error("eval --ior -1 --wi 0,0,1 --wo 0,0,1", "--ior -1 is out of range: expected a value in [0.1, 10]");
  expect_error("eval --f0 0.1,1.5,0 --wi 0,0,1 --wo 0,0,1", "--f0 1.5 (channel g) is out of range: expected a value in [0, 1]");
  expect_error("eval --eta 1e39 --wi 0,0,1 --wo 0,0,1", "--eta 1e+39 (channel r) is out of range");
  expect_error("eval --k -1 --wi 0,0,1 --wo 0,0,1", "--k -1 (channel r) is out of range");
  expect_error("eval --diffuse 1.5 --wi 0,0,1 --wo 0,0,1", "--diffuse 1.5 (channel r) is out of range");
  expect_error("eval --wi 0,0,0 --wo 0,0,1", "--wi (0, 0, 0) is invalid");
  expect_error("eval --wi 0,nan,1 --wo 0,0,1", "--wi");
  expect_error("eval --wi 0,0,1 --wo 1,2", "--wo '1,2'");
  expect_error("eval --ndf ward --masking smith --wi 0,0,1 --wo 0,0,1", "masking 'smith' does not apply to ndf 'ward'");
  expect_error("eval --wi 0,0,1", "--wi and --wo");
  expect_error("eval --ior -1 --fresnel dielectric --wi 0,0,1 --wo 0,0,1", "--ior");
  expect_error("eval --precision half --wi 0,0,1 --wo 0,0,1", "--precision 'half'");
}

// α = 0 is valid: widths below 1e-4 evaluate as 1e-4 (the documented policy), here and per pixel.
TEST(Cli, AlphaZeroIsTheNarrowestLobe) {
  const std::string pair = " --wi 0.3,0,0.95 --wo -0.3,0,0.95 --json";
  const CliRun zero = facet("eval --alpha 0" + pair), narrow = facet("eval --alpha 1e-4" + pair);
  ASSERT_EQ(zero.status, 0) << zero.out;
  ASSERT_EQ(narrow.status, 0) << narrow.out;
  const double fz = nlohmann::json::parse(zero.out)["f"][0].get<double>();
  EXPECT_GT(fz, 1e5);  // the mirror pair at the narrowest lobe
  EXPECT_EQ(fz, nlohmann::json::parse(narrow.out)["f"][0].get<double>());
}

TEST(Cli, BadCsvLineLeavesNoOutput) {
  const fs::path dir = temp_dir(), in = dir / "bad.csv", out = dir / "bad-out.csv";
  std::ofstream(in) << "0,0,1,0,0,1\n0,0,1,0,0\n";
  expect_error("eval --csv " + in.string() + " --output " + out.string(), "bad.csv:2: expected 6 comma-separated numbers");
  EXPECT_FALSE(fs::exists(out));
  std::ofstream(in) << "0,0,1,0,0,1\n0,0,1,x,0,1\n";
  expect_error("eval --csv " + in.string() + " --output " + out.string(), "bad.csv:2: field 4 'x' is not a number");
  std::ofstream(in) << "0,0,0,0,0,1\n";
  expect_error("eval --csv " + in.string() + " --output " + out.string(), "bad.csv:1: wi");
  EXPECT_FALSE(fs::exists(out));
  expect_error("eval --csv " + (dir / "missing.csv").string() + " --output " + out.string(), "missing.csv");
  EXPECT_FALSE(fs::exists(out));
  // Only a first line whose first field is no number is a header: nan is a number, and not finite.
  std::ofstream(in) << "nan,0,1,0,0,1\n";
  expect_error("eval --csv " + in.string() + " --output " + out.string(), "bad.csv:1: wi (nan, 0, 1) is invalid");
  std::ofstream(in) << "wi_x,wi_y,wi_z,wo_x,wo_y,wo_z\n";
  expect_error("eval --csv " + in.string() + " --output " + out.string(), "bad.csv: no direction pairs");
  std::ofstream(in) << "";
  expect_error("eval --csv " + in.string() + " --output " + out.string(), "bad.csv: no direction pairs");
  EXPECT_FALSE(fs::exists(out));
}

void expect_estimate_keys(const nlohmann::json& j) {
  for (const char* k : {"value", "error_estimate", "samples", "seconds", "estimator"})
    EXPECT_TRUE(j.contains(k)) << "missing key " << k << " in " << j.dump();
}

TEST(Cli, IntegrateJsonContract) {
  CliRun r = facet("integrate ndf --ndf beckmann --alpha 0.001 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["quantity"], "ndf");
  EXPECT_EQ(j["model"]["ndf"], "beckmann");
  expect_estimate_keys(j);
  EXPECT_NEAR(j["value"].get<double>(), 1.0, 1e-6);
  EXPECT_EQ(j["estimator"], "quadrature");

  r = facet("integrate furnace --masking smith --theta 0:60:3 --method rqmc-vndf --samples 20000 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["values"].size(), 3u);
  for (const auto& v : j["values"]) {
    expect_estimate_keys(v);
    EXPECT_NEAR(v["value"].get<double>(), 1.0, 4 * v["error_estimate"].get<double>() + 1e-5);
  }
  EXPECT_DOUBLE_EQ(j["values"][1]["theta_deg"].get<double>(), 30.0);

  r = facet("integrate albedo --theta 45 --tol 1e-4 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["tolerance"]["reached"].get<bool>());
  EXPECT_EQ(j["tolerance"]["values_short_of_it"], 0);
  const auto& detail = j["tolerance_detail"];
  EXPECT_TRUE(detail["reached"].get<bool>());
  EXPECT_EQ(detail["check"], "rqmc-slope");
  EXPECT_GE(detail["trials"].size(), 10u);  // the quadrature, the other 9 estimators, the check, the return
  EXPECT_EQ(detail["trials"].back()["estimator"], j["estimator"]);
  EXPECT_LE(j["error_estimate"].get<double>(), 1e-4);
  EXPECT_GE(detail["seconds"].get<double>(), j["seconds"].get<double>());
}

// Where the tolerance is out of reach (below float's rounding), the output says so: the JSON's
// fields, a line on stderr and exit status 3, with the error that was reached.
TEST(Cli, IntegrateToleranceNotReachedExitsThree) {
  const CliRun r = facet("integrate albedo --fresnel none --theta 30 --tol 1e-9 --json");
  EXPECT_EQ(r.status, 3) << r.out;
  const auto j = nlohmann::json::parse(r.out.substr(0, r.out.rfind('}') + 1));
  EXPECT_FALSE(j["tolerance"]["reached"].get<bool>());
  EXPECT_EQ(j["tolerance"]["values_short_of_it"], 1);
  const double reached = j["tolerance"]["worst_error_reached"].get<double>();
  EXPECT_GT(reached, 1e-9);
  EXPECT_EQ(j["error_estimate"].get<double>(), reached);
  EXPECT_NE(r.out.find("--tol 1e-09 not reached for 1 of the values"), std::string::npos) << r.out;
}

TEST(Cli, IntegrateTableWritesExrAndCsv) {
  const fs::path prefix = temp_dir() / "table";
  const CliRun r = facet("integrate table --fresnel none --mu-size 4 --alpha-size 3 --tol 1e-4 -o " + prefix.string() +
                         " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["values"].size(), 12u);
  ASSERT_EQ(j["averages"].size(), 3u);
  for (const auto& v : j["values"]) {
    expect_estimate_keys(v);
    EXPECT_LE(v["error_estimate"].get<double>(), 1e-4);
    EXPECT_TRUE(v.contains("mu") && v.contains("alpha"));
    EXPECT_LE(v["value"].get<double>(), 1.0 + 1e-6);  // single scattering never gains energy
  }
  const Image img = read_exr(prefix.string() + ".exr");
  EXPECT_EQ(img.width, 4);
  EXPECT_EQ(img.height, 3);
  EXPECT_EQ(img.channels, (std::vector<std::string>{"E", "E_error"}));
  EXPECT_TRUE(fs::exists(prefix.string() + ".csv"));
  EXPECT_EQ(j["nodes"], "centers");
  EXPECT_NEAR(j["values"][0]["mu"].get<double>(), 0.125, 1e-12);  // (0 + ½)/4
}

// End-point nodes, the layout of Cycles' table_ggx_E: μ = i/(n − 1) and r = j/(n − 1), clamped to
// 1e-4; stated in the JSON, the CSV and the EXR metadata.
TEST(Cli, IntegrateTableEndPointNodes) {
  const fs::path prefix = temp_dir() / "table_ends";
  const CliRun r = facet("integrate table --fresnel none --mu-size 3 --alpha-size 2 --nodes end-points --tol 1e-4 -o " +
                         prefix.string() + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["nodes"], "end-points");
  ASSERT_EQ(j["values"].size(), 6u);
  const double mus[] = {1e-4, 0.5, 1.0}, roughness[] = {1e-4, 1.0};
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(j["values"][k]["mu"].get<double>(), mus[k % 3], 1e-12) << k;
    EXPECT_NEAR(j["values"][k]["alpha"].get<double>(), roughness[k / 3] * roughness[k / 3], 1e-12) << k;
  }
  // The narrowest lobe reflects everything at μ = 1 (E(1) = 1/(1 + α²) for GGX with G = F = 1, and
  // Smith's G is ~1 there), the widest loses energy.
  EXPECT_NEAR(j["values"][2]["value"].get<double>(), 1.0, 1e-4);
  EXPECT_LT(j["values"][5]["value"].get<double>(), 0.9);
  std::ifstream csv(prefix.string() + ".csv");
  std::string first;
  std::getline(csv, first);
  EXPECT_NE(first.find("end points"), std::string::npos) << first;
  const Image img = read_exr(prefix.string() + ".exr");
  bool stated = false;
  for (const auto& [k, v] : img.meta) stated = stated || (k == "facet:table_nodes" && v == "end-points");
  EXPECT_TRUE(stated);
  EXPECT_NE(facet("integrate table --nodes corners").status, 0);
  EXPECT_NE(facet("integrate table --nodes end-points --alpha-size 1").status, 0);
}

TEST(Cli, IntegrateReportParses) {
  const fs::path dir = temp_dir() / "report";
  // The generic program: the report's structure is what is checked here, and its 20 estimator
  // variants specialized would be as many builds (Integrate.SpecializedMatchesGeneric checks those).
  // --samples caps the sweep (the default 2^22 takes ~30 s of CPU here): 256 … 65536 samples for
  // each Monte Carlo and RQMC estimator, rules of 4² … 256² nodes for the quadrature.
  const CliRun r = facet("integrate albedo --generic --samples 65536 --report " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(dir / "report.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["max_samples"], 65536);
  ASSERT_FALSE(j["error_vs_time"].empty());
  const auto& evt = j["error_vs_time"][0];
  std::map<std::string, std::set<size_t>> counts;
  for (const auto& run : evt["runs"]) counts[run["estimator"].get<std::string>()].insert(run["samples"].get<size_t>());
  EXPECT_EQ(counts.size(), all_estimators().size());
  std::set<size_t> rule, points = {256, 1024, 4096, 16384, 65536};
  for (size_t q = 4; q <= 256; q *= 2) rule.insert(q * q + (q / 2) * (q / 2));  // the rule and its half, for |Q_n − Q_n/2|
  for (const auto& [name, n] : counts) EXPECT_EQ(n, name == "quadrature" ? rule : points) << name;
  for (const char* t : {"1e-02", "1e-04", "1e-06"}) EXPECT_TRUE(evt["winner"].contains(t));
  // Plotted only at 10x the reference's error estimate or more.
  EXPECT_NEAR(evt["shown_above"].get<double>(), 10 * evt["reference_error_estimate"].get<double>(), 1e-300);
  for (const auto& run : evt["runs"])
    EXPECT_EQ(run["shown"].get<bool>(), run["error"].get<double>() >= evt["shown_above"].get<double>()) << run.dump();
  for (const auto& n : j["energy"]["normalization"]) EXPECT_TRUE(n["pass"].get<bool>()) << n.dump();
  for (const auto& f : j["energy"]["furnace"]) EXPECT_TRUE(f["pass"].get<bool>()) << f.dump();
  EXPECT_EQ(j["stiff"].size(), 5u);
  std::ifstream html(dir / "report.html");
  const std::string page((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("<svg"), std::string::npos);
  EXPECT_NE(page.find("</html>"), std::string::npos);
}

TEST(Cli, IntegrateReportRefusesFlagsItWouldIgnore) {
  for (const char* f : {"--method mc-ndf", "--theta 30", "--tol 1e-4", "--output x"})
    expect_error(fmt::format("integrate albedo --report {} {}", (temp_dir() / "refused").string(), f),
                 std::string(f).substr(0, std::string(f).find(' ')) + " is not used with --report");
}

TEST(Cli, EvalCompensateAddsEnergy) {
  const std::string pair = "eval --roughness 0.8 --wi 0.5,0,0.5 --wo -0.3,0.2,0.8 --json";
  const CliRun a = facet(pair), b = facet(pair + " --compensate");
  ASSERT_EQ(a.status, 0) << a.out;
  ASSERT_EQ(b.status, 0) << b.out;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_GT(jb["f"][0].get<double>(), ja["f"][0].get<double>());
  EXPECT_TRUE(jb["model"].contains("kulla_conty"));
}

TEST(Cli, IntegrateBadInput) {
  expect_binary_error("integrate ndff", "quantity 'ndff' is unknown");
  expect_error("integrate albedo --theta 95", "--theta 95 is invalid");
  expect_error("integrate albedo --theta 0:x:3", "--theta '0:x:3'");
  expect_error("integrate albedo --method mc-foo", "--method 'mc-foo' is unknown");
  expect_error("integrate ndf --ndf ward --masking none", "--ndf ward has no microfacet distribution");
  expect_error("integrate albedo --samples 2", "--samples 2 is out of range: expected an integer in [4, 4294967295]");
  expect_error("integrate albedo --samples -1", "--samples -1 is out of range: expected an integer in [4, 4294967295]");
  expect_error("integrate albedo --samples 5e9", "--samples 5e9 is out of range: expected an integer in [4, 4294967295]");
  expect_error("integrate albedo --samples 1.5", "--samples 1.5 is out of range");
  expect_error("integrate albedo --samples many", "--samples 'many' is not an integer");
  expect_error("integrate albedo --tol -1", "--tol -1 is invalid");
  expect_error("integrate albedo --tol inf", "--tol inf is invalid: expected a finite value > 0");
  expect_error("integrate table --mu-size 0", "--mu-size 0 is out of range: expected an integer in [2, 1024]");
  expect_error("integrate table --alpha-size 0", "--alpha-size 0 is out of range: expected an integer in [1, 1024]");
  expect_error("integrate albedo --theta 30,", "--theta '30,': an empty value; expected degrees in [0, 90)");
  expect_error("integrate albedo --theta 0,,30", "--theta '0,,30': an empty value");
  expect_error("integrate albedo --theta nan", "--theta 'nan': 'nan' is not a number; expected degrees in [0, 90)");
}

TEST(Cli, CheckWritesItsReports) {
  const fs::path dir = temp_dir() / "check";
  const CliRun r = facet("check --model ggx/smith-correlated/schlick --report " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("all bounds hold"), std::string::npos) << r.out;
  std::ifstream in(dir / "check.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["pass"].get<bool>());
  ASSERT_FALSE(j["rows"].empty());
  for (const auto& row : j["rows"]) {
    EXPECT_NE(row["model"].get<std::string>().find("ggx/smith-correlated/schlick"), std::string::npos);
    for (const char* k : {"max_rel", "p99_rel", "max_ulp", "p99_ulp", "nan", "inf", "negative", "worst"})
      EXPECT_TRUE(row.contains(k)) << k;
  }
  // The stiff integrals run on the models they have (GGX and Beckmann, F = 1): none match here.
  EXPECT_TRUE(j["integrals"].empty());
  EXPECT_TRUE(fs::exists(dir / "check.md"));
  expect_binary_error("check --precision half", "--precision 'half' is unknown");
  expect_error("check --model nosuchmodel",
               {"--model 'nosuchmodel' matches no model", "ggx/smith-correlated/{none,schlick,dielectric,conductor}"});
  expect_error("check --model beckmann/smith-walter", "matches no model of the reduced sweep (--full has it)");
}

TEST(Cli, NoPlatformNamesThePackage) {
  // The ICD loader (ocl-icd) reads vendor files from OCL_ICD_VENDORS: an empty folder hides PoCL.
  const fs::path empty = temp_dir() / "no-icd";
  fs::create_directories(empty);
  const CliRun r = facet("devices", "OCL_ICD_VENDORS=" + empty.string() + " ");
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("no OpenCL platform found"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pocl-opencl-icd"), std::string::npos) << r.out;
}

TEST(Cli, DevicesAndHelp) {
  const CliRun d = facet("devices --json");
  ASSERT_EQ(d.status, 0) << d.out;
  EXPECT_FALSE(nlohmann::json::parse(d.out).empty());
  for (auto [cmd, mention] : {std::pair{"--help", "--device"}, {"eval --help", "--ndf"}, {"devices --help", "--json"}}) {
    const CliRun h = facet(cmd);
    EXPECT_EQ(h.status, 0) << cmd;
    EXPECT_NE(h.out.find(mention), std::string::npos) << cmd << ":\n" << h.out;
  }
  expect_binary_error("eval --device 99 --wi 0,0,1 --wo 0,0,1", "--device 99");
  // A device index that overflows or is negative: the same message, with the devices listed.
  const std::string name = nlohmann::json::parse(d.out)[0]["name"];
  for (const char* bad : {"-1", "99999999999999999999", "no-such-device"}) {
    const std::string args = std::string("eval --device ") + bad + " --wi 0,0,1 --wo 0,0,1";
    expect_error(args, {std::string("--device ") + bad + ": expected a device index 0..", "or part of a device name", "0 " + name});
  }
}

// Each bad value: facet's error format, exit status 1, and a message with the flag (or field),
// the value and what would be accepted.
TEST(Cli, ValidationNamesValueAndRange) {
  const fs::path dir = temp_dir() / "validation";
  fs::create_directories(dir);
  const std::string pair = " --wi 0,0,1 --wo 0,0,1";

  // Values CLI11 cannot convert.
  expect_error("eval --alpha abc" + pair, "facet: error: --alpha 'abc' is not a valid number");
  expect_error("eval --slice x.exr --size 1.5", "facet: error: --size '1.5' is not a valid integer");
  expect_error("eval --bogus" + pair, "--bogus");  // CLI11's own message, exit status 1

  // Slice angles.
  const std::string slice = "eval --slice " + (dir / "slice.exr").string();
  for (const char* v : {"nan", "inf"})
    expect_error(slice + " --phi-d " + v,
                 fmt::format("--phi-d {} is out of range: expected finite degrees in [-360, 360]", v));
  expect_error(slice + " --phi-d 1e308", "--phi-d 1e+308 is out of range");
  expect_error(slice + " --phi-h nan", "--phi-h nan is out of range: expected finite degrees in [-360, 360]");
  expect_error(slice + " --size 0", "--size 0 is out of range: expected an integer in [1, 8192]");
  EXPECT_FALSE(fs::exists(dir / "slice.exr"));

  // Directions whose length overflows or underflows are fine: only zero or non-finite ones fail.
  CliRun r = facet("eval --wi 1e200,0,1 --wo 1e-200,0,1e-200 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["wi"][0].get<double>(), 1.0);
  EXPECT_NEAR(j["wo"][0].get<double>(), M_SQRT1_2, 1e-15);
  const fs::path csv = dir / "far.csv", csv_out = dir / "far-out.csv";
  std::ofstream(csv) << "1e200,0,1,1e-200,0,1e-200\n";
  r = facet("eval --csv " + csv.string() + " -o " + csv_out.string());
  EXPECT_EQ(r.status, 0) << r.out;

  // facet demo --size: no trailing text.
  expect_binary_error("demo --size 64x64abc -o " + (dir / "demo").string(), "--size '64x64abc': expected WIDTHxHEIGHT, 16 to 8192");
  EXPECT_FALSE(fs::exists(dir / "demo"));

  // facet shade.
  const std::string data = std::string(FACET_TEST_DATA) + "/blender/";
  const std::string shade = "shade " + data + "material_row.exr --scene " + data + "material_row.scene.json -o " +
                            (dir / "shaded.exr").string() + " --force";
  expect_binary_error(shade + " --shard 2/2", "--shard '2/2': expected I/N, two integers with 0 <= I < N");
  for (const char* bad : {"/2", "1/", "1/2x", "-1/2", "2/2"})
    expect_error(shade + " --shard " + bad, fmt::format("--shard '{}': expected I/N, two integers with 0 <= I < N", bad));
  const std::string kinds = "expected one of none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa[:LEVEL], dwab[:LEVEL]";
  expect_error(shade + " --compression foo", "--compression 'foo' is unknown; " + kinds);
  expect_error(shade + " --compression zip:99", "--compression 'zip:99' is unknown");
  expect_error(shade + " --compression dwaa:0", "--compression 'dwaa:0' is unknown");
  EXPECT_FALSE(fs::exists(dir / "shaded.exr"));
  nlohmann::json scene = nlohmann::json::parse(std::ifstream(data + "material_row.scene.json"));
  scene["output"] = {{"compression", "foo"}};
  const fs::path scene_path = dir / "scene.json";
  std::ofstream(scene_path) << scene.dump();
  expect_error("shade " + data + "material_row.exr --scene " + scene_path.string() + " -o " +
                   (dir / "shaded.exr").string(),
               "scene.json: output.compression: 'foo' is unknown; " + kinds);
  r = facet(shade + " --compression dwaa:100");
  EXPECT_EQ(r.status, 0) << r.out;
  expect_error(shade + " --jobs 99999999999", "--jobs 99999999999 is out of range: expected an integer in [1, 64]");
  expect_error(shade + " --channel foo=x",
               "role 'foo' is unknown; expected normal, position, material, roughness, diffuse, specular, depth, view, "
               "base, metallic, anisotropy, tangent");
  // A channel the user named must be in the file, even for an optional role.
  expect_error(shade + " --channel roughness=nonexistent",
               {"channel nonexistent (role roughness, from an override) is missing", "found: ViewLayer.Combined.R"});
  expect_error(shade + " --channel roughness=", "--channel 'roughness=': a channel name is empty");
  // The same mistake in a scene file names the scene's field, not a flag the user never typed.
  scene = nlohmann::json::parse(std::ifstream(data + "material_row.scene.json"));
  scene["channels"]["overrides"] = {{"normal", "N.X,N.Y"}};
  const fs::path badov = dir / "badov.json";
  std::ofstream(badov) << scene.dump();
  r = facet("shade " + data + "material_row.exr --scene " + badov.string() + " -o " + (dir / "shaded.exr").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("badov.json: channels.overrides.normal: 'N.X,N.Y': role normal takes 3 channel names"),
            std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("--channel"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace facet::test
