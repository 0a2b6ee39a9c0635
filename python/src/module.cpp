// facet._facet: the C++ host and its embedded kernels for Python (python/facet/__init__.py wraps
// it). Arrays arrive as C-contiguous (n, 3) / (n, 2) NumPy arrays of float32 or float64; a
// Context keeps its OpenCL runtime and built programs for the next call.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "check/check_report.h"
#include "core/field_error.h"
#include "cl/buffers.h"
#include "cl/session.h"
#include "eval/draw.h"
#include "eval/evaluator.h"
#include "integrate/compensation.h"
#include "integrate/integrator.h"
#include "integrate/request.h"
#include "report/integrate_output.h"
#include "io/exr_image.h"
#include "batch/frame_report.h"
#include "report/shade_json.h"
#include "shade/scene.h"
#include "shade/shader.h"

namespace py = pybind11;
using namespace facet;

namespace {

// A library field as the keyword of facet's Python functions that sets it.
std::string keyword_of(const std::string& field) {
  if (field == "tolerance") return "tol";
  if (field == "estimator") return "method";
  if (field == "channel override") return "channels";
  return field;
}

template <typename T>
using Array = py::array_t<T, py::array::c_style | py::array::forcecast>;

struct Context {
  explicit Context(const std::string& device) : session(device), evaluator(session.rt, session.cache),
                                                 drawer(session.rt, session.cache),
                                                 integrator(session.rt, session.cache),
                                                 shader(session.rt, session.cache) {}
  Session session;
  Evaluator evaluator;
  Drawer drawer;
  Integrator integrator;
  Shader shader;

  CompensationCache compensated;

  // A compensated material gets its Kulla-Conty table from facet's own integrals, once per
  // material for the context's life.
  Material ready(const Material& m) { return compensated.with_table(m, integrator); }

  // The eval kernels' output planes, (planes, n): f_r, f_g, f_b, or with terms the
  // FACET_TERM_LIST planes (D, G1(wo), G1(wi), G, F_r, F_g, F_b, f_r, f_g, f_b), wi = l, wo = v,
  // T the kernels' precision. The kernel reads the (n, 3) rows and writes the result where they
  // lie (CL_MEM_USE_HOST_PTR), or into the caller's array: on a CPU device nothing is copied,
  // and with `into` no new memory is touched either. Returns (planes, device seconds, the first
  // row with a NaN or infinite component or -1).
  template <typename T>
  py::tuple eval(const Material& m_in, const Array<T>& wi, const Array<T>& wo, bool terms, py::object into) {
    const ResolvedMaterial rm = resolve(ready(m_in));  // once for the call (validates)
    const size_t n = size_t(wi.shape(0));
    const Precision p = std::is_same_v<T, double> ? Precision::Double : Precision::Float;
    const int planes = terms ? EvalResult::TERM_PLANES + 3 : 3;
    // into: the caller's (planes, n) C-contiguous array of T (facet.eval's out=), or None.
    py::array_t<T> out = into.is_none() ? py::array_t<T>(std::vector<py::ssize_t>{planes, py::ssize_t(n)})
                                        : into.cast<py::array_t<T>>();
    // The cast makes a copy for another dtype or layout, and the result would then be lost.
    if ((!into.is_none() && out.ptr() != into.ptr()) || out.ndim() != 2 || out.shape(0) != planes ||
        size_t(out.shape(1)) != n || !(out.flags() & py::array::c_style))
      throw std::invalid_argument("out: expected channel-major storage of the result's shape and the kernels' dtype");
    if (n == 0) return py::make_tuple(out, 0.0, -1);
    std::vector<unsigned char> status(n);
    EvalOptions o;
    o.precision = p;
    o.terms = terms;
    double seconds = 0;
    {
      py::gil_scoped_release nogil;
      const DevicePairs pairs = DevicePairs::rows(session.rt, wi.data(), wo.data(), n, p, status.data());
      const size_t bytes = size_t(planes) * n * sizeof(T);
      cl::Buffer buf(session.rt.context, CL_MEM_WRITE_ONLY | CL_MEM_USE_HOST_PTR, bytes, out.mutable_data());
      const Launched ev = evaluator.launch(rm, pairs, buf, o);
      // Mapping makes the device's writes visible in the host memory (a no-op on a CPU device).
      for (const cl::Buffer* b : {static_cast<const cl::Buffer*>(&buf), &pairs.status}) {
        void* mapped = session.rt.queue.enqueueMapBuffer(*b, CL_FALSE, CL_MAP_READ, 0, b == &buf ? bytes : n);
        session.rt.queue.enqueueUnmapMemObject(*b, mapped);
      }
      session.rt.queue.finish();
      seconds = ev.seconds();
    }
    // The first row the kernel flagged (kernels/eval.cl: a NaN or infinity, or a zero direction).
    const auto bad = std::find_if(status.begin(), status.end(), [](unsigned char c) { return c != 0; });
    return py::make_tuple(out, seconds, bad == status.end() ? -1 : bad - status.begin());
  }

  // bench/bench_python.py's baseline: the device time of the planes kernel (bench_eval's
  // kernel-only rate) on the same pairs, uploaded first.
  double planes_kernel_seconds(const Material& m, const Array<float>& wi, const Array<float>& wo) {
    Directions d;
    const float* l = wi.data();
    const float* v = wo.data();
    for (size_t i = 0; i < size_t(wi.shape(0)); ++i)
      d.push({l[3 * i], l[3 * i + 1], l[3 * i + 2]}, {v[3 * i], v[3 * i + 1], v[3 * i + 2]});
    py::gil_scoped_release nogil;
    const DevicePairs pairs(session.rt, d, Precision::Float);
    cl::Buffer buf(session.rt.context, CL_MEM_WRITE_ONLY, 3 * d.size() * sizeof(float));
    const ResolvedMaterial rm = resolve(ready(m));
    evaluator.launch(rm, pairs, buf, EvalOptions{}).wait();  // the output's first touch
    const Launched ev = evaluator.launch(rm, pairs, buf, EvalOptions{});
    ev.wait();
    return ev.seconds();
  }

  // Directions drawn at views wo (n, 3) from points u (n, 2), both read in place: (4, n) planes
  // l.x, l.y, l.z, density.
  py::array_t<float> sample(const Material& m, const std::string& sampler, const Array<float>& wo, const Array<float>& u) {
    const facet_sampler s = parse_draw_sampler(sampler);
    const size_t n = size_t(wo.shape(0));
    py::array_t<float> out(std::vector<py::ssize_t>{4, py::ssize_t(n)});
    py::gil_scoped_release nogil;
    drawer.draw(m, s, n, wo.data(), u.data(), out.mutable_data());
    return out;
  }

  // The density of directions wi at views wo, (n, 3) rows both, read in place: (n,).
  py::array_t<float> pdf(const Material& m, const std::string& sampler, const Array<float>& wo, const Array<float>& wi) {
    const facet_sampler s = parse_draw_sampler(sampler);
    const size_t n = size_t(wo.shape(0));
    py::array_t<float> out(std::vector<py::ssize_t>{py::ssize_t(n)});
    py::gil_scoped_release nogil;
    drawer.pdf(m, s, n, wo.data(), wi.data(), out.mutable_data());
    return out;
  }

  // The fields of `facet integrate --json`, as JSON text.
  std::string integrate(const Material& m, const std::string& quantity, const std::vector<double>& thetas,
                        const std::string& method, long long samples, double tol, const std::string& precision) {
    check_request_quantity(quantity);
    check_samples(samples);
    IntegrateRequest r;
    r.quantity = quantity;
    r.material = ready(m);
    r.thetas = thetas;
    r.effort.estimator = parse_estimator(method);
    r.effort.samples = size_t(samples);
    r.effort.options.precision = parse_precision(precision);
    r.tol = tol;
    py::gil_scoped_release nogil;
    return integrate_json(run_request(integrator, r)).dump();
  }
};

// `count` planes of h × w floats as a (count, h, w) array.
template <typename T>
py::array_t<T> planes_array(const std::vector<T>& planes, size_t count, int h, int w) {
  py::array_t<T> a(std::vector<py::ssize_t>{py::ssize_t(count), h, w});
  std::copy(planes.begin(), planes.begin() + std::ptrdiff_t(count * size_t(h) * size_t(w)), a.mutable_data());
  return a;
}

// A G-buffer from role name -> C-contiguous float32 (h, w, components) arrays (facet.shade checks
// the names, shapes and the roles a frame needs).
GBuffer gbuffer_of(const py::dict& arrays) {
  GBuffer g;
  for (const auto& [key, value] : arrays) {
    const std::string name = key.cast<std::string>();
    const auto role = std::find_if(roles().begin(), roles().end(), [&](const RoleInfo& r) { return name == r.name; });
    if (role == roles().end()) throw std::invalid_argument(fmt::format("gbuffer: unknown role '{}'", name));
    const auto a = value.cast<Array<float>>();
    const int h = int(a.shape(0)), w = int(a.shape(1)), k = role->components;
    if (a.ndim() != 3 || a.shape(2) != k || (g.width && (w != g.width || h != g.height)))
      throw std::invalid_argument(fmt::format("gbuffer['{}']: expected shape ({}, {}, {})", name, g.height, g.width, k));
    g.width = w, g.height = h;
    auto& planes = g.planes[role->role];
    planes.assign(size_t(k), std::vector<float>(g.pixels()));
    const float* src = a.data();
    for (size_t i = 0; i < g.pixels(); ++i)
      for (int c = 0; c < k; ++c) planes[size_t(c)][i] = src[i * size_t(k) + size_t(c)];
  }
  return g;
}

// Every channel of an EXR: name -> (h, w) float32, row 0 at the top.
py::dict read_exr_channels(const std::string& path) {
  Image img;
  {
    py::gil_scoped_release nogil;
    img = read_exr(path);
  }
  const size_t n = size_t(img.width) * size_t(img.height), nc = img.channels.size();
  py::dict d;
  for (size_t c = 0; c < nc; ++c) {
    py::array_t<float> a(std::vector<py::ssize_t>{img.height, img.width});
    float* dst = a.mutable_data();
    for (size_t i = 0; i < n; ++i) dst[i] = img.pixels[i * nc + c];
    d[py::str(img.channels[c])] = a;
  }
  return d;
}

struct ShadeArgs {
  std::string scene;  // a path, or a scene file's text
  bool scene_is_path = true;
  std::vector<std::string> paths;  // G-buffer EXRs (pass files), or empty: arrays
  std::vector<std::string> channels;  // ROLE=CHANNEL[,CHANNEL...] overrides for the files
  bool aov = false, generic = false;
  std::string env_method = "reference";
  long long spp = 64, max_spp = 4096;
  double tol = 0;
};

// One frame shaded as `facet shade` shades it: the fields of its --json report for the frame
// (report/shade_json.h) as JSON text, and the planes as (count, h, w) arrays.
py::tuple shade_frame(Shader& shader, const ShadeArgs& a, const py::dict& arrays) {
  Scene scene;
  try {  // the parser's errors name the field: bad arguments here
    scene = a.scene_is_path ? read_scene(a.scene) : parse_scene(a.scene, "scene");
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  for (const auto& c : a.channels) apply_channel_override(scene.channels, c);
  ShadeOptions o;
  o.aovs = a.aov;
  o.specialized = !a.generic;
  o.env = environment_options(a.env_method, a.spp, a.tol, a.max_spp);
  GBuffer g;
  if (a.paths.empty()) g = gbuffer_of(arrays);
  ShadeResult r;
  {
    py::gil_scoped_release nogil;
    if (!a.paths.empty()) g = read_gbuffer(std::vector<std::filesystem::path>(a.paths.begin(), a.paths.end()), scene.channels);
    r = shader.shade(scene, std::move(g), o);
  }
  const int h = r.height, w = r.width;
  py::dict images;
  images["rgba"] = planes_array(r.rgba, 4, h, w);
  images["aov"] = r.aov.empty() ? py::object(py::none()) : py::object(planes_array(r.aov, FACET_AOV_COUNT, h, w));
  images["status"] = planes_array(r.status, 1, h, w);
  const bool per_pixel = r.environment && !r.environment->error.empty();
  images["relative_error"] = per_pixel ? py::object(planes_array(r.environment->error, 1, h, w)) : py::object(py::none());
  images["passes"] = per_pixel ? py::object(planes_array(r.environment->passes, 1, h, w)) : py::object(py::none());
  return py::make_tuple(frame_json(summarize(r)).dump(), images);
}

// `facet check --json`'s report, as JSON text; written to report_dir too unless it is empty.
std::string check(Session& session, const std::string& model, const std::string& precision, bool full,
                  bool integrals, const std::string& report_dir) {
  CheckOptions o;
  o.set_precisions(precision);
  check_model_filter(model, full, "model", "full=True");
  o.full = full;
  o.model_filter = model;
  py::gil_scoped_release nogil;
  const CheckOutcome c = run_full_check(session, o, integrals);
  if (!report_dir.empty()) write_check_report(report_dir, c);
  return check_outcome_json(c).dump();
}

// The scene parser's errors (std::runtime_error, naming the field) are bad arguments here.
Material material_from_json(const std::string& text) {
  try {
    return parse_material_json(text, "facet.Material", "material");
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
}

Material material_from_scene(const std::string& path, int id) {
  const Scene s = read_scene(path);
  const auto it = s.materials.find(id);
  if (it == s.materials.end()) {
    std::string ids;
    for (const auto& [k, v] : s.materials) ids += (ids.empty() ? "" : ", ") + std::to_string(k);
    throw std::invalid_argument(fmt::format("{}: no material id {}; the scene has {}", path, id, ids));
  }
  return it->second;
}

}  // namespace

PYBIND11_MODULE(_facet, mod) {
  mod.doc() = "facet's C++ host and OpenCL kernels (use the facet package)";
  mod.attr("version") = FACET_VERSION;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const FieldConflict& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const FieldError& e) {  // the library's field, as the keyword that sets it
      PyErr_SetString(PyExc_ValueError, fmt::format("{}: {}", keyword_of(e.field), e.detail).c_str());
    } catch (const std::invalid_argument& e) {  // ParameterError too
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  py::class_<Material>(mod, "Material")
      .def_static("from_json", &material_from_json)
      .def_static("from_scene", &material_from_scene)
      .def_property_readonly("label", [](const Material& m) { return model_label(m); })
      .def_property_readonly("alpha", [](const Material& m) { return py::make_tuple(m.alpha_x, m.alpha_y); })
      .def_property_readonly("compensate", [](const Material& m) { return m.compensate; });
  py::class_<Context>(mod, "Context")
      .def(py::init<const std::string&>(), py::arg("device") = "")
      .def_property_readonly("device", [](const Context& c) { return c.session.rt.info.name; })
      .def("eval_f32", &Context::eval<float>)
      .def("eval_f64", &Context::eval<double>)
      .def_property_readonly_static("term_planes", [](py::object) {
        py::dict d;  // the planes of eval's result with terms: name -> (first plane, count)
        d["D"] = py::make_tuple(int(EvalResult::D), 1);
        d["G1_wo"] = py::make_tuple(int(EvalResult::G1V), 1);
        d["G1_wi"] = py::make_tuple(int(EvalResult::G1L), 1);
        d["G"] = py::make_tuple(int(EvalResult::G), 1);
        d["F"] = py::make_tuple(int(EvalResult::FR), 3);
        d["f"] = py::make_tuple(int(EvalResult::TERM_PLANES), 3);
        return d;
      })
      .def("_planes_kernel_seconds", &Context::planes_kernel_seconds)
      .def("sample", &Context::sample)
      .def("pdf", &Context::pdf)
      .def("integrate", &Context::integrate)
      .def("shade", [](Context& c, const ShadeArgs& a, const py::dict& arrays) { return shade_frame(c.shader, a, arrays); })
      .def("check", [](Context& c, const std::string& model, const std::string& precision, bool full, bool integrals,
                       const std::string& report_dir) { return check(c.session, model, precision, full, integrals, report_dir); });
  py::class_<ShadeArgs>(mod, "ShadeArgs")
      .def(py::init<>())
      .def_readwrite("scene", &ShadeArgs::scene)
      .def_readwrite("scene_is_path", &ShadeArgs::scene_is_path)
      .def_readwrite("paths", &ShadeArgs::paths)
      .def_readwrite("channels", &ShadeArgs::channels)
      .def_readwrite("aov", &ShadeArgs::aov)
      .def_readwrite("generic", &ShadeArgs::generic)
      .def_readwrite("env_method", &ShadeArgs::env_method)
      .def_readwrite("spp", &ShadeArgs::spp)
      .def_readwrite("max_spp", &ShadeArgs::max_spp)
      .def_readwrite("tol", &ShadeArgs::tol);
  mod.def("read_exr", &read_exr_channels);
  // "float" or "double", checked as the CLI checks --precision (the caller picks the arrays' dtype).
  mod.def("check_precision", [](const std::string& p) { parse_precision(p); });
  mod.attr("samplers") = py::tuple(py::cast(draw_sampler_names()));
  py::dict role_components;  // the G-buffer roles facet.shade takes, and their component counts
  for (const auto& r : roles()) role_components[r.name] = r.components;
  mod.attr("roles") = role_components;
  py::list aov_channels;
#define FACET_AOV_NAME_(e, s) aov_channels.append(s);
  FACET_AOV_LIST(FACET_AOV_NAME_)
#undef FACET_AOV_NAME_
  mod.attr("aov_channels") = aov_channels;
}
