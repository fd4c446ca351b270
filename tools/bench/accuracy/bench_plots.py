#!/usr/bin/env python3
"""Plots of a tp3-bench run: reads DIR/results.csv (and DIR/maps/), writes into DIR:

  pareto.png         error against GPU frame time, one panel per model, Pareto front marked
  error_vs_tess.png  error against tessellation, one panel per illumination model
  cost.png           frame time against triangles and against pixels, with the cost of each
  error_maps.png     |render - exact| per pixel for one scene, illumination x tessellation

Needs matplotlib (Debian: python3-matplotlib). tp3-bench runs it at the end of a run.
"""
import argparse
import csv
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")  # no display needed
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as e:  # the bench prints the package name; say it here too
    sys.exit(f"bench_plots.py: {e}; install python3-matplotlib")

ILLUMINATIONS = ["lambert", "lambert-derivatives", "gouraud", "phong"]
COLOURS = {"lambert": "tab:blue", "lambert-derivatives": "tab:purple", "gouraud": "tab:orange", "phong": "tab:green"}
MODELS = ["cube", "torus", "sphere", "teapot", "second-cube", "cylinder", "cone"]
MIDDLE = (900, 600)
# RMSE of 0 (a perfect frame) cannot sit on a log axis: it is drawn at this floor.
RMSE_FLOOR = 0.01
DPI = 80  # small files: docs/bench/ holds one run's outputs


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    numeric = {"segments", "tessellation", "width", "height", "pixels", "triangles", "fragments",
               "gpu_ms_median", "gpu_ms_q1", "gpu_ms_q3", "cpu_ms_median", "rmse", "over3_share",
               "silhouette_over3_share", "max_err", "p99_err"}
    for r in rows:
        for k in numeric:
            r[k] = float(r[k])
    return rows


def default_lights(r):
    return r["specular"] == "phong" and r["spot"] == "opengl"


def at_middle(r):
    return (r["width"], r["height"]) == MIDDLE


def models_in(rows):
    present = {r["model"] for r in rows}
    return [m for m in MODELS if m in present]


def label(r):
    seg = int(r["segments"])
    initial = "D" if r["illumination"] == "lambert-derivatives" else r["illumination"][0].upper()
    return f"{initial}{seg if seg else ''}"


def pareto_front(points):
    """Points (time, error) no other point beats on both, in increasing time."""
    front, best = [], math.inf
    for p in sorted(points, key=lambda p: (p[0], p[1])):
        if p[1] < best:
            front.append(p)
            best = p[1]
    return front


def panel_grid(count, width=4.2, height=3.4):
    cols = min(count, 4)
    rows = math.ceil(count / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(width * cols, height * rows), squeeze=False)
    for ax in axes.flat[count:]:
        ax.axis("off")
    return fig, list(axes.flat[:count])


def plot_pareto(rows, out):
    data = [r for r in rows if at_middle(r) and default_lights(r)]
    models = models_in(data)
    if not models:
        return
    fig, axes = panel_grid(len(models))
    for ax, model in zip(axes, models):
        mine = [r for r in data if r["model"] == model]
        for ill in ILLUMINATIONS:
            pts = [r for r in mine if r["illumination"] == ill]
            ax.scatter([r["gpu_ms_median"] for r in pts], [max(r["rmse"], RMSE_FLOOR) for r in pts],
                       s=22, color=COLOURS[ill], label=ill, zorder=3)
        front = pareto_front([(r["gpu_ms_median"], max(r["rmse"], RMSE_FLOOR), label(r)) for r in mine])
        ax.step([p[0] for p in front], [p[1] for p in front], where="post", color="black", lw=1,
                zorder=2, label="Pareto front")
        for t, e, name in front:
            ax.annotate(name, (t, e), textcoords="offset points", xytext=(4, 3), fontsize=7)
        log_axes(ax)
        ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        ax.set(title=model, xlabel="GPU frame time (ms, median)", ylabel="RMSE (8-bit units)")
    axes[0].legend(fontsize=7)
    fig.suptitle("Error against frame time, 900×600, Phong specular, OpenGL spot "
                 "(labels: illumination initial + segments)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "pareto.png"), dpi=DPI)
    plt.close(fig)


def plot_error_vs_tess(rows, out):
    data = [r for r in rows if at_middle(r) and default_lights(r) and r["segments"] > 0]
    if not data:
        return
    models = models_in(data)
    fig, axes = plt.subplots(2, len(ILLUMINATIONS), figsize=(4.4 * len(ILLUMINATIONS), 7), squeeze=False)
    for col, ill in enumerate(ILLUMINATIONS):
        for model in models:
            pts = sorted((r for r in data if r["model"] == model and r["illumination"] == ill),
                         key=lambda r: r["segments"])
            seg = [r["segments"] for r in pts]
            axes[0][col].plot(seg, [max(r["rmse"], RMSE_FLOOR) for r in pts], marker="o", ms=3, label=model)
            axes[1][col].plot(seg, [100 * max(r["over3_share"], 1e-4) for r in pts], marker="o", ms=3, label=model)
        axes[0][col].set(title=ill, ylabel="RMSE (8-bit units)")
        axes[1][col].set(ylabel="pixels off by > 3/255 (%; 0 drawn at 0.01)",
                         xlabel="segments (teapot: segments/4 per patch side)")
        for ax in (axes[0][col], axes[1][col]):
            log_axes(ax, sorted({r["segments"] for r in data}))
    axes[0][0].legend(fontsize=7)
    fig.suptitle("Error of the surface (silhouette excluded) against tessellation, 900×600, "
                 "Phong specular, OpenGL spot", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "error_vs_tess.png"), dpi=DPI)
    plt.close(fig)


def median_slope(rows, group_key, x_key):
    """The median over groups of the least-squares slope of GPU time against x_key. Each group
    holds one thing fixed (the model, or the mesh), so the slope is a within-group growth and the
    median resists the load bursts of a shared machine, where one fit over everything does not."""
    groups = {}
    for r in rows:
        groups.setdefault(group_key(r), []).append(r)
    slopes = []
    for pts in groups.values():
        xs = [r[x_key] for r in pts]
        if len(pts) >= 3 and len(set(xs)) >= 3:
            slopes.append(np.polyfit(np.array(xs), np.array([r["gpu_ms_median"] for r in pts]), 1)[0])
    return float(np.median(slopes)) if slopes else None


def log_axes(ax, xticks=None, xlabels=None):
    ax.set(xscale="log", yscale="log")
    # 1, 2, 5 per decade: a panel that spans less than a decade still gets labels.
    ax.yaxis.set_major_locator(matplotlib.ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
    ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    if xticks:
        ax.set_xticks(xticks, labels=xlabels)
        if not xlabels:
            ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.grid(True, which="both", alpha=0.3)


def resolution_ladder(rows):
    """Per model, the segments measured at every frame size of the run (nearest 32 if several)."""
    sizes = {(r["width"], r["height"]) for r in rows}
    if len(sizes) < 2:
        return {}
    seen = {}
    for r in rows:
        seen.setdefault((r["model"], r["segments"]), set()).add((r["width"], r["height"]))
    chosen = {}
    for (model, seg), measured in sorted(seen.items()):
        if measured == sizes and (model not in chosen or abs(seg - 32) < abs(chosen[model] - 32)):
            chosen[model] = seg
    return chosen


def plot_cost(rows, out):
    fig, (a, b) = plt.subplots(1, 2, figsize=(13, 4.8))
    tri = [r for r in rows if at_middle(r) and default_lights(r)]
    for ill in ILLUMINATIONS:
        pts = [r for r in tri if r["illumination"] == ill]
        # Per model, time against triangles over the tessellations (the fragments barely change).
        slope = median_slope(pts, lambda r: r["model"], "triangles")
        name = ill if slope is None else f"{ill}: {1000 * slope:.2f} ms per 1k triangles"
        a.scatter([r["triangles"] for r in pts], [r["gpu_ms_median"] for r in pts], s=14, color=COLOURS[ill],
                  label=name)
    log_axes(a)
    a.set(xlabel="triangles", ylabel="GPU frame time (ms, median)",
          title="Cost against triangles (900×600, every model and tessellation)")
    a.legend(fontsize=7)

    ladder = [r for r in rows if default_lights(r)]
    chosen = resolution_ladder(ladder)
    for ill in ILLUMINATIONS:
        for model, seg in chosen.items():
            pts = sorted((r for r in ladder if r["model"] == model and r["segments"] == seg and r["illumination"] == ill),
                         key=lambda r: r["pixels"])
            b.plot([r["pixels"] for r in pts], [r["gpu_ms_median"] for r in pts], color=COLOURS[ill], lw=0.8,
                   alpha=0.6, marker="o", ms=3)
        # Per mesh, time against fragments over the frame sizes.
        mine = [r for r in ladder if r["illumination"] == ill]
        slope = median_slope(mine, lambda r: (r["model"], r["segments"]), "fragments")
        if slope is not None and chosen:
            b.plot([], [], color=COLOURS[ill], marker="o", label=f"{ill}: {1e5 * slope:.2f} ms per 100k fragments")
    sizes = sorted({(r["pixels"], f"{int(r['width'])}×{int(r['height'])}") for r in ladder})
    log_axes(b, [p for p, _ in sizes], [name for _, name in sizes])
    b.set(xlabel="pixels (frame size)", ylabel="GPU frame time (ms, median)",
          title="Cost against pixels (one line per model, at ~32 segments)")
    if chosen:
        b.legend(fontsize=7)
    fig.text(0.5, 0.005, "Legends: median over models (left) or meshes (right) of the least-squares slope of "
             "GPU time against triangles or fragments; Phong specular, OpenGL spot", ha="center", fontsize=7)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(os.path.join(out, "cost.png"), dpi=DPI)
    plt.close(fig)


def grey_units(path):
    """An error map written by tp3-bench: grey level = error in 8-bit units."""
    img = mpimg.imread(path)
    return np.rint(img[..., 0] * 255.0) if img.ndim == 3 else np.rint(img * 255.0)


def crop_box(exact, margin=12):
    """Bounding box of the model in the exact image (anything that is not the background)."""
    background = exact[0, 0, :3]
    mask = np.any(np.abs(exact[..., :3] - background) > 1e-3, axis=2)
    ys, xs = np.nonzero(mask)
    if len(xs) == 0:
        return 0, exact.shape[0], 0, exact.shape[1]
    return (max(ys.min() - margin, 0), min(ys.max() + margin, exact.shape[0]),
            max(xs.min() - margin, 0), min(xs.max() + margin, exact.shape[1]))


def plot_error_maps(out, vmax=32):
    maps = os.path.join(out, "maps")
    if not os.path.isdir(maps):
        return
    exacts = [f for f in sorted(os.listdir(maps)) if f.endswith("-exact.png")]
    if not exacts:
        return
    model = exacts[0][: -len("-exact.png")]
    segments = sorted({int(f.rsplit("-", 1)[1][:-4]) for f in os.listdir(maps)
                       if f.startswith(model + "-") and not f.endswith("-exact.png")})
    exact = mpimg.imread(os.path.join(maps, exacts[0]))
    y0, y1, x0, x1 = crop_box(exact)
    fig, axes = plt.subplots(len(ILLUMINATIONS), len(segments) + 1,
                             figsize=(1.9 * (len(segments) + 1), 1.9 * len(ILLUMINATIONS) + 0.6), squeeze=False)
    image = None
    for row, ill in enumerate(ILLUMINATIONS):
        ref = axes[row][0]
        ref.imshow(exact[y0:y1, x0:x1])
        ref.set_title("exact" if row == 0 else "", fontsize=8)
        ref.set_ylabel(ill, fontsize=9)
        for col, seg in enumerate(segments, start=1):
            path = os.path.join(maps, f"{model}-{ill}-{seg}.png")
            ax = axes[row][col]
            if os.path.exists(path):
                image = ax.imshow(grey_units(path)[y0:y1, x0:x1], cmap="magma", vmin=0, vmax=vmax,
                                  interpolation="nearest")
            if row == 0:
                ax.set_title(f"{seg} segments" if seg else "its mesh", fontsize=8)
    for ax in axes.flat:
        ax.set_xticks([])
        ax.set_yticks([])
    fig.suptitle(f"|render − exact| per pixel, {model} at 900×600 (clipped at {vmax}/255)", fontsize=10)
    fig.tight_layout(rect=(0, 0, 0.93, 1))
    if image is not None:
        fig.colorbar(image, cax=fig.add_axes((0.94, 0.1, 0.015, 0.75)), label="8-bit units")
    fig.savefig(os.path.join(out, "error_maps.png"), dpi=DPI)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", help="the folder of a tp3-bench run (results.csv, maps/)")
    args = parser.parse_args()
    csv_path = os.path.join(args.dir, "results.csv")
    if not os.path.exists(csv_path):
        sys.exit(f"bench_plots.py: {csv_path} does not exist")
    rows = load(csv_path)
    plot_pareto(rows, args.dir)
    plot_error_vs_tess(rows, args.dir)
    plot_cost(rows, args.dir)
    plot_error_maps(args.dir)
    print(f"bench_plots.py: plots written to {args.dir}")


if __name__ == "__main__":
    main()
