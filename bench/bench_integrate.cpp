// Integration throughput and the cost of an E(μ, α) table.
//   build/bench_integrate [--benchmark_filter=REGEX]
// - Samples per second of every estimator (albedo of GGX + height-correlated Smith + Schlick,
//   α = 0.25, θo = 60°, 2^20 samples; device time of the integration and reduction kernels).
// - The 32×32 E(μ, α) table (plus E_avg per α) to a tolerance of 1e-5 and of 1e-6 (select.h: every
//   value on its own, each confirmed by an independent estimate): wall time in this process
//   (programs already built) and device time.
// - For comparison in the same run, the way Cycles regenerates its table: Monte Carlo with 1e6
//   samples per cell, here mc-ndf on the same device, timed on one row of 32 cells and scaled to 32
//   rows. Ratios are printed at the end.
// - Evaluation of the same model (eval.cl, 2^20 random pairs, specialized float program), for
//   each estimator's rate against it.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "cl/session.h"
#include "eval/evaluator.h"
#include "integrate/quantities.h"
#include "random_pairs.h"

using namespace facet;

namespace {
std::map<std::string, double> g_results;  // name → value, for the summary
std::map<std::string, std::vector<std::pair<double, double>>> g_table_runs;  // tolerance → (wall s, device s) per run
}

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Session session;
  Integrator in(session.rt, session.cache);
  Material m;  // ggx / smith-correlated / schlick, α = 0.25
  const Integral what{FACET_QUANTITY_ALBEDO, m, outgoing(60)};
  const size_t n = size_t(1) << 20;

  // The default material is grey (F0 = 0.04 in every channel), so that its specialized albedo
  // sums one channel (FACET_ONE_CHANNEL); a coloured F0 makes mc-vndf and eval do all three.
  Material coloured = m;
  coloured.f0 = {0.9, 0.5, 0.1};
  const auto estimator = [&](const std::string& name, const Integral& what, const Estimator& e) {
    benchmark::RegisterBenchmark(("estimator/" + name).c_str(), [&, name, what, e](benchmark::State& s) {
      in.run(what, e, 1024);  // warm-up: program build and first launch
      double seconds = 0;
      size_t samples = 0;
      for (auto _ : s) {
        const Estimate r = in.run(what, e, n);
        s.SetIterationTime(r.seconds);
        seconds += r.seconds, samples += r.samples;
      }
      s.SetItemsProcessed(int64_t(samples));
      g_results["samples/s " + name] = double(samples) / seconds;
    })->UseManualTime()->Unit(benchmark::kMillisecond);
  };
  for (const Estimator& e : all_estimators()) estimator(e.name(), what, e);
  estimator("mc-vndf-coloured", {FACET_QUANTITY_ALBEDO, coloured, outgoing(60)},
            {FACET_POINTS_RANDOM, FACET_SAMPLER_VNDF});

  // The same model evaluated at pairs: what an integrand evaluation costs without its sampler.
  Evaluator evaluator(session.rt, session.cache);
  const DevicePairs pairs(session.rt, bench::random_pairs(n), Precision::Float);
  cl::Buffer eval_out(session.rt.context, CL_MEM_WRITE_ONLY, 3 * n * sizeof(float));
  const auto evaluation = [&](const std::string& name, const std::string& key, const Material& mm) {
    benchmark::RegisterBenchmark(("eval/" + name).c_str(), [&, key, rm = resolve(mm)](benchmark::State& s) {
      evaluator.launch(rm, pairs, eval_out, {}).wait();  // warm-up
      double seconds = 0;
      for (auto _ : s) {
        const Launched ev = evaluator.launch(rm, pairs, eval_out, {});
        ev.wait();
        s.SetIterationTime(ev.seconds());
        seconds += ev.seconds();
      }
      s.SetItemsProcessed(int64_t(s.iterations()) * int64_t(n));
      g_results[key] = double(s.iterations()) * double(n) / seconds;
    })->UseManualTime()->Unit(benchmark::kMillisecond);
  };
  evaluation("same-model", "eval rate", m);
  evaluation("coloured", "eval rate coloured", coloured);

  Material table_m = m;
  table_m.fresnel = FACET_FRESNEL_NONE;
  for (double tol : {1e-5, 1e-6}) {
    const std::string key = fmt::format("{:.0e}", tol);
    benchmark::RegisterBenchmark(("table/32x32-to-" + key).c_str(), [&, tol, key](benchmark::State& s) {
      Effort eff;
      eff.tol = tol;
      albedo_table(in, table_m, 2, 2, eff);  // warm-up: every program the table uses
      for (auto _ : s) {
        const auto t0 = std::chrono::steady_clock::now();
        const AlbedoTable t = albedo_table(in, table_m, 32, 32, eff);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        double worst = 0;
        int short_of = 0;
        for (const auto& c : t.cells) worst = std::max(worst, c.e.error_estimate[0]), short_of += !c.tolerance->reached;
        for (const auto& c : t.averages) worst = std::max(worst, c.e.error_estimate[0]), short_of += !c.tolerance->reached;
        g_table_runs[key].push_back({wall, t.seconds});
        g_results["table worst error " + key] = worst, g_results["table short " + key] = short_of;
        s.SetIterationTime(wall);
      }
    })->UseManualTime()->Iterations(3)->Unit(benchmark::kMillisecond);
  }

  benchmark::RegisterBenchmark("table/one-row-mc-ndf-1e6-per-cell", [&](benchmark::State& s) {
    const Estimator mc{FACET_POINTS_RANDOM, FACET_SAMPLER_NDF};
    Material row = table_m;
    row.alpha_x = row.alpha_y = 0.25;
    in.run({FACET_QUANTITY_ALBEDO, row, outgoing(45)}, mc, 1024);  // warm-up
    for (auto _ : s) {
      const auto t0 = std::chrono::steady_clock::now();
      double worst = 0;
      for (int i = 0; i < 32; ++i) {
        const double mu = (i + 0.5) / 32;
        const Estimate e = in.run({FACET_QUANTITY_ALBEDO, row, {std::sqrt(1 - mu * mu), 0, mu}}, mc, 1000000);
        worst = std::max(worst, e.error_estimate[0]);
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      g_results["mc row wall s"] = wall, g_results["mc row worst cell error"] = worst;
      s.SetIterationTime(wall);
    }
  })->UseManualTime()->Iterations(2)->Unit(benchmark::kMillisecond);

  fmt::print("device: {}\n", session.rt.info.name);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();

  fmt::print("\nSamples per second (albedo, {} samples, device time), ratio to quadrature and to evaluation of "
             "the same model ({:.1f} Meval/s):\n",
             n, g_results.count("eval rate") ? g_results["eval rate"] * 1e-6 : NAN);
  const double quad = g_results.count("samples/s quadrature") ? g_results["samples/s quadrature"] : 0;
  const double eval = g_results.count("eval rate") ? g_results["eval rate"] : 0;
  for (const auto& [k, v] : g_results)
    if (k.rfind("samples/s ", 0) == 0)
      fmt::print("  {:<16} {:8.1f} Msamples/s  {:5.2f}x  {:5.2f}x eval\n", k.substr(10), v * 1e-6,
                 quad > 0 ? v / quad : NAN, eval > 0 ? v / eval : NAN);
  if (eval > 0 && g_results.count("samples/s mc-vndf"))
    fmt::print("  mc-vndf / eval: {:.2f}x (floor 0.25x: {})\n", g_results["samples/s mc-vndf"] / eval,
               g_results["samples/s mc-vndf"] / eval >= 0.25 ? "met" : "NOT met");
  if (g_results.count("eval rate coloured") && g_results.count("samples/s mc-vndf-coloured"))
    fmt::print("  mc-vndf / eval, coloured F0 (three channels summed): {:.1f} / {:.1f} = {:.2f}x\n",
               g_results["samples/s mc-vndf-coloured"] * 1e-6, g_results["eval rate coloured"] * 1e-6,
               g_results["samples/s mc-vndf-coloured"] / g_results["eval rate coloured"]);
  // RQMC against MC of the same sampler: the points' cost (Sobol' and Owen's hash against the PCG hash).
  for (const char* sampler : {"uniform", "cosine", "ndf", "vndf", "slope"}) {
    const std::string mc = fmt::format("samples/s mc-{}", sampler), rqmc = fmt::format("samples/s rqmc-{}", sampler);
    if (g_results.count(mc) && g_results.count(rqmc))
      fmt::print("  rqmc-{0} / mc-{0}: {1:.2f}x (floor 0.8x: {2})\n", sampler, g_results[rqmc] / g_results[mc],
                 g_results[rqmc] / g_results[mc] >= 0.8 ? "met" : "NOT met");
  }
  for (auto& [key, runs] : g_table_runs) {  // the run of median wall time (the first runs warm PoCL up)
    std::sort(runs.begin(), runs.end());
    g_results["table wall s " + key] = runs[runs.size() / 2].first;
    g_results["table device s " + key] = runs[runs.size() / 2].second;
    fmt::print("32x32 table to {}, wall s per run (sorted):", key);
    for (const auto& r : runs) fmt::print(" {:.3f}", r.first);
    fmt::print("\n");
  }
  for (const auto& [key, floor] : {std::pair<std::string, double>{"1e-05", 2.0}, {"1e-06", 1.0}}) {
    if (!g_results.count("table wall s " + key)) continue;
    fmt::print("32x32 E(mu, alpha) table + E_avg to {}: {:.3f} s wall (median) ({:.3f} s device, checks included), worst "
               "error estimate {:.1e}, {} values short of it; floor {} s: {}\n",
               key, g_results["table wall s " + key], g_results["table device s " + key],
               g_results["table worst error " + key], g_results["table short " + key], floor,
               g_results["table wall s " + key] <= floor ? "met" : "NOT met");
  }
  if (g_results.count("mc row wall s") && g_results.count("table wall s 1e-05")) {
    const double mc_table = 32 * g_results["mc row wall s"];
    fmt::print("Monte Carlo table at 1e6 samples per cell (Cycles' approach), from one row x 32: {:.1f} s, worst cell "
               "error estimate {:.1e}; the table to 1e-5 is {:.0f}x faster\n",
               mc_table, g_results["mc row worst cell error"], mc_table / g_results["table wall s 1e-05"]);
  }
  return 0;
}
