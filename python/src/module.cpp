// facet._facet: the C++ host and its embedded kernels for Python (python/facet/__init__.py wraps
// it). Arrays arrive as C-contiguous (n, 3) / (n, 2) NumPy arrays of float32 or float64; a
// Context keeps its OpenCL runtime and built programs for the next call.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "cl/buffers.h"
#include "cl/session.h"
#include "eval/draw.h"
#include "eval/evaluator.h"
#include "integrate/compensation.h"
#include "integrate/integrator.h"
#include "integrate/request.h"
#include "report/integrate_output.h"
#include "shade/scene.h"

namespace py = pybind11;
using namespace facet;

namespace {

template <typename T>
using Array = py::array_t<T, py::array::c_style | py::array::forcecast>;

// The columns of an (n, k) array as k planes of float (the kernels' structure of arrays).
template <typename T>
std::vector<std::vector<T>> planes_of(const Array<T>& a, int k) {
  const size_t n = size_t(a.shape(0));
  std::vector<std::vector<T>> p(static_cast<size_t>(k));
  for (auto& plane : p) plane.resize(n);
  const T* src = a.data();
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < k; ++c) p[size_t(c)][i] = src[i * size_t(k) + size_t(c)];
  return p;
}

// k planes of n values as an (n, k) array (k = 1: shape (n,)).
template <typename T, typename S>
py::array_t<T> array_of(const S* planes, size_t n, int k) {
  const std::vector<py::ssize_t> shape = k == 1 ? std::vector<py::ssize_t>{py::ssize_t(n)}
                                                : std::vector<py::ssize_t>{py::ssize_t(n), py::ssize_t(k)};
  py::array_t<T> out(shape);
  T* dst = out.mutable_data();
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < k; ++c) dst[i * size_t(k) + size_t(c)] = T(planes[size_t(c) * n + i]);
  return out;
}

struct Context {
  explicit Context(const std::string& device) : session(device), evaluator(session.rt, session.cache),
                                                 drawer(session.rt, session.cache),
                                                 integrator(session.rt, session.cache) {}
  Session session;
  Evaluator evaluator;
  Drawer drawer;
  Integrator integrator;

  // A compensated material gets its Kulla-Conty table from facet's own integrals (once per
  // material object: the caller keeps the result).
  Material ready(const Material& m) {
    Material r = m;
    if (r.compensate && r.ms_eavg == 0) add_compensation(r, integrator);
    return r;
  }

  // f (n, 3), and with terms D, G1(wo), G1(wi), G, F (n, 3): wi = l, wo = v.
  template <typename T>
  py::dict eval(const Material& m_in, const Array<T>& wi, const Array<T>& wo, bool terms, bool dbl) {
    const Material m = ready(m_in);
    validate(m);
    const size_t n = size_t(wi.shape(0));
    const Precision p = dbl ? Precision::Double : Precision::Float;
    EvalOptions o;
    o.precision = p;
    o.terms = terms;
    DevicePairs pairs(session.rt, Directions{}, p);
    pairs.n = n;
    py::dict out;
    if (n == 0) {
      out["f"] = py::array_t<T>(std::vector<py::ssize_t>{0, 3});
      return out;
    }
    auto upload_planes = [&](const Array<T>& a, cl::Buffer* dst) {
      const auto pl = planes_of<T>(a, 3);
      for (int c = 0; c < 3; ++c) {
        if (dbl) {
          std::vector<double> d(pl[size_t(c)].begin(), pl[size_t(c)].end());
          dst[c] = cl::Buffer(session.rt.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, n * sizeof(double), d.data());
        } else {
          std::vector<float> f(pl[size_t(c)].begin(), pl[size_t(c)].end());
          dst[c] = cl::Buffer(session.rt.context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, n * sizeof(float), f.data());
        }
      }
    };
    {
      py::gil_scoped_release nogil;
      upload_planes(wi, pairs.l);
      upload_planes(wo, pairs.v);
    }
    const int planes = terms ? EvalResult::TERM_PLANES + 3 : 3;
    const size_t bytes = size_t(planes) * n * (dbl ? sizeof(double) : sizeof(float));
    cl::Buffer buf(session.rt.context, CL_MEM_WRITE_ONLY, bytes);
    std::vector<T> host(size_t(planes) * n);
    double seconds = 0;
    {
      py::gil_scoped_release nogil;
      const Launched ev = evaluator.launch(resolve(m), pairs, buf, o);
      if (dbl == std::is_same_v<T, double>) {
        session.rt.queue.enqueueReadBuffer(buf, CL_TRUE, 0, bytes, host.data());
      } else if (dbl) {
        std::vector<double> d(host.size());
        session.rt.queue.enqueueReadBuffer(buf, CL_TRUE, 0, bytes, d.data());
        std::copy(d.begin(), d.end(), host.begin());
      } else {
        std::vector<float> f(host.size());
        session.rt.queue.enqueueReadBuffer(buf, CL_TRUE, 0, bytes, f.data());
        std::copy(f.begin(), f.end(), host.begin());
      }
      seconds = ev.seconds();
    }
    const T* base = host.data();
    out["f"] = array_of<T>(base + (terms ? EvalResult::TERM_PLANES : 0) * n, n, 3);
    if (terms) {
      out["D"] = array_of<T>(base + EvalResult::D * n, n, 1);
      out["G1_wo"] = array_of<T>(base + EvalResult::G1V * n, n, 1);
      out["G1_wi"] = array_of<T>(base + EvalResult::G1L * n, n, 1);
      out["G"] = array_of<T>(base + EvalResult::G * n, n, 1);
      out["F"] = array_of<T>(base + EvalResult::FR * n, n, 3);
    }
    out["seconds"] = seconds;
    return out;
  }

  py::tuple sample(const Material& m, const std::string& sampler, const Array<float>& wo, const Array<float>& u) {
    const facet_sampler s = parse_draw_sampler(sampler);
    const size_t n = size_t(wo.shape(0));
    const auto o = planes_of<float>(wo, 3), uv = planes_of<float>(u, 2);
    const float* op[3] = {o[0].data(), o[1].data(), o[2].data()};
    DrawResult r;
    {
      py::gil_scoped_release nogil;
      r = drawer.draw(m, s, n, op, uv[0].data(), uv[1].data());
    }
    return py::make_tuple(array_of<float>(r.planes.data(), n, 3), array_of<float>(r.planes.data() + 3 * n, n, 1));
  }

  py::array_t<float> pdf(const Material& m, const std::string& sampler, const Array<float>& wo, const Array<float>& wi) {
    const facet_sampler s = parse_draw_sampler(sampler);
    const size_t n = size_t(wo.shape(0));
    const auto o = planes_of<float>(wo, 3), l = planes_of<float>(wi, 3);
    const float* op[3] = {o[0].data(), o[1].data(), o[2].data()};
    const float* lp[3] = {l[0].data(), l[1].data(), l[2].data()};
    DrawResult r;
    {
      py::gil_scoped_release nogil;
      r = drawer.pdf(m, s, n, op, lp);
    }
    return array_of<float>(r.planes.data(), n, 1);
  }

  // The fields of `facet integrate --json`, as JSON text.
  std::string integrate(const Material& m, const std::string& quantity, const std::vector<double>& thetas,
                        const std::string& method, size_t samples, double tol, bool dbl) {
    check_request_quantity(quantity);
    IntegrateRequest r;
    r.quantity = quantity;
    r.material = ready(m);
    r.thetas = thetas;
    r.effort.estimator = parse_estimator(method);
    r.effort.samples = samples;
    r.effort.options.precision = dbl ? Precision::Double : Precision::Float;
    r.tol = tol;
    py::gil_scoped_release nogil;
    return integrate_json(run_request(integrator, r)).dump();
  }
};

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
    } catch (const std::invalid_argument& e) {  // ParameterError and FieldError too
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
      .def("sample", &Context::sample)
      .def("pdf", &Context::pdf)
      .def("integrate", &Context::integrate);
}
