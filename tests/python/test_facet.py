"""The Python package against the CLI, an independent double-precision reference, its own
identities (sample/pdf consistency, a χ² test of each sampler, ∫D cos = 1), and bad input.
Run by scripts/test.sh (pytest tests/python) after `pip install .` into build/venv."""
import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest
from scipy import stats

import facet

ROOT = pathlib.Path(__file__).resolve().parents[2]
CLI = pathlib.Path(os.environ.get("FACET_CLI", ROOT / "build" / "facet"))


def unit(v):
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def some_pairs(n, seed=1):
    """Pairs above the horizon, grazing ones included."""
    rng = np.random.default_rng(seed)
    def hemi():
        z = rng.uniform(0.02, 1.0, n)
        phi = rng.uniform(0, 2 * np.pi, n)
        s = np.sqrt(1 - z * z)
        return np.stack([s * np.cos(phi), s * np.sin(phi), z], axis=-1)
    return hemi(), hemi()


def ggx_reference(alpha, f0, wi, wo):
    """GGX with height-correlated Smith masking and Schlick's Fresnel in double (Heitz 2014,
    eqs. 99 and 85; Schlick 1994): the formulas written again, not the kernels' code."""
    h = unit(wi + wo)
    a2 = alpha * alpha
    cos_h = h[..., 2]
    D = a2 / (np.pi * (cos_h**2 * (a2 - 1) + 1) ** 2)
    def lam(w):
        c = w[..., 2]
        t2 = (1 - c * c) / (c * c)
        return (-1 + np.sqrt(1 + a2 * t2)) / 2
    G = 1 / (1 + lam(wi) + lam(wo))
    vh = np.sum(wo * h, axis=-1)
    F = f0 + (1 - f0) * (1 - vh) ** 5
    return D * G * F / (4 * wi[..., 2] * wo[..., 2])


def test_eval_matches_a_double_reference():
    wi, wo = some_pairs(4096)
    for alpha in (0.05, 0.3, 0.9):
        m = facet.Material(ndf="ggx", masking="smith-correlated", fresnel="schlick", alpha=alpha, f0=0.04)
        ref = ggx_reference(alpha, 0.04, wi, wo)
        f = facet.eval(m, wi, wo)
        assert f.shape == (4096, 3) and f.dtype == np.float64
        rel = np.abs(f[:, 0] - ref) / ref
        assert np.max(rel) < 2e-4, (alpha, np.max(rel))  # float kernels
        fd = facet.eval(m, wi, wo, precision="double")
        assert np.max(np.abs(fd[:, 0] - ref) / ref) < 1e-9, alpha


def cli_eval(args, wi, wo):
    out = subprocess.run([str(CLI), "eval", *args, "--wi", ",".join("%.17g" % x for x in wi), "--wo", ",".join("%.17g" % x for x in wo),
                          "--json"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


@pytest.mark.skipif(not CLI.exists(), reason=f"no CLI at {CLI} (set FACET_CLI)")
def test_eval_and_terms_match_the_cli():
    cases = [
        ({"ndf": "beckmann", "masking": "smith-walter", "fresnel": "conductor", "alpha": 0.2},
         ["--ndf", "beckmann", "--masking", "smith-walter", "--fresnel", "conductor", "--alpha", "0.2"]),
        ({"ndf": "ggx", "fresnel": "dielectric", "ior": 1.7, "roughness": 0.6, "diffuse": [0.2, 0.4, 0.6]},
         ["--ndf", "ggx", "--fresnel", "dielectric", "--ior", "1.7", "--roughness", "0.6", "--diffuse", "0.2,0.4,0.6"]),
        ({"ndf": "blinn-phong", "exponent": 300}, ["--ndf", "blinn-phong", "--exponent", "300"]),
    ]
    # In double: the two normalize their directions apart (the CLI on the host, Python's rows in the
    # kernel), and in float the last-bit differences of the unit vectors reach f as a few ulp.
    wi, wo = unit([0.4, -0.2, 0.9]), unit([-0.3, 0.1, 0.8])
    for fields, flags in cases:
        m = facet.Material(**fields)
        t = facet.eval(m, wi[None], wo[None], terms=True, precision="double")
        j = cli_eval(flags + ["--precision", "double"], wi, wo)
        for key in ("f", "D", "G1_wo", "G1_wi", "G", "F"):
            np.testing.assert_allclose(t[key][0], j[key], rtol=1e-12, err_msg=f"{key}: {json.dumps(j)}")


def test_shapes_and_dtypes():
    m = facet.Material(alpha=0.4)
    wi, wo = some_pairs(60)
    wi, wo = wi.reshape(3, 4, 5, 3), wo.reshape(3, 4, 5, 3)
    f64 = facet.eval(m, wi, wo)
    f32 = facet.eval(m, wi.astype(np.float32), wo.astype(np.float32))
    assert f64.shape == (3, 4, 5, 3) and f64.dtype == np.float64
    assert f32.shape == (3, 4, 5, 3) and f32.dtype == np.float32
    np.testing.assert_allclose(f32, f64, rtol=1e-6)
    t = facet.eval(m, wi, wo, terms=True)
    assert t["D"].shape == (3, 4, 5) and t["F"].shape == (3, 4, 5, 3)
    np.testing.assert_allclose(t["f"], f64)
    # one pair, non-contiguous input
    big = np.repeat(wi.reshape(-1, 3), 2, axis=0)[::2]
    np.testing.assert_allclose(facet.eval(m, big, wo.reshape(-1, 3)), f64.reshape(-1, 3))
    assert facet.eval(m, np.zeros((0, 3)), np.zeros((0, 3))).shape == (0, 3)


def test_eval_into_an_earlier_result():
    wi, wo = some_pairs(1000, seed=3)
    m = facet.Material(ndf="beckmann", masking="smith-walter", fresnel="conductor", alpha=0.2)
    wi32, wo32 = wi.astype(np.float32).reshape(10, 100, 3), wo.astype(np.float32).reshape(10, 100, 3)
    f = facet.eval(m, wi32, wo32)
    expected = f.copy()
    g = facet.eval(m, wo32, wi32)  # reciprocity: the same values, written into f's memory
    f[...] = -1
    assert facet.eval(m, wo32, wi32, out=f) is f
    np.testing.assert_array_equal(f, g)
    np.testing.assert_allclose(f, expected, rtol=1e-5)
    with pytest.raises(ValueError, match=r"out: expected a float32 array of shape \(10, 100, 3\)"):
        facet.eval(m, wi32, wo32, out=np.zeros((10, 100, 3)))
    with pytest.raises(ValueError, match=r"out: expected channel-major storage"):
        facet.eval(m, wi32, wo32, out=np.zeros((10, 100, 3), np.float32))
    with pytest.raises(ValueError, match=r"out: only without terms"):
        facet.eval(m, wi32, wo32, terms=True, out=f)


def test_bad_input_names_the_argument():
    m = facet.Material()
    with pytest.raises(ValueError, match=r"wi: expected an array of shape \(\.\.\., 3\)"):
        facet.eval(m, np.zeros((4, 2)), np.zeros((4, 3)))
    with pytest.raises(ValueError, match=r"wi and wo: expected the same shape"):
        facet.eval(m, np.ones((4, 3)), np.ones((5, 3)))
    bad = np.ones((4, 3))
    bad[2, 1] = np.nan
    with pytest.raises(ValueError, match=r"wo: expected finite values; wo\[2, 1\] is nan"):
        facet.eval(m, np.ones((4, 3)), bad)
    # the kernel's own test of each pair (eval reads the rows in place): past a work-group,
    # an infinity, in a batch shape, float32, in float and double kernels
    many = np.tile(np.float32([0.3, 0.1, 0.9]), (2, 300, 1))
    many[1, 250, 2] = -np.inf
    for precision in ("float", "double"):
        with pytest.raises(ValueError, match=r"wi: expected finite values; wi\[1, 250, 2\] is -inf"):
            facet.eval(m, many, np.ones_like(many), precision=precision)
    with pytest.raises(ValueError, match=r"material\.alpha.*12.*expected a value in \[0, 10\]"):
        facet.Material(alpha=12)
    with pytest.raises(ValueError, match=r"material\.f0\[1\].*1\.5.*\[0, 1\]"):
        facet.Material(f0=[0.1, 1.5, 0.2])
    with pytest.raises(ValueError, match=r"material\.ndf.*'ggxx' is unknown"):
        facet.Material(ndf="ggxx")
    with pytest.raises(ValueError, match=r"material\.albedo: unknown field"):
        facet.Material(albedo=0.5)
    with pytest.raises(ValueError, match=r"material\.ior.*not a finite number"):
        facet.Material(ior=float("inf"))
    with pytest.raises(ValueError, match=r"sampler: 'slope' is unknown"):
        facet.sample(m, np.ones((1, 3)), np.ones((1, 2)) * 0.5, sampler="slope")
    with pytest.raises(ValueError, match=r"u: expected values in \[0, 1\]"):
        facet.sample(m, unit([[0, 0, 1]]), np.array([[0.5, 1.5]]))
    with pytest.raises(ValueError, match=r"theta: 95 is invalid: expected degrees in \[0, 90\)"):
        facet.integrate(m, "albedo", theta=95)
    with pytest.raises(ValueError, match=r"theta: 90 is invalid"):  # the CLI's range: at 90° the view is on the horizon
        facet.integrate(m, "albedo", theta=90)
    with pytest.raises(ValueError, match=r"samples: -1 is out of range: expected an integer in \[4, 4294967295\]"):
        facet.integrate(m, "albedo", samples=-1)
    with pytest.raises(ValueError, match=r"tol: -1 is invalid"):
        facet.integrate(m, "albedo", tol=-1)
    with pytest.raises(ValueError, match=r"precision: 'half' is unknown"):
        facet.eval(m, np.ones((1, 3)), np.ones((1, 3)), precision="half")
    with pytest.raises(TypeError, match=r"material: expected a facet.Material"):
        facet.eval("ggx", np.ones((1, 3)), np.ones((1, 3)))


@pytest.mark.parametrize("sampler", facet.SAMPLERS)
def test_sample_and_pdf_agree(sampler):
    m = facet.Material(ndf="beckmann", alpha=0.35)
    rng = np.random.default_rng(7)
    wo = np.tile(unit([0.5, 0.2, 0.7]), (20000, 1))
    wi, p = facet.sample(m, wo, rng.random((20000, 2)), sampler=sampler)
    ok = p > 0
    assert ok.mean() > 0.5
    np.testing.assert_allclose(np.linalg.norm(wi[ok], axis=1), 1, atol=1e-5)
    np.testing.assert_allclose(facet.pdf(m, wo[ok], wi[ok], sampler=sampler), p[ok], rtol=2e-3)


@pytest.mark.parametrize("sampler", facet.SAMPLERS)
def test_chi2_of_each_sampler(sampler):
    """Directions binned over (cos θ, φ); the expected count of a bin is n ∫ pdf dω over it, by a
    midpoint rule of facet.pdf. The drawn mass below the horizon is the pdf's shortfall."""
    m = facet.Material(ndf="ggx", alpha=0.5)
    o = unit([0.6, 0.0, 0.8])
    n, nt, nphi, sub = 200000, 8, 16, 12
    rng = np.random.default_rng(11)
    wi, p = facet.sample(m, np.tile(o, (n, 1)), rng.random((n, 2)), sampler=sampler)
    ok = p > 0
    ct = np.clip((wi[ok, 2] * nt).astype(int), 0, nt - 1)
    ph = np.clip(((np.arctan2(wi[ok, 1], wi[ok, 0]) + np.pi) / (2 * np.pi) * nphi).astype(int), 0, nphi - 1)
    observed = np.bincount(ct * nphi + ph, minlength=nt * nphi).astype(float)
    # midpoints of sub × sub cells in each bin, uniform in (cos θ, φ): dω = dcos dφ
    c = (np.arange(nt * sub) + 0.5) / (nt * sub)
    f = (np.arange(nphi * sub) + 0.5) / (nphi * sub) * 2 * np.pi - np.pi
    C, F = np.meshgrid(c, f, indexing="ij")
    s = np.sqrt(1 - C * C)
    dirs = np.stack([s * np.cos(F), s * np.sin(F), C], axis=-1).reshape(-1, 3)
    dens = facet.pdf(m, np.tile(o, (len(dirs), 1)), dirs, sampler=sampler).astype(np.float64)
    cell = (1 / (nt * sub)) * (2 * np.pi / (nphi * sub))
    expected = (dens.reshape(nt, sub, nphi, sub).sum(axis=(1, 3)) * cell * n).reshape(-1)
    keep = expected > 5
    chi2 = np.sum((observed[keep] - expected[keep]) ** 2 / expected[keep])
    pval = stats.chi2.sf(chi2, keep.sum() - 1)
    assert pval > 1e-4, (sampler, chi2, keep.sum(), pval)


def test_integrate_normalization_and_fields():
    m = facet.Material(ndf="beckmann", alpha=0.3)
    r = facet.integrate(m, "ndf")
    for key in ("value", "error_estimate", "samples", "seconds", "estimator"):
        assert key in r, r
    assert abs(r["value"] - 1) <= max(1e-5, 3 * r["error_estimate"]), r
    assert r["estimator"] == "quadrature" and r["samples"] > 0 and r["seconds"] > 0
    # one value per θo, each against the double-precision quadrature of the same albedo
    g = facet.Material(alpha=0.5, f0=0.04)
    a = facet.integrate(g, "albedo", theta=[0, 60], method="rqmc-vndf", samples=1 << 16)
    d = facet.integrate(g, "albedo", theta=[0, 60], tol=1e-7, precision="double")
    assert [v["theta_deg"] for v in a["values"]] == [0.0, 60.0]
    for v, ref in zip(a["values"], d["values"]):
        assert abs(v["value"] - ref["value"]) <= 4 * v["error_estimate"] + 1e-6, (v, ref)


def test_integrate_to_a_tolerance():
    r = facet.integrate(facet.Material(alpha=0.2, fresnel="none"), "albedo", theta=45, tol=1e-5)
    assert 0.8 < r["value"] < 1 and r["error_estimate"] <= 1e-5, r


def test_material_from_scene(tmp_path):
    scene = {"camera": {"position": [0, -3, 1]}, "lights": [{"type": "directional", "direction": [0, 0, 1],
                                                              "irradiance": 1}],
             "materials": {"3": {"ndf": "ggx", "roughness": 0.5, "f0": 0.5}}}
    path = tmp_path / "s.json"
    path.write_text(json.dumps(scene))
    a = facet.Material.from_scene(path, 3)
    b = facet.Material(ndf="ggx", roughness=0.5, f0=0.5)
    wi, wo = some_pairs(10)
    np.testing.assert_array_equal(facet.eval(a, wi, wo), facet.eval(b, wi, wo))
    with pytest.raises(ValueError, match=r"no material id 4; the scene has 3"):
        facet.Material.from_scene(path, 4)


def test_a_context_keeps_its_programs():
    ctx = facet.Context()
    m = facet.Material(ndf="ward", alpha=0.3)
    wi, wo = some_pairs(1000)
    first = facet.eval(m, wi, wo, context=ctx)
    np.testing.assert_array_equal(facet.eval(m, wi, wo, context=ctx), first)
    assert ctx.device


BLENDER = ROOT / "tests" / "data" / "blender"


def test_shade_a_file_matches_cycles():
    """facet.shade on the Cycles G-buffer against Cycles' own direct-light passes (median relative
    error on lit pixels away from silhouettes), as the C++ test of the CLI's shader does."""
    r = facet.shade(BLENDER / "material_row.exr", BLENDER / "material_row.scene.json", aov=True)
    ref = facet.read_exr(BLENDER / "material_row.exr")
    mat = ref["ViewLayer.IndexMA.X"]
    h, w = mat.shape
    assert r["rgba"].shape == (h, w, 4) and r["status"].shape == (h, w)
    interior = np.ones_like(mat, dtype=bool)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            interior &= np.roll(mat, (dy, dx), axis=(0, 1)) == mat
    interior[[0, -1], :] = interior[:, [0, -1]] = False
    interior &= mat > 0.5
    errors = {"combined": [], "glossy": [], "diffuse": []}
    for c, ch in enumerate("RGB"):
        combined = ref[f"ViewLayer.Combined.{ch}"]
        gloss = ref[f"ViewLayer.GlossDir.{ch}"] * ref[f"ViewLayer.GlossCol.{ch}"]
        diffuse = ref[f"ViewLayer.DiffDir.{ch}"] * ref[f"ViewLayer.DiffCol.{ch}"]
        for name, mine, theirs in (("combined", r["rgba"][..., c], combined),
                                   ("glossy", r["aov"]["specular"][..., c], gloss),
                                   ("diffuse", r["aov"]["diffuse"][..., c], diffuse)):
            lit = interior & (theirs > 1e-6)  # shadows from other objects are in Cycles' passes only
            errors[name].append(np.abs(mine[lit] - theirs[lit]) / theirs[lit])
    for name, e in errors.items():
        e = np.concatenate(e)
        assert e.size > 3000 and np.median(e) < 1e-3, (name, e.size, np.median(e))
    assert r["rgba"][0, 0, 3] == 0 and r["status"][0, 0] == 1  # background: transparent
    assert sum(r["pixels"].values()) == h * w and r["seconds"] > 0 and "ggx/smith/none" in r["kernel"]


def test_shade_arrays_give_the_file_image():
    """The same frame as role arrays (read with facet.read_exr) and as a scene dict."""
    ch = facet.read_exr(BLENDER / "material_row.exr")
    stack = lambda prefix, comps: np.stack([ch[f"ViewLayer.{prefix}.{c}"] for c in comps], axis=-1)
    gbuffer = {"normal": stack("Normal", "XYZ"), "position": stack("Position", "XYZ"),
               "material": ch["ViewLayer.IndexMA.X"], "roughness": ch["ViewLayer.roughness.X"],
               "diffuse": stack("DiffCol", "RGB"), "specular": stack("GlossCol", "RGB"),
               "depth": ch["ViewLayer.Depth.Z"]}
    scene = json.loads((BLENDER / "material_row.scene.json").read_text())
    from_file = facet.shade(BLENDER / "material_row.exr", BLENDER / "material_row.scene.json")
    from_arrays = facet.shade(gbuffer, scene)
    np.testing.assert_array_equal(from_arrays["rgba"], from_file["rgba"])
    assert from_arrays["pixels"] == from_file["pixels"]


def ggx_world(alpha, f0, l, v, n):
    """ggx_reference with the normal n in place of z."""
    h = unit(l + v)
    a2 = alpha * alpha
    dot = lambda a, b: np.sum(a * b, axis=-1)
    D = a2 / (np.pi * (dot(n, h) ** 2 * (a2 - 1) + 1) ** 2)
    lam = lambda c: (-1 + np.sqrt(1 + a2 * (1 - c * c) / (c * c))) / 2
    G = 1 / (1 + lam(dot(n, l)) + lam(dot(n, v)))
    F = f0 + (1 - f0) * (1 - dot(v, h)) ** 5
    return D * G * F / (4 * dot(n, l) * dot(n, v))


def test_shade_arrays_against_a_double_reference():
    """A synthetic frame (random normals and positions) lit by one directional light: each
    pixel's radiance E f (n.l) against the GGX formulas in double, the view from the camera."""
    rng = np.random.default_rng(7)
    h, w = 24, 32
    normal = unit(rng.normal(size=(h, w, 3)) + [0, 0, 1.5])
    position = rng.uniform(-1, 1, size=(h, w, 3))
    material = np.ones((h, w))
    material[0, 0] = 0
    camera, light, E = np.array([0.3, -0.5, 6.0]), unit([0.4, 0.2, 0.9]), 2.5
    scene = {"camera": {"position": camera.tolist()},
             "lights": [{"type": "directional", "direction": light.tolist(), "irradiance": E}],
             "materials": {"1": {"ndf": "ggx", "masking": "smith-correlated", "fresnel": "schlick",
                                 "alpha": 0.35, "f0": 0.04}}}
    r = facet.shade({"normal": normal, "position": position, "material": material}, scene)
    v = unit(camera - position)
    nl, nv = np.sum(normal * light, axis=-1), np.sum(normal * v, axis=-1)
    ref = E * ggx_world(0.35, 0.04, np.broadcast_to(light, v.shape), v, normal) * nl
    lit = (nl > 0.05) & (nv > 0.05) & (material > 0)
    assert lit.sum() > h * w / 2
    rel = np.abs(r["rgba"][..., 0][lit] - ref[lit]) / ref[lit]
    assert np.max(rel) < 1e-5, np.max(rel)  # float kernels: 9e-7 here
    assert r["rgba"][0, 0, 3] == 0 and r["pixels"]["background"] == 1


def test_shade_an_environment_with_its_error_estimate():
    """The Cycles spheres lit by an HDR map (reference estimator): the per-pixel error estimate
    facet returns covers its error against Cycles' image (which has ~2e-3 noise of its own)."""
    data = ROOT / "tests" / "data" / "blender_env"
    r = facet.shade(data / "env_spheres.exr", data / "env_spheres.scene.json", spp=64)
    env = r["environment"]
    assert env["method"] == "reference" and env["seconds"] > 0
    assert env["relative_error_image"].shape == r["status"].shape == env["passes_image"].shape
    # The same summary as the CLI's --json: quantiles of the per-pixel estimates over the lit pixels.
    lit_px = r["status"] == 0
    assert env["relative_error"]["median"] == pytest.approx(np.sort(env["relative_error_image"][lit_px])[lit_px.sum() // 2])
    assert env["passes_per_pixel"]["max"] == env["passes_image"].max()
    ref = facet.read_exr(data / "env_spheres.exr")
    lit = (ref["ViewLayer.IndexMA.X"] > 0.5) & (ref["ViewLayer.Combined.G"] > 1e-6)
    err = np.abs(r["rgba"][..., 1][lit] - ref["ViewLayer.Combined.G"][lit]) / ref["ViewLayer.Combined.G"][lit]
    estimate = env["relative_error_image"][lit]
    assert lit.sum() > 10000 and np.median(err) < 0.05, np.median(err)
    assert np.median(err) < 1.5 * np.median(estimate) + 5e-3, (np.median(err), np.median(estimate))


def test_shade_bad_input_names_the_argument():
    g = {"normal": np.ones((4, 4, 3)), "position": np.zeros((4, 4, 3)), "material": np.ones((4, 4))}
    scene = {"camera": {"position": [0, 0, 5]}, "lights": [{"type": "directional", "direction": [0, 0, 1], "irradiance": 1}],
             "materials": {"1": {"ndf": "ggx"}}}
    with pytest.raises(ValueError, match=r"gbuffer: unknown role 'normals'; expected one of: normal, position"):
        facet.shade({"normals": g["normal"]}, scene)
    with pytest.raises(ValueError, match=r"gbuffer\['normal'\]: expected shape \(height, width\) \+ \(3,\), not \(4, 4, 2\)"):
        facet.shade({**g, "normal": np.ones((4, 4, 2))}, scene)
    with pytest.raises(ValueError, match=r"gbuffer\['material'\]: \(4, 5\) differs"):
        facet.shade({**g, "material": np.ones((4, 5))}, scene)
    with pytest.raises(ValueError, match=r"gbuffer: the role 'normal' is required"):
        facet.shade({"position": g["position"]}, scene)
    with pytest.raises(ValueError, match=r"spp: 1 is out of range: expected an integer in \[2, 1048576\]"):
        facet.shade(g, scene, spp=1)
    with pytest.raises(ValueError, match=r"max_spp: 1e\+08 is out of range|max_spp: 100000000 is out of range"):
        facet.shade(g, scene, max_spp=int(1e8))
    with pytest.raises(ValueError, match=r"tol: 1 is out of range: expected a relative error in \[0, 1\)"):
        facet.shade(g, scene, tol=1.0)
    with pytest.raises(ValueError, match=r"env_method: 'exact' is unknown"):
        facet.shade(g, scene, env_method="exact")
    with pytest.raises(ValueError, match=r"alpha.*12.*expected a value in \[0, 10\]"):
        facet.shade(g, {**scene, "materials": {"1": {"ndf": "ggx", "alpha": 12}}})
    with pytest.raises(TypeError, match=r"gbuffer: expected an EXR path"):
        facet.shade(42, scene)
    with pytest.raises(Exception, match=r"nosuch\.exr"):
        facet.shade("nosuch.exr", scene)


def test_check_returns_the_report(tmp_path):
    r = facet.check(model="ggx/smith-correlated", precision="float", integrals=False, report=tmp_path)
    assert r["pass"] is True
    assert (tmp_path / "check.json").exists() and (tmp_path / "check.md").exists()
    assert json.loads((tmp_path / "check.json").read_text())["pass"] is True
    with pytest.raises(ValueError, match=r"model 'nosuchmodel' matches no model; the reduced sweep has"):
        facet.check(model="nosuchmodel")
    with pytest.raises(ValueError, match=r"precision: 'half' is unknown"):
        facet.check(precision="half")


def test_eval_normalizes_its_directions_as_the_cli():
    """Directions need not be unit vectors: any positive scale gives the unit vector's value (as
    the CLI normalizes), even where a float square would overflow or underflow; a zero direction
    raises naming its element."""
    m = facet.Material(ndf="ggx", alpha=0.4, fresnel="schlick")
    rng = np.random.default_rng(5)
    wi = rng.normal(size=(300, 3)).astype(np.float32)
    wo = rng.normal(size=(300, 3)).astype(np.float32)
    wi[:, 2], wo[:, 2] = np.abs(wi[:, 2]) + 0.1, np.abs(wo[:, 2]) + 0.1
    ui = wi / np.linalg.norm(wi, axis=1, keepdims=True)
    uo = wo / np.linalg.norm(wo, axis=1, keepdims=True)
    unit = facet.eval(m, ui, uo)
    for scale in (2.0, 1e30, 1e-30):
        scaled = facet.eval(m, (wi * np.float32(scale)).astype(np.float32), wo)
        assert np.all(np.isfinite(scaled)), scale
        np.testing.assert_allclose(scaled, unit, rtol=2e-5, atol=0, err_msg=f"scale {scale}")
    wi[7] = 0
    with pytest.raises(ValueError, match=r"wi: expected directions of nonzero length; wi\[7\] is \[0\. 0\. 0\.\]"):
        facet.eval(m, wi, wo)
