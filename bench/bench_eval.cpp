// Evaluation throughput: each NDF × masking family on the OpenCL device (Schlick Fresnel), in
// evaluations per second, with CPU baselines run in the same process for GGX +
// height-correlated Smith + Schlick: a plain scalar C++ loop (-O3 -fno-tree-vectorize, one
// thread) and a -ffast-math auto-vectorized loop on all cores; every NDF × masking with Schlick,
// every Fresnel × diffuse on GGX, and GGX + smith and Beckmann + smith-walter with a conductor
// (the configurations compared with Mitsuba 3's roughconductor), and the same kernel moving the
// same bytes with no BRDF (the memory bound). Prints each rate against the scalar loop, the memory
// bound and GGX with no masking at the end.
//   build/bench_eval [--benchmark_filter=REGEX] [--pairs N | --pairs-from FILE]
// --pairs-from reads the pairs as raw float32 rows lx ly lz vx vy vz (bench/peer_mitsuba writes
// them, so that facet and Mitsuba time the same pairs).
// OpenCL times are device execution times (event START..END); the program build and PoCL's
// first-launch work-group compile happen in an untimed warm-up.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <thread>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "cl/session.h"
#include "cpu_brdf.h"
#include "random_pairs.h"
#include "eval/evaluator.h"

namespace fb = facet::bench;
using namespace facet;

namespace {

// Raw float32 rows lx ly lz vx vy vz; exits naming the file when it is unreadable or ragged.
Directions pairs_from(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (!f.good() && !f.eof()) bytes.clear();
  if (bytes.empty() || bytes.size() % (6 * sizeof(float)) != 0) {
    fmt::print(stderr, "bench_eval: --pairs-from {}: expected a non-empty file of float32 rows lx ly lz vx vy vz\n", path);
    std::exit(2);
  }
  std::vector<float> v(bytes.size() / sizeof(float));
  std::memcpy(v.data(), bytes.data(), bytes.size());
  Directions d;
  for (size_t i = 0; i < v.size(); i += 6) d.push({v[i], v[i + 1], v[i + 2]}, {v[i + 3], v[i + 4], v[i + 5]});
  return d;
}

// The name without Google Benchmark's /manual_time or /real_time suffix.
std::string base_name(std::string s) {
  for (const char* suffix : {"/manual_time", "/real_time"})
    if (s.size() > std::strlen(suffix) && s.compare(s.size() - std::strlen(suffix), std::string::npos, suffix) == 0)
      s.resize(s.size() - std::strlen(suffix));
  return s;
}

// Records each benchmark's rate (evaluations per second) for the ratio table.
class RateReporter : public benchmark::ConsoleReporter {
 public:
  explicit RateReporter(size_t n) : n_(n) {}
  std::map<std::string, double> rates;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs)
      if (!r.error_occurred && r.run_type == Run::RT_Iteration && r.real_accumulated_time > 0)
        rates[base_name(r.benchmark_name())] = double(n_) * double(r.iterations) / r.real_accumulated_time;
    ConsoleReporter::ReportRuns(runs);
  }

 private:
  size_t n_;
};

const std::string kBaseline = "cpu/scalar/ggx/smith-correlated/schlick";
// eval's kernel with its loads and stores and no BRDF (eval.cl, FACET_EVAL_TRAFFIC_ONLY): the
// rate that the memory bandwidth allows it, on the same buffers, in the same run.
const std::string kMemoryFloor = "opencl/memory-bound";
const std::string kGgxNone = "opencl/ggx/none/schlick";

}  // namespace

int main(int argc, char** argv) {
  size_t n = size_t(1) << 22;
  std::string from;
  for (int i = 1; i + 1 < argc;)
    if (std::strcmp(argv[i], "--pairs") == 0 || std::strcmp(argv[i], "--pairs-from") == 0) {
      if (argv[i][7] == '\0') n = std::strtoull(argv[i + 1], nullptr, 10);
      else from = argv[i + 1];
      for (int j = i; j + 2 <= argc; ++j) argv[j] = argv[j + 2];
      argc -= 2;
    } else {
      ++i;
    }
  benchmark::Initialize(&argc, argv);

  const Directions d = from.empty() ? fb::random_pairs(n) : pairs_from(from);
  n = d.size();
  Session session;
  Evaluator evaluator(session.rt, session.cache);
  const DevicePairs pairs(session.rt, d, Precision::Float);
  cl::Buffer out(session.rt.context, CL_MEM_WRITE_ONLY, 3 * n * sizeof(float));

  std::vector<float> host[6];
  const std::vector<double>* src[6] = {&d.lx, &d.ly, &d.lz, &d.vx, &d.vy, &d.vz};
  for (int i = 0; i < 6; ++i) host[i].assign(src[i]->begin(), src[i]->end());
  std::vector<float> cpu_out(3 * n);
  const fb::Soa soa{host[0].data(), host[1].data(), host[2].data(), host[3].data(),
                    host[4].data(), host[5].data(), cpu_out.data(), n};
  Material ggx;  // defaults: ggx / smith-correlated / schlick, α = 0.25, F0 = 0.04
  const fb::GgxParams gp{float(ggx.alpha_x), float(ggx.alpha_y),
                         {float(ggx.f0[0]), float(ggx.f0[1]), float(ggx.f0[2])}};
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());

  benchmark::RegisterBenchmark(kBaseline.c_str(), [&](benchmark::State& s) {
    for (auto _ : s) fb::run_scalar(gp, soa);
    s.SetItemsProcessed(int64_t(s.iterations()) * int64_t(n));
  })->Unit(benchmark::kMillisecond);
  const std::string fast_name = fmt::format("cpu/fast-math-{}-threads/ggx/smith-correlated/schlick", threads);
  benchmark::RegisterBenchmark(fast_name.c_str(), [&](benchmark::State& s) {
    for (auto _ : s) fb::run_fast_math(gp, soa, threads);
    s.SetItemsProcessed(int64_t(s.iterations()) * int64_t(n));
  })->Unit(benchmark::kMillisecond)->UseRealTime();

  auto add_opencl = [&](const std::string& name, const Material& material, bool specialized, Defines defines = {}) {
    benchmark::RegisterBenchmark(name.c_str(), [&, m = resolve(material), specialized, defines](benchmark::State& s) {
      EvalOptions o;
      o.specialized = specialized;
      o.defines = defines;
      evaluator.launch(m, pairs, out, o).wait();  // warm-up: build and first-launch compile
      for (auto _ : s) {
        const Launched ev = evaluator.launch(m, pairs, out, o);
        ev.wait();
        s.SetIterationTime(ev.seconds());
      }
      s.SetItemsProcessed(int64_t(s.iterations()) * int64_t(n));
    })->UseManualTime()->Unit(benchmark::kMillisecond);
  };
  for (int ndf = 0; ndf < FACET_NDF_COUNT; ++ndf)
    for (int g = 0; g < FACET_MASKING_COUNT; ++g) {
      if (FACET_NDF_IS_LOBE(ndf) != (g == FACET_MASKING_NONE) && FACET_NDF_IS_LOBE(ndf)) continue;
      Material m;
      m.ndf = facet_ndf(ndf);
      m.masking = facet_masking(g);
      add_opencl("opencl/" + model_label(m), m, true);
    }
  // The other Fresnel terms and the diffuse base on GGX, and the peer configurations (GGX + smith
  // and Beckmann + smith-walter with a conductor).
  for (int f = 0; f < FACET_FRESNEL_COUNT; ++f)
    for (int dif = 0; dif < FACET_DIFFUSE_COUNT; ++dif) {
      if (f == FACET_FRESNEL_SCHLICK && dif == FACET_DIFFUSE_NONE) continue;  // above
      Material m = ggx;
      m.fresnel = facet_fresnel(f), m.diffuse = facet_diffuse(dif);
      add_opencl("opencl/" + model_label(m), m, true);
    }
  for (auto [ndf, g] : {std::pair{FACET_NDF_GGX, FACET_MASKING_SMITH}, {FACET_NDF_BECKMANN, FACET_MASKING_SMITH_WALTER}}) {
    Material m = ggx;
    m.ndf = ndf, m.masking = g, m.fresnel = FACET_FRESNEL_CONDUCTOR;
    add_opencl("opencl/" + model_label(m), m, true);
  }
  add_opencl("opencl-generic/" + model_label(ggx), ggx, false);
  add_opencl(kMemoryFloor, ggx, true, {{"FACET_EVAL_TRAFFIC_ONLY", "1"}});

  fmt::print("device: {}\npairs: {}\n", session.rt.info.name, n);
  RateReporter reporter(n);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  const auto& r = reporter.rates;
  if (!r.count(kBaseline)) return 0;
  const double base = r.at(kBaseline);
  const double bound = r.count(kMemoryFloor) ? r.at(kMemoryFloor) : NAN;
  const double ggx_none = r.count(kGgxNone) ? r.at(kGgxNone) : NAN;
  // 6 float loads and 3 float stores per pair.
  fmt::print("\nmemory bound ({}): {:.1f} Meval/s = {:.1f} GB/s at 36 bytes per pair\n", kMemoryFloor, bound * 1e-6,
             bound * 36e-9);
  fmt::print("\nRatios, same process: against {} ({:.1f} Meval/s), the memory bound and {}:\n", kBaseline,
             base * 1e-6, kGgxNone);
  fmt::print("  {:<58} {:>14}  {:>7}  {:>7}  {:>9}\n", "", "rate", "scalar", "bound", "ggx/none");
  for (const auto& [name, rate] : r)
    fmt::print("  {:<58} {:8.1f} Meval/s  {:6.2f}x  {:6.2f}x  {:8.2f}x\n", name, rate * 1e-6, rate / base,
               rate / bound, rate / ggx_none);
  const std::string spec = "opencl/" + model_label(ggx), gen = "opencl-generic/" + model_label(ggx);
  if (r.count(spec) && r.count(gen))
    fmt::print("specialized / generic ({}): {:.2f}x\n", model_label(ggx), r.at(spec) / r.at(gen));
  if (r.count(spec) && r.count(fast_name))
    fmt::print("opencl / fast-math all cores ({}): {:.2f}x\n", model_label(ggx), r.at(spec) / r.at(fast_name));
  return 0;
}
