"""facet: microfacet BRDFs on OpenCL devices, on NumPy arrays.

    import numpy as np, facet
    m = facet.Material(ndf="ggx", alpha=0.3, fresnel="conductor")
    wi = np.array([[0.3, 0.0, 0.95]]); wo = np.array([[-0.2, 0.1, 0.97]])
    f = facet.eval(m, wi, wo)                      # (1, 3): f_r, f_g, f_b (not times cos)
    wi, pdf = facet.sample(m, wo, np.random.rand(1, 2), sampler="vndf")
    facet.integrate(m, "albedo", theta=60)["value"]

Directions are unit vectors in the local frame (z the normal), arrays of shape (..., 3); wi is
the light direction l, wo the view v. The kernels and the C++ host are those of the facet CLI;
a Context keeps the device and every program built, so a second call builds nothing.
"""
import json as _json
import math as _math
import os as _os

import numpy as _np

from . import _facet

__all__ = ["Context", "Material", "eval", "sample", "pdf", "integrate", "shade", "check", "read_exr", "default_context",
           "version"]
version = _facet.version

SAMPLERS = _facet.samplers  # uniform, cosine, ndf, vndf: the integrators' samplers


class Context:
    """An OpenCL device with its built programs. device: as `facet --device` takes it ("" picks
    the first CPU device, else the first device)."""

    def __init__(self, device=""):
        self._c = _facet.Context(device)

    @property
    def device(self):
        return self._c.device


_default = None


def default_context():
    """The Context the module-level functions use, opened at the first call."""
    global _default
    if _default is None:
        _default = Context()
    return _default


class Material:
    """A BRDF, with the fields, defaults, ranges and messages of a scene file's material:
    ndf, masking, fresnel, alpha | roughness, alpha_y, exponent, nu, nv, f0, ior, eta, k,
    diffuse (a Lambert base's albedo), compensate (Kulla-Conty). Colours take a number or
    [r, g, b]. A bad value raises ValueError naming the field and its range."""

    def __init__(self, ndf="ggx", **fields):
        spec = {"ndf": ndf}
        for key, value in fields.items():
            if isinstance(value, _np.ndarray):
                value = value.tolist()
            elif isinstance(value, _np.generic):
                value = value.item()
            spec[key] = value
        for key, value in spec.items():
            if isinstance(value, float) and not _math.isfinite(value):
                raise ValueError(f"facet.Material: material.{key}: {value} is not a finite number")
        try:
            text = _json.dumps(spec, allow_nan=False)
        except (TypeError, ValueError) as e:
            raise ValueError(f"facet.Material: {e}") from None
        self._fields = spec
        self._m = _facet.Material.from_json(text)

    @classmethod
    def from_scene(cls, path, id):
        """Material `id` of a scene file, as `facet shade` reads it."""
        self = cls.__new__(cls)
        self._fields = None
        self._m = _facet.Material.from_scene(str(path), int(id))
        return self

    @property
    def label(self):
        """"ndf/masking/fresnel" (+ "+lambert")."""
        return self._m.label

    def __repr__(self):
        if self._fields is None:
            return f"facet.Material({self.label})"
        args = ", ".join(f"{k}={v!r}" for k, v in self._fields.items())
        return f"facet.Material({args})"


def _material(m):
    if not isinstance(m, Material):
        raise TypeError(f"material: expected a facet.Material, not {type(m).__name__}")
    return m._m


def _nonfinite(name, arr):
    bad = _np.argwhere(~_np.isfinite(arr))[0]
    return ValueError(f"{name}: expected finite values; {name}[{', '.join(map(str, bad))}] is {arr[tuple(bad)]}")


def _directions(name, a, dtype=None, width=3, check_finite=True):
    """a as a C-contiguous (n, width) array and its leading shape; ValueError naming `name`.
    check_finite=False leaves the test of NaN and infinities to the caller (eval's kernel)."""
    arr = _np.asarray(a)
    if arr.dtype not in (_np.float32, _np.float64):
        if not _np.issubdtype(arr.dtype, _np.number):
            raise ValueError(f"{name}: expected a float32 or float64 array, not {arr.dtype}")
        arr = arr.astype(_np.float64)
    if arr.ndim == 0 or arr.shape[-1] != width:
        raise ValueError(f"{name}: expected an array of shape (..., {width}), not {arr.shape}")
    if dtype is not None:
        arr = arr.astype(dtype, copy=False)
    if check_finite and not _np.all(_np.isfinite(arr)):
        raise _nonfinite(name, arr)
    lead = arr.shape[:-1]
    return _np.ascontiguousarray(arr.reshape(-1, width)), lead


def _same_shape(names, leads):
    if len(set(leads)) != 1:
        shapes = ", ".join(f"{n} {s + (3,)}" for n, s in zip(names, leads))
        raise ValueError(f"{' and '.join(names)}: expected the same shape, not {shapes}")


def eval(material, wi, wo, terms=False, precision="float", out=None, context=None):
    """f(wi, wo) per channel, shape (..., 3) (the BRDF, not times cos θ). With terms=True, a
    dict of f, D, G1_wo, G1_wi, G (shape (...)) and F (..., 3). precision: "float" or "double"
    (the kernels' precision; needs cl_khr_fp64). The result has the inputs' dtype (float64 when
    they differ). C-contiguous inputs of the kernels' precision are read in place; the results
    are views of channel-major storage (np.ascontiguousarray gives C order). out: an earlier
    result of the same shape and dtype (without terms) to write into, which saves allocating
    and first touching new memory on repeated calls. The directions need not be unit vectors
    (they are normalized, as the CLI normalizes its own); a zero or non-finite one raises
    ValueError naming its element."""
    _facet.check_precision(str(precision))
    li, lead_i = _directions("wi", wi, check_finite=False)
    vo, lead_o = _directions("wo", wo, check_finite=False)
    _same_shape(("wi", "wo"), (lead_i, lead_o))
    dtype = _np.float64 if _np.float64 in (li.dtype, vo.dtype) else _np.float32
    kernel = _np.float64 if precision == "double" else _np.float32
    into = None
    if out is not None:
        if terms:
            raise ValueError("out: only without terms")
        if not isinstance(out, _np.ndarray) or out.shape != lead_i + (3,) or out.dtype != kernel:
            got = f"{out.shape} {out.dtype}" if isinstance(out, _np.ndarray) else type(out).__name__
            raise ValueError(f"out: expected a {_np.dtype(kernel).name} array of shape {lead_i + (3,)}, not {got}")
        into = _np.moveaxis(out, -1, 0).reshape(3, -1)  # a view when out is channel-major
        if not _np.shares_memory(into, out) or not into.flags.c_contiguous:
            raise ValueError("out: expected channel-major storage, as eval returns it (an earlier result)")
    ctx = (context or default_context())._c
    run = ctx.eval_f64 if kernel == _np.float64 else ctx.eval_f32
    planes, _, bad = run(_material(material), _np.ascontiguousarray(li, kernel), _np.ascontiguousarray(vo, kernel),
                         bool(terms), into)
    if bad >= 0:  # the kernel flags rows with a NaN or an infinity, or a direction of no length
        for name, arr in (("wi", li), ("wo", vo)):
            if not _np.all(_np.isfinite(arr[bad])):
                raise _nonfinite(name, arr.reshape(lead_i + (3,)))
        index = ", ".join(map(str, _np.unravel_index(bad, lead_i))) if lead_i else ""
        for name, arr in (("wi", li), ("wo", vo)):
            if not _np.any(arr[bad]):
                raise ValueError(f"{name}: expected directions of nonzero length; {name}[{index}] is {arr[bad]}")
        raise ValueError(f"wi, wo: wi[{index}] = {li[bad]} or wo[{index}] = {vo[bad]} is too short to normalize "
                         "in the kernels' precision")
    if out is not None:
        return out
    planes = planes.astype(dtype, copy=False)

    def view(name):
        first, count = _facet.Context.term_planes[name] if terms else (0, 3)
        if count == 1:
            return planes[first].reshape(lead_i)
        return _np.moveaxis(planes[first:first + count].reshape((count,) + lead_i), 0, -1)

    if not terms:
        return view("f")
    return {k: view(k) for k in ("f", "D", "G1_wo", "G1_wi", "G", "F")}


def sample(material, wo, u, sampler="vndf", context=None):
    """Directions wi drawn at views wo from points u in [0, 1)², by one of the samplers of
    `facet integrate` (uniform, cosine, ndf, vndf: GGX's visible normals), with their density
    per solid angle: (wi (..., 3), pdf (...)), float32 (wi a view of channel-major storage, as
    eval's results). A point that draws no direction above the horizon gives wi = 0 and pdf = 0."""
    vo, lead_o = _directions("wo", wo, _np.float32)
    uu, lead_u = _directions("u", u, _np.float32, width=2)
    if lead_o != lead_u:
        raise ValueError(f"wo and u: expected the same leading shape, not wo {lead_o + (3,)}, u {lead_u + (2,)}")
    if uu.size and (uu.min() < 0 or uu.max() > 1):
        raise ValueError("u: expected values in [0, 1]")
    planes = (context or default_context())._c.sample(_material(material), str(sampler), vo, uu)
    return _np.moveaxis(planes[:3].reshape((3,) + lead_o), 0, -1), planes[3].reshape(lead_o)


def pdf(material, wo, wi, sampler="vndf", context=None):
    """The density per solid angle of directions wi at views wo under `sampler` (the density
    `sample` returns for the directions it draws): shape (...), float32; 0 below either
    horizon."""
    vo, lead_o = _directions("wo", wo, _np.float32)
    li, lead_i = _directions("wi", wi, _np.float32)
    _same_shape(("wo", "wi"), (lead_o, lead_i))
    return (context or default_context())._c.pdf(_material(material), str(sampler), vo, li).reshape(lead_o)


def integrate(material, quantity="albedo", theta=0.0, method="quadrature", samples=65536, tol=0.0,
              precision="float", context=None):
    """A hemisphere integral as `facet integrate --json` reports it: quantity ndf (∫D cos dω),
    furnace or albedo (at θo = theta degrees; a list gives one value each), avg-albedo (E_avg)
    or table; method an estimator name (quadrature, rqmc-vndf, mc-ndf, ...); tol > 0: every
    value to that error. Returns the dict of --json (value, error_estimate, samples, seconds,
    estimator, ...)."""
    thetas = [float(t) for t in _np.atleast_1d(theta)]
    text = (context or default_context())._c.integrate(_material(material), quantity, thetas, method, int(samples),
                                                       float(tol), str(precision))
    return _json.loads(text)


def read_exr(path):
    """Every channel of an EXR's first part as {name: (height, width) float32}, row 0 at the
    top: to build a G-buffer dict for shade, or to compare with a renderer's passes (shade
    itself searches every part of a file)."""
    return _facet.read_exr(_os.fspath(path))


def _gbuffer_arrays(gbuffer):
    """role name -> C-contiguous float32 (h, w, components) arrays; ValueError naming the role."""
    roles = _facet.roles
    out, size = {}, None
    for name, a in gbuffer.items():
        if name not in roles:
            raise ValueError(f"gbuffer: unknown role '{name}'; expected one of: {', '.join(roles)}")
        k = roles[name]
        arr = _np.asarray(a)
        if not _np.issubdtype(arr.dtype, _np.number):
            raise ValueError(f"gbuffer['{name}']: expected a numeric array, not {arr.dtype}")
        if k == 1 and arr.ndim == 2:
            arr = arr[..., None]
        want = "(height, width)" + ("" if k == 1 else f" + ({k},)")
        if arr.ndim != 3 or arr.shape[2] != k or 0 in arr.shape:
            raise ValueError(f"gbuffer['{name}']: expected shape {want}, not {_np.shape(a)}")
        if size is not None and arr.shape[:2] != size:
            raise ValueError(f"gbuffer['{name}']: {arr.shape[:2]} differs from the other roles' {size}")
        size = arr.shape[:2]
        out[name] = _np.ascontiguousarray(arr, _np.float32)
    if "normal" not in out:
        raise ValueError("gbuffer: the role 'normal' is required")
    if not {"position", "depth", "view"} & out.keys():
        raise ValueError("gbuffer: expected 'position', or 'depth' (with the scene's camera matrix) or 'view'")
    return out


def shade(gbuffer, scene, aov=False, env_method="reference", spp=64, tol=0.0, max_spp=4096, channels=None,
          generic=False, context=None):
    """One frame shaded as `facet shade` shades it, returned as arrays (the CLI writes EXR batches).

    gbuffer: an EXR path, a list of per-pass EXR paths, or a dict of role -> array of shape
    (height, width[, components]), row 0 at the top: normal (3), position (3) or depth (1, with
    the scene's camera matrix) or view (3), and optional material (ids), roughness, diffuse,
    specular, base, metallic, anisotropy, tangent (facet._facet.roles). scene: a scene file's path
    or its JSON as a dict. channels (files only): {role: "A.X,A.Y,A.Z"} overrides of the scene's
    channel map. env_method, spp, tol, max_spp: the environment's estimator (as --env-method,
    --spp, --tol, --max-spp).

    Returns the fields `facet shade --json` reports for a frame (kernel, seconds, pixels per
    status, unknown_material_ids, and for a scene with an environment, environment {method,
    seconds, relative_error quantiles, passes_per_pixel, ...}), and the images: rgba (h, w, 4)
    float32, status (h, w) (FACET_STATUS per pixel), with aov=True aov {diffuse, specular (h, w, 3),
    D, G, F (h, w)}, and for the reference estimator environment["relative_error_image"] and
    environment["passes_image"] (h, w), each pixel's error estimate and passes."""
    a = _facet.ShadeArgs()
    if isinstance(scene, dict):
        a.scene, a.scene_is_path = _json.dumps(scene), False
    elif isinstance(scene, (str, _os.PathLike)):
        a.scene = _os.fspath(scene)
    else:
        raise TypeError(f"scene: expected a scene file's path or a dict, not {type(scene).__name__}")
    arrays = {}
    if isinstance(gbuffer, dict):
        if channels:
            raise ValueError("channels: overrides name channels of EXR files; a dict of arrays names roles")
        arrays = _gbuffer_arrays(gbuffer)
    elif isinstance(gbuffer, (str, _os.PathLike)):
        a.paths = [_os.fspath(gbuffer)]
    elif isinstance(gbuffer, (list, tuple)) and gbuffer and all(isinstance(p, (str, _os.PathLike)) for p in gbuffer):
        a.paths = [_os.fspath(p) for p in gbuffer]
    else:
        raise TypeError("gbuffer: expected an EXR path, a list of EXR paths or a dict of role -> array")
    a.channels = [f"{role}={names}" for role, names in (channels or {}).items()]
    a.aov, a.generic = bool(aov), bool(generic)
    a.env_method, a.spp, a.max_spp, a.tol = str(env_method), int(spp), int(max_spp), float(tol)
    text, images = (context or default_context())._c.shade(a, arrays)
    r = _json.loads(text)
    r["rgba"] = _np.moveaxis(images["rgba"], 0, -1)
    r["status"] = images["status"][0]
    r["aov"] = None
    if images["aov"] is not None:
        planes, names = images["aov"], _facet.aov_channels
        groups = {}
        for i, name in enumerate(names):
            groups.setdefault(name.split(".")[0], []).append(i)
        r["aov"] = {g: (planes[i[0]] if len(i) == 1 else _np.moveaxis(planes[i[0]:i[-1] + 1], 0, -1))
                    for g, i in groups.items()}
    if "environment" in r:
        for key in ("relative_error", "passes"):
            r["environment"][key + "_image"] = None if images[key] is None else images[key][0]
    return r


def check(model="", precision="both", full=False, integrals=True, report=None, context=None):
    """`facet check`: the float and double kernels against the 106-bit MPFR truth over extreme
    inputs, and the stiff-lobe integrals, as the dict of `facet check --json` ("pass", per model,
    term and precision the errors, NaN/Inf counts and the worst inputs). model: only labels
    containing it ("ggx/smith-correlated"); precision: float, double or both; full: the whole
    sweep (minutes) instead of the reduced one; report: a folder for check.json and check.md."""
    text = (context or default_context())._c.check(str(model), str(precision), bool(full), bool(integrals),
                                                   _os.fspath(report) if report is not None else "")
    return _json.loads(text)
