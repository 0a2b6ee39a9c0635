"""Fits a GGX width α to samples of a Beckmann lobe with SciPy and plots the fit to a PNG.

    build/venv/bin/pip install ".[examples]"
    build/venv/bin/python examples/fit_ggx_to_beckmann.py [--alpha 0.3] [--out fit.png]

The data are Beckmann's f·cos θi (smith masking, no Fresnel) at directions drawn by facet's own
Beckmann sampler for three views; the fit minimizes the squared difference of log(1 + f·cos)
over them, and the plot shows both lobes in the plane of incidence of each view.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from scipy.optimize import minimize_scalar

import facet


def view(theta_deg):
    t = np.radians(theta_deg)
    return np.array([np.sin(t), 0.0, np.cos(t)])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--alpha", type=float, default=0.3, help="the Beckmann width (default 0.3)")
    ap.add_argument("--out", default="fit_ggx_to_beckmann.png", help="the PNG to write")
    a = ap.parse_args()

    ctx = facet.Context()
    beckmann = facet.Material(ndf="beckmann", masking="smith", fresnel="none", alpha=a.alpha)
    rng = np.random.default_rng(1)
    views = [0.0, 40.0, 70.0]
    wo = np.concatenate([np.tile(view(t), (4000, 1)) for t in views])
    wi, p = facet.sample(beckmann, wo, rng.random((len(wo), 2)), sampler="ndf", context=ctx)
    keep = p > 0
    wi, wo = wi[keep].astype(np.float64), wo[keep]
    target = facet.eval(beckmann, wi, wo, context=ctx)[:, 0] * wi[:, 2]

    def loss(alpha):
        ggx = facet.Material(ndf="ggx", masking="smith", fresnel="none", alpha=alpha)
        f = facet.eval(ggx, wi, wo, context=ctx)[:, 0] * wi[:, 2]
        return np.mean((np.log1p(f) - np.log1p(target)) ** 2)

    fit = minimize_scalar(loss, bounds=(1e-3, 2.0), method="bounded", options={"xatol": 1e-5})
    ggx = facet.Material(ndf="ggx", masking="smith", fresnel="none", alpha=fit.x)
    print(f"Beckmann α = {a.alpha}: best GGX α = {fit.x:.4f} (loss {fit.fun:.3e}, {len(wi)} samples)")

    fig, axes = plt.subplots(1, len(views), figsize=(4 * len(views), 3.4))
    theta = np.radians(np.linspace(-89, 89, 357))
    for ax, tv in zip(axes, views):
        li = np.stack([np.sin(theta), np.zeros_like(theta), np.cos(theta)], axis=-1)
        lo = np.tile(view(tv), (len(theta), 1))
        for m, name, style in ((beckmann, f"Beckmann α={a.alpha}", "-"), (ggx, f"GGX α={fit.x:.3f}", "--")):
            ax.plot(np.degrees(theta), facet.eval(m, li, lo, context=ctx)[:, 0] * li[:, 2], style, label=name)
        ax.set_title(f"θo = {tv:.0f}°")
        ax.set_xlabel("θi in the plane of incidence (°)")
        ax.set_yscale("log")
        ax.set_ylim(1e-3, None)
    axes[0].set_ylabel("f cos θi")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
