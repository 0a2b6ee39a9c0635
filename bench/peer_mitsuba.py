"""The timing half of bench/peer_mitsuba (run that script: it sets up the venv and libLLVM).

Writes N random pairs (uniform on the upper hemisphere), times Mitsuba 3's roughconductor
eval on them in llvm_ad_rgb (best of R, input already on the device, dr.eval + sync_thread
timed), runs build/bench_eval --pairs-from on the same file for facet's kernel (device time, best
of R repetitions: the same statistic),
checks on the first 2,000 pairs that both evaluate the same BRDF (f = Mitsuba's eval / cos θ_l
against `facet eval --csv`), and prints facet / Mitsuba per configuration.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

# facet's defaults (host/model/material.h): α = 0.25, gold η, k.
ALPHA = 0.25
ETA = [0.2, 0.92, 1.1]
K = [3.9, 2.45, 2.14]
CONFIGS = [  # (facet label, facet flags, Mitsuba distribution)
    ("ggx/smith/conductor", ["--ndf", "ggx", "--masking", "smith"], "ggx"),
    # Mitsuba's Beckmann G1 is Walter et al.'s rational approximation: facet's smith-walter.
    ("beckmann/smith-walter/conductor", ["--ndf", "beckmann", "--masking", "smith-walter"], "beckmann"),
]


def hemisphere_pairs(n, seed=7):
    rng = np.random.default_rng(seed)

    def dirs():
        z = rng.random(n)
        phi = 2 * np.pi * rng.random(n)
        r = np.sqrt(np.maximum(0.0, 1 - z * z))
        return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)

    return np.hstack([dirs(), dirs()]).astype(np.float32)  # rows lx ly lz vx vy vz


def mitsuba_rate(mi, dr, pairs, distribution, repeats):
    bsdf = mi.load_dict({"type": "roughconductor", "distribution": distribution, "alpha": ALPHA,
                         "eta": {"type": "rgb", "value": ETA}, "k": {"type": "rgb", "value": K}})
    n = len(pairs)
    si = dr.zeros(mi.SurfaceInteraction3f, n)
    si.wi = mi.Vector3f(pairs[:, 3], pairs[:, 4], pairs[:, 5])  # Mitsuba's wi: towards the viewer
    wo = mi.Vector3f(pairs[:, 0], pairs[:, 1], pairs[:, 2])     # Mitsuba's wo: towards the light
    dr.eval(si, wo)
    dr.sync_thread()
    ctx = mi.BSDFContext()
    best, value = float("inf"), None
    for i in range(repeats + 1):  # the first builds the kernel
        t = time.perf_counter()
        value = bsdf.eval(ctx, si, wo)
        dr.eval(value)
        dr.sync_thread()
        if i > 0:
            best = min(best, time.perf_counter() - t)
    f = value.numpy().T / np.maximum(pairs[:, 2:3], 1e-30)  # eval is f · cos θ_l, channels first
    return n / best, f


def facet_values(root, flags, pairs, tmp):
    src, dst = os.path.join(tmp, "pairs.csv"), os.path.join(tmp, "f.csv")
    np.savetxt(src, pairs, delimiter=",", fmt="%.9g")
    subprocess.run([os.path.join(root, "build", "facet"), "eval", *flags, "--fresnel", "conductor",
                    "--alpha", str(ALPHA), "--eta", ",".join(map(str, ETA)), "--k", ",".join(map(str, K)),
                    "--csv", src, "-o", dst], check=True, stdout=subprocess.DEVNULL)
    with open(dst) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith(("w", "#"))]
    return np.array([[float(x) for x in r[-3:]] for r in rows])


def facet_rates(root, path, tmp, repeats, threads=None):
    """Best of `repeats` bench_eval repetitions per configuration: the statistic Mitsuba's side takes.
    threads: PoCL's worker threads (POCL_MAX_PTHREAD_COUNT), or its default."""
    out = os.path.join(tmp, "bench.json")
    labels = "|".join(c[0] for c in CONFIGS)
    env = dict(os.environ, **({"POCL_MAX_PTHREAD_COUNT": str(threads)} if threads else {}))
    subprocess.run([os.path.join(root, "build", "bench_eval"), "--pairs-from", path,
                    f"--benchmark_filter=^opencl/({labels})/", f"--benchmark_repetitions={repeats}",
                    "--benchmark_out=" + out, "--benchmark_out_format=json"], check=True, stdout=subprocess.DEVNULL,
                   env=env)
    with open(out) as f:
        runs = json.load(f)["benchmarks"]
    rates = {}
    for r in runs:
        if r.get("run_type") == "iteration":
            name = r["name"].split("/manual_time")[0][len("opencl/"):]
            rates[name] = max(rates.get(name, 0.0), r["items_per_second"])
    return rates


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", required=True)
    ap.add_argument("--pairs", type=int, default=1 << 22)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--threads", type=int, default=0,
                    help="both sides on this many threads (Dr.Jit's pool, PoCL's workers): 1 compares one core's code")
    a = ap.parse_args()

    import drjit as dr
    import mitsuba as mi
    mi.set_variant("llvm_ad_rgb")
    if a.threads:
        dr.set_thread_count(a.threads)
    pairs = hemisphere_pairs(a.pairs)
    print(f"pairs: {a.pairs}; Mitsuba {mi.__version__} llvm_ad_rgb on {os.environ.get('DRJIT_LIBLLVM_PATH')}, "
          f"best of {a.repeats}; facet: build/bench_eval device time, best of {a.repeats} repetitions"
          + (f"; {a.threads} thread(s) each" if a.threads else ""))
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "pairs.f32")
        pairs.tofile(path)
        rates = facet_rates(a.root, path, tmp, a.repeats, a.threads or None)
        worst_agreement = 0.0
        for label, flags, dist in CONFIGS:
            mrate, mf = mitsuba_rate(mi, dr, pairs, dist, a.repeats)
            check = pairs[:2000]
            ff = facet_values(a.root, flags, check, tmp)
            ref = mf[:2000]
            rel = np.abs(ff - ref) / np.maximum(np.abs(ref), 1e-30)
            lit = ref > 1e-6  # away from the cut-off tails, where both round to ~0
            agreement = float(np.median(rel[lit])) if lit.any() else float("nan")
            worst_agreement = max(worst_agreement, agreement)
            frate = rates.get(label)
            ratio = f"{frate / mrate:6.2f}x" if frate else "   n/a"
            print(f"  {label:<34} facet {frate * 1e-6 if frate else float('nan'):8.1f} Meval/s   "
                  f"Mitsuba {mrate * 1e-6:8.1f} Meval/s   facet/Mitsuba {ratio}   "
                  f"median |Δf|/f {agreement:.1e} ({int(lit.sum())} pairs)")
        if worst_agreement > 1e-4:
            print("peer_mitsuba: the two do not evaluate the same BRDF (median relative difference > 1e-4)",
                  file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
