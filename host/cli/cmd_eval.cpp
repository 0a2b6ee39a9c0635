// facet eval: one direction pair, a CSV of pairs, or a Disney-BRDF-Explorer-style slice as EXR.
#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "cl/session.h"
#include "cli/commands.h"
#include "core/parse.h"
#include "eval/evaluator.h"
#include "integrate/compensation.h"
#include "eval/slice.h"
#include "io/atomic_file.h"
#include "io/csv_pairs.h"
#include "io/exr_image.h"
#include "report/material_output.h"

namespace facet::cli {

namespace {

struct EvalArgs {
  MaterialFlags material;
  std::string wi, wo, csv, output, slice, precision = "float";
  long long size = 256;
  double phi_d = 90, phi_h = 0;
  bool generic = false, fast_math = false, json = false, compensate = false;
};

nlohmann::json rgb_json(const EvalResult& r, size_t i, int first_plane) {
  return {r.planes[(first_plane + 0) * r.n + i], r.planes[(first_plane + 1) * r.n + i],
          r.planes[(first_plane + 2) * r.n + i]};
}

void run_pair(const EvalArgs& a, const ResolvedMaterial& m, const EvalOptions& o, Evaluator& ev, bool verbose) {
  if (a.wi.empty() || a.wo.empty()) throw std::invalid_argument("--wi and --wo must be given together");
  Directions d;
  d.push(checked_direction(parse_triple(a.wi, "--wi", false), "--wi"),
         checked_direction(parse_triple(a.wo, "--wo", false), "--wo"));
  EvalOptions terms = o;
  terms.terms = true;
  const EvalResult r = ev.run(m, d, terms);
  using P = EvalResult;
  if (a.json) {
    nlohmann::json j{{"model", material_json(m)},
                     {"wi", {d.lx[0], d.ly[0], d.lz[0]}},
                     {"wo", {d.vx[0], d.vy[0], d.vz[0]}},
                     {"f", rgb_json(r, 0, P::TERM_PLANES)},
                     {"D", r.term(P::D, 0)},
                     {"G1_wo", r.term(P::G1V, 0)},
                     {"G1_wi", r.term(P::G1L, 0)},
                     {"G", r.term(P::G, 0)},
                     {"F", rgb_json(r, 0, P::FR)},
                     {"precision", a.precision},
                     {"variant", r.variant}};
    fmt::print("{}\n", j.dump(2));
    return;
  }
  if (verbose) fmt::print("variant  {}\n", r.variant);
  fmt::print("model    {}\n", material_summary(m));
  fmt::print("wi       {:.9g} {:.9g} {:.9g}\nwo       {:.9g} {:.9g} {:.9g}\n", d.lx[0], d.ly[0], d.lz[0], d.vx[0],
             d.vy[0], d.vz[0]);
  fmt::print("f        {:.9g} {:.9g} {:.9g}   (the BRDF, not times cos θ)\n", r.f(0, 0), r.f(0, 1), r.f(0, 2));
  fmt::print("D {:.9g}  G {:.9g}  G1(wo) {:.9g}  G1(wi) {:.9g}\n", r.term(P::D, 0), r.term(P::G, 0),
             r.term(P::G1V, 0), r.term(P::G1L, 0));
  fmt::print("F        {:.9g} {:.9g} {:.9g}\n", r.term(P::FR, 0), r.term(P::FG, 0), r.term(P::FB, 0));
}

// min, max, mean per channel and the count of non-finite values: the slice's summary.
nlohmann::json stats_json(const EvalResult& r) {
  nlohmann::json channels = nlohmann::json::array();
  size_t bad = 0;
  for (int c = 0; c < 3; ++c) {
    double lo = INFINITY, hi = -INFINITY, sum = 0;
    for (size_t i = 0; i < r.n; ++i) {
      const double v = r.f(i, c);
      if (!std::isfinite(v)) { ++bad; continue; }
      lo = std::min(lo, v), hi = std::max(hi, v), sum += v;
    }
    channels.push_back({{"min", lo}, {"max", hi}, {"mean", sum / double(r.n)}});
  }
  return {{"channels", channels}, {"non_finite", bad}};
}

void run_slice(const EvalArgs& a, const ResolvedMaterial& m, const EvalOptions& o, Session& s, Evaluator& ev,
               bool verbose) {
  check_integer_range("--size", a.size, 1, 8192);
  check_degrees("--phi-d", a.phi_d, -360, 360);
  check_degrees("--phi-h", a.phi_h, -360, 360);
  const int size = int(a.size);
  const Directions d = slice_directions(size, size, a.phi_d * M_PI / 180, a.phi_h * M_PI / 180);
  const EvalResult r = ev.run(m, d, o);
  Image img;
  img.width = img.height = size;
  img.channels = {"R", "G", "B"};
  img.pixels.resize(size_t(3) * r.n);
  for (size_t i = 0; i < r.n; ++i)
    for (int c = 0; c < 3; ++c) img.pixels[3 * i + c] = float(r.f(i, c));
  img.meta = {{"facet:model", material_json(m).dump()},
              {"facet:slice", fmt::format("x: theta_h 0..90 deg, y: theta_d 0..90 deg (top to bottom), "
                                          "phi_d {} deg, phi_h {} deg; value: f (not times cos)",
                                          a.phi_d, a.phi_h)},
              {"facet:variant", r.variant}};
  write_exr(a.slice, img);
  const auto stats = stats_json(r);
  if (a.json) {
    fmt::print("{}\n", nlohmann::json{{"model", material_json(m)}, {"output", a.slice}, {"width", a.size},
                                      {"height", a.size}, {"phi_d_deg", a.phi_d}, {"phi_h_deg", a.phi_h},
                                      {"evaluations", r.n}, {"seconds", r.seconds}, {"variant", r.variant},
                                      {"stats", stats}}
                           .dump(2));
    return;
  }
  if (verbose) fmt::print("variant  {}\n", r.variant);
  fmt::print("model    {}\n", material_summary(m));
  fmt::print("slice    {}x{}: theta_h along x, theta_d along y, phi_d {} deg, phi_h {} deg\n", a.size, a.size,
             a.phi_d, a.phi_h);
  fmt::print("device   {}  ({} evaluations in {:.3f} ms, {:.1f} Meval/s)\n", s.rt.info.name, r.n, r.seconds * 1e3,
             r.n / r.seconds * 1e-6);
  const char* names[] = {"R", "G", "B"};
  for (int c = 0; c < 3; ++c) {
    const auto& ch = stats["channels"][c];
    fmt::print("f.{}      min {:.6g}  max {:.6g}  mean {:.6g}\n", names[c], ch["min"].get<double>(),
               ch["max"].get<double>(), ch["mean"].get<double>());
  }
  fmt::print("non-finite values: {}\nwrote    {}\n", stats["non_finite"].get<size_t>(), a.slice);
}

void run_csv(const EvalArgs& a, const ResolvedMaterial& m, const EvalOptions& o, Evaluator& ev) {
  if (a.output.empty()) throw std::invalid_argument("--csv needs --output FILE.csv for the results");
  refuse_inputs_as_outputs({a.output}, {{a.csv, "the CSV of pairs"}});
  const Directions d = read_pairs_csv(a.csv);
  const EvalResult r = ev.run(m, d, o);
  write_pairs_csv(a.output, d, &r.planes[(r.terms ? EvalResult::TERM_PLANES : 0) * r.n]);
  if (a.json)
    fmt::print("{}\n", nlohmann::json{{"model", material_json(m)}, {"input", a.csv}, {"output", a.output},
                                      {"pairs", r.n}, {"seconds", r.seconds}, {"variant", r.variant}}
                           .dump(2));
  else
    fmt::print("model    {}\nwrote    {} pairs to {} ({:.3f} ms on the device)\n", material_summary(m), r.n,
               a.output, r.seconds * 1e3);
}

}  // namespace

void register_eval(CLI::App& app, GlobalOptions& global) {
  auto a = std::make_shared<EvalArgs>();
  auto* cmd = app.add_subcommand(
      "eval",
      "Evaluate a BRDF f(wi, wo) (not times cos θ): one pair (--wi, --wo), a CSV of pairs (--csv, --output), "
      "or a θh × θd slice written as EXR (--slice)");
  a->material.add_to(*cmd);
  cmd->add_option("--wi", a->wi, "Direction towards the light x,y,z (local frame, normal +z)")->group("Input");
  cmd->add_option("--wo", a->wo, "Direction towards the viewer x,y,z")->group("Input");
  cmd->add_option("--csv", a->csv, "CSV of pairs wi_x,wi_y,wi_z,wo_x,wo_y,wo_z")->group("Input");
  cmd->add_option("--output,-o", a->output, "Output CSV for --csv (wi, wo, f_r, f_g, f_b)")->group("Input");
  cmd->add_option("--slice", a->slice, "Write a θh × θd slice at --phi-d to this EXR")->group("Input");
  cmd->add_option("--size", a->size, "Slice resolution N (N×N), 1 to 8192 (default 256)")->group("Input");
  cmd->add_option("--phi-d", a->phi_d, "Slice φd in degrees, -360 to 360 (default 90)")->group("Input");
  cmd->add_option("--phi-h", a->phi_h, "Slice φh in degrees, -360 to 360 (default 0; anisotropic models)")->group("Input");
  cmd->add_option("--precision", a->precision, "float (default) or double (needs cl_khr_fp64)");
  cmd->add_flag("--generic", a->generic, "Use the generic kernel (model IDs at run time) instead of a specialized one");
  cmd->add_flag("--fast-math", a->fast_math, "Build with -cl-fast-relaxed-math");
  cmd->add_flag("--json", a->json, "Print JSON");
  cmd->add_flag("--compensate", a->compensate,
                "Add the Kulla-Conty multiple-scattering lobe, built from facet's own E(μ) table");
  cmd->callback([a, &global] {
    const int modes = int(!a->wi.empty() || !a->wo.empty()) + int(!a->csv.empty()) + int(!a->slice.empty());
    if (modes != 1) throw std::invalid_argument("give exactly one input: --wi/--wo, --csv or --slice");
    Material m = a->material.build();
    EvalOptions o;
    o.precision = parse_precision(a->precision);
    o.specialized = !a->generic;
    o.fast_math = a->fast_math;
    Session s(global.device);
    Evaluator ev(s.rt, s.cache);
    if (a->compensate) {
      Integrator in(s.rt, s.cache);
      add_compensation(m, in);
    }
    const ResolvedMaterial rm = resolve(m);  // once for the job
    if (global.verbose && !a->json) fmt::print("device   {} [{}]\n", s.rt.info.name, s.rt.info.platform_name);
    if (!a->slice.empty()) run_slice(*a, rm, o, s, ev, global.verbose);
    else if (!a->csv.empty()) run_csv(*a, rm, o, ev);
    else run_pair(*a, rm, o, ev, global.verbose);
  });
}

}  // namespace facet::cli
