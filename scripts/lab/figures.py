"""docs/tradeoff.png (every model's cost against its error, with the Pareto front) and
docs/scaling.png (frame time against resolution and sphere count), from the bench's JSON.
matplotlib from Debian (python3-matplotlib). Usage: python3 -m lab.figures DOCS."""
import math
import sys
from pathlib import Path

from lab.load import load
from lab.stats import pareto

# Matplotlib writes its version and a creation date into PNG metadata unless told not to:
# the same data must give the same bytes.
PNG_META = {"Software": None}


def pyplot():
    """matplotlib's pyplot on the Agg backend (no display), imported when a figure is drawn."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def renderer_name(description):
    """'OSMesa: llvmpipe (LLVM 15.0.6, 256 bits)' of the context's description: up to its first
    comma outside parentheses, so that a title never cuts a parenthesis open."""
    depth = 0
    for i, c in enumerate(description):
        depth += {"(": 1, ")": -1}.get(c, 0)
        if c == "," and depth == 0:
            return description[:i]
    return description


# --- Labels beside their points, none over another ------------------------------------------------
# Greedy, in display space: each label, in order of cost, takes the nearest of a ring of places
# around its point where neither its box nor the line that leads from it to its point touches a
# placed label, another marker, the drawn lines or the legend, and the box stays inside the axes
# (so never over the title). Debian has no adjustText; this is deterministic, so the same data
# gives the same picture.
LABEL_RINGS = (12, 20, 30, 42, 56, 72, 92)  # offsets, points
LABEL_DIRECTIONS = [(math.cos(math.radians(a)), math.sin(math.radians(a)))
                    for a in (30, -30, 150, -150, 90, -90, 0, 180, 60, -60, 120, -120)]


def label_points(fig, ax, points, avoid, legend):
    """points: (x, y, name) in data coordinates; avoid: more (x, y) to keep labels off. The lines
    already drawn on `ax` are kept clear as well."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    inside = ax.get_window_extent(renderer).padded(-3)
    pad = 5 * fig.dpi / 72  # a marker's half-size and a margin, pixels
    own = ax.transData.transform([(x, y) for x, y, _ in points])
    markers = list(own) + list(ax.transData.transform(list(avoid)))
    # the drawn lines (the Pareto front), as points every few pixels
    lines = []
    for line in ax.get_lines():
        xy = ax.transData.transform(line.get_xydata())
        for a, b in zip(xy, xy[1:]):
            steps = max(1, int(math.dist(a, b) / 4))
            lines += [a + (b - a) * t / steps for t in range(steps + 1)]
    boxes = [legend.get_window_extent(renderer)]

    def place(name, x, y, offset, **line):
        dx, dy = offset
        return ax.annotate(name, (x, y), textcoords="offset points", xytext=offset, fontsize=8,
                           ha="left" if dx > 1 else "right" if dx < -1 else "center",
                           va="bottom" if dy > 1 else "top" if dy < -1 else "center", **line)

    def near(u, v, others):
        return sum(abs(u - a) < pad and abs(v - b) < pad for a, b in others)

    for k, (x, y, name) in enumerate(points):
        # every other marker, and the lines but where they leave this point
        others = (markers[:k] + markers[k + 1:] +
                  [q for q in lines if math.dist(q, own[k]) > 3 * pad])
        best = None  # (clashes, offset, box)
        for offset in [(r * dx, r * dy) for r in LABEL_RINGS for dx, dy in LABEL_DIRECTIONS]:
            trial = place(name, x, y, offset)
            box = trial.get_window_extent(renderer).padded(1.5)
            trial.remove()
            outside = not (inside.contains(box.x0, box.y0) and inside.contains(box.x1, box.y1))
            # the leader, from the point to the box's nearest point, sampled
            (u0, v0), (u1, v1) = own[k], (min(max(own[k][0], box.x0), box.x1),
                                          min(max(own[k][1], box.y0), box.y1))
            leader = [(u0 + (u1 - u0) * t / 8, v0 + (v1 - v0) * t / 8) for t in range(2, 9)]
            clashes = (99 * outside + sum(box.overlaps(b) for b in boxes) +
                       sum(box.contains(a, b) for a, b in others) +
                       sum(near(u, v, others) + sum(b.contains(u, v) for b in boxes)
                           for u, v in leader))
            if best is None or clashes < best[0]:
                best = (clashes, offset, box)
            if clashes == 0:
                break
        place(name, x, y, best[1],
              arrowprops=dict(arrowstyle="-", color="0.5", lw=0.6, shrinkA=1, shrinkB=3))
        boxes.append(best[2])


def tradeoff_plot(report, path):
    plt = pyplot()
    pts = [(m["ms_median"], max(m["err_vs_on_full_max"], 1e-8), m["name"])
           for m in report["models"] if m["name"] != "unlit"]
    rms = {m["name"]: max(m["err_vs_on_full_rms"], 1e-8) for m in report["models"]}
    fig, ax = plt.subplots(figsize=(9, 6), dpi=110)
    for cost, err, name in pts:
        ax.scatter(cost, err, color="tab:blue", zorder=3)
        ax.scatter(cost, rms[name], color="tab:orange", marker="x", zorder=3)
    front = pareto(pts)
    ax.plot([p[0] for p in front], [p[1] for p in front], "--", color="tab:green",
            label="Pareto front (max error)", zorder=2)
    ax.scatter([], [], color="tab:blue", label="max error vs on-full (dense grid)")
    ax.scatter([], [], color="tab:orange", marker="x", label="RMS error vs on-full")
    ax.set_yscale("log")
    # Room above the highest point and beside the outermost for their labels.
    lo, hi = min(p[0] for p in pts), max(p[0] for p in pts)
    ax.set_xlim(lo - 0.12 * (hi - lo), hi + 0.12 * (hi - lo))
    ax.set_ylim(min(min(rms.values()), min(p[1] for p in pts)) / 3, 8 * max(p[1] for p in pts))
    ax.set_xlabel("frame time, ms (median; %dx%d, 24 spheres, %dx MSAA)" %
                  (report["size"][0], report["size"][1], report["samples"]))
    ax.set_ylabel("error against on-full, pi Lr/(rho E0)")
    ax.set_title("onlab: cost against error of every model\n%s" % renderer_name(report["renderer"]))
    ax.grid(True, which="both", alpha=0.3)
    legend = ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    label_points(fig, ax, sorted(pts), [(p[0], rms[p[2]]) for p in pts], legend)
    fig.savefig(path, metadata=PNG_META)


def scaling_plot(report, path):
    plt = pyplot()
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5), dpi=110)
    for model in ("lambert", "on-simple", "on-full"):
        a.plot([r["pixels"] / 1e6 for r in report["resolution"]],
               [r[model] for r in report["resolution"]], "o-", label=model)
        b.plot([r["spheres"] for r in report["sphere_count"]],
               [r[model] for r in report["sphere_count"]], "o-", label=model)
    for primitive in ("points", "tiles"):
        key = "on-full as " + primitive
        rows = [r for r in report["sphere_count"] if key in r]
        if rows:
            b.plot([r["spheres"] for r in rows], [r[key] for r in rows], "--", label=key)
    a.set_xlabel("pixels (millions), 24 spheres")
    a.set_ylabel("frame time, ms")
    a.set_title("against resolution")
    b.set_xscale("log")
    b.set_xlabel("spheres at the same screen coverage, 1280x720")
    b.set_title("against sphere count")
    for ax in (a, b):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    framebuffer = ("impostors, 1 sample RGBA16F" if report.get("geometry") == "impostor" else
                   "mesh, %dx MSAA RGBA32F" % report["samples"])
    fig.suptitle("onlab frame time, %s\n%s" % (framebuffer, renderer_name(report["renderer"])))
    fig.tight_layout()
    fig.savefig(path, metadata=PNG_META)


def write_figures(data, docs):
    """docs/tradeoff.png and docs/scaling.png from a Data (lab.load)."""
    tradeoff_plot(data.bench, Path(docs) / "tradeoff.png")
    scaling_plot(data.scaling, Path(docs) / "scaling.png")


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: python3 -m lab.figures DOCS", file=sys.stderr)
        return 2
    write_figures(load(argv[0]), argv[0])
    return 0


if __name__ == "__main__":
    sys.exit(main())
