"""The Python package's cost, ratios in one process (this machine is shared and noisy):
    build/venv/bin/python bench/bench_python.py [--pairs 4194304] [--cli build/facet]
- facet.eval on N pairs from NumPy (float32): wall time, into a new array and with out= (an
  earlier result), against bench_eval's kernel-only rate measured here (the planes kernel on
  resident buffers, its second launch) and the rows kernel's own device time;
- the same pairs through `facet eval --csv` (process start, program build, CSV both ways);
- a repeated call on 1,000 pairs with a warm Context: median wall time.
"""
import argparse
import os
import pathlib
import subprocess
import tempfile
import time

import numpy as np

import facet


def pairs(n, seed=1):
    rng = np.random.default_rng(seed)
    def hemi():
        z = rng.uniform(0.05, 1.0, n)
        phi = rng.uniform(0, 2 * np.pi, n)
        s = np.sqrt(1 - z * z)
        return np.stack([s * np.cos(phi), s * np.sin(phi), z], axis=-1).astype(np.float32)
    return hemi(), hemi()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pairs", type=int, default=1 << 22)
    ap.add_argument("--cli", default=str(pathlib.Path(__file__).resolve().parents[1] / "build" / "facet"))
    a = ap.parse_args()
    ctx = facet.Context()
    m = facet.Material(ndf="ggx", masking="smith", fresnel="conductor", alpha=0.3)
    wi, wo = pairs(a.pairs)
    print(f"device: {ctx.device}")
    facet.eval(m, wi[:1000], wo[:1000], context=ctx)  # warm-up: the program builds
    ctx._c._planes_kernel_seconds(m._m, wi[:1000], wo[:1000])
    wall, wall_out, rows, planes = [], [], [], []
    for _ in range(5):
        t = time.perf_counter()
        f = facet.eval(m, wi, wo, context=ctx)
        wall.append(time.perf_counter() - t)
        t = time.perf_counter()
        facet.eval(m, wi, wo, out=f, context=ctx)
        wall_out.append(time.perf_counter() - t)
        rows.append(ctx._c.eval_f32(m._m, wi, wo, False, None)[1])
        planes.append(ctx._c._planes_kernel_seconds(m._m, wi, wo))
    best_wall, best_out, best_rows, best_planes = min(wall), min(wall_out), min(rows), min(planes)
    rate = lambda s: f"{a.pairs / s * 1e-6:.1f} Meval/s"
    print(f"facet.eval, {a.pairs} pairs (ggx/smith/conductor, float32, best of 5):")
    print(f"  wall {best_wall * 1e3:.1f} ms = {rate(best_wall)}; its kernel (rows, in place) "
          f"{best_rows * 1e3:.1f} ms = {rate(best_rows)}")
    print(f"  bench_eval's kernel-only rate (planes on the device) {best_planes * 1e3:.1f} ms = {rate(best_planes)}")
    print(f"  facet.eval wall / kernel-only rate: {best_planes / best_wall:.2f}x (a new result array); "
          f"{best_planes / best_out:.2f}x with out= an earlier result ({best_out * 1e3:.1f} ms)")
    small_wi, small_wo = wi[:1000], wo[:1000]
    times = []
    for _ in range(200):
        t = time.perf_counter()
        facet.eval(m, small_wi, small_wo, context=ctx)
        times.append(time.perf_counter() - t)
    print(f"  1,000 pairs, warm context: median {np.median(times) * 1e3:.3f} ms, p90 {np.percentile(times, 90) * 1e3:.3f} ms")
    if os.path.exists(a.cli):
        with tempfile.TemporaryDirectory() as d:
            csv, out_csv = pathlib.Path(d) / "pairs.csv", pathlib.Path(d) / "out.csv"
            data = np.concatenate([wi, wo], axis=1)
            np.savetxt(csv, data, delimiter=",", fmt="%.8g", header="wi_x,wi_y,wi_z,wo_x,wo_y,wo_z", comments="")
            t = time.perf_counter()
            subprocess.run([a.cli, "eval", "--ndf", "ggx", "--fresnel", "conductor", "--alpha", "0.3",
                            "--csv", str(csv), "--output", str(out_csv)], check=True, capture_output=True)
            cli = time.perf_counter() - t
        print(f"  facet eval --csv on the same pairs: {cli:.2f} s wall; facet.eval is {cli / best_wall:.0f}x faster")


if __name__ == "__main__":
    main()
