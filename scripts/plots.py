#!/usr/bin/python3
"""Turns the benchmark's JSON (docs/data/) into docs/tradeoff.md, docs/lut-study.md,
docs/tradeoff.png and docs/scaling.png. Run by scripts/tradeoff; matplotlib from Debian
(python3-matplotlib). Every conclusion in the prose is chosen from the figures it is about: a
difference of times is called one only where the interleaved frames show it (see Difference)."""
import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

docs = Path(sys.argv[1])
data = docs / "data"
def split_dispatch(report):
    """The per-model rows of the main geometry stay in report["models"]; the uniform-switch rows
    move to "uniform", and the rows of the compared mesh geometry (bench --geometry both) to
    "mesh"."""
    rows = report["models"]
    main = [m for m in rows if m.get("geometry", "impostor") != "mesh" or
            all(r.get("geometry") == "mesh" for r in rows)]
    report["mesh"] = [m for m in rows if m not in main]
    report["models"] = [m for m in main if m.get("dispatch", "per-model program") != "uniform switch"]
    report["uniform"] = [m for m in main if m.get("dispatch") == "uniform switch"]
    return report


# The production path, each model through its own program: the figures of every section but two.
bench = split_dispatch(json.loads((data / "bench.json").read_text()))
# Those two compare designs in one run, frames interleaved: the uniform switch beside the per-model
# programs, and the mesh beside the impostors. Interleaved with costlier frames, a cheap frame
# takes longer than in a run of its own (the unlit floor most: docs/tradeoff.md), so neither run
# gives the production figures.
bench_uniform = split_dispatch(json.loads((data / "bench-uniform.json").read_text()))
bench_mesh = split_dispatch(json.loads((data / "bench-mesh.json").read_text()))
bench1 = split_dispatch(json.loads((data / "bench-1x.json").read_text()))
scaling = json.loads((data / "scaling.json").read_text())
machine = (data / "machine.txt").read_text().strip()
instructions_path = data / "instructions.json"  # ./scripts/instructions (callgrind)
instructions = json.loads(instructions_path.read_text()) if instructions_path.exists() else None
floor_time_path = data / "floor-time.json"  # scripts/floor_time.py (./scripts/tradeoff)
floor_time = json.loads(floor_time_path.read_text()) if floor_time_path.exists() else None

# Matplotlib writes its version and a creation date into PNG metadata unless told not to:
# the same data must give the same bytes.
PNG_META = {"Software": None}


def pareto(points):
    """Points (cost, error, name) on the front: none both cheaper and more accurate."""
    front = []
    for p in sorted(points):
        if not front or p[1] < front[-1][1]:
            front.append(p)
    return front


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


def by_name(report):
    return {m["name"]: m for m in report["models"]}


# onlab bench leaves a shading figure null where the row's frames were not slower than the unlit
# floor's beyond the floor's noise, and an error figure null where it was not measured.
NOT_MEASURABLE = "not measurable at this size"
# Issue 13's target for the unlit floor: at most this share of an on-full frame.
FLOOR_SHARE_GOAL = 0.3


def cell(value, fmt, empty=NOT_MEASURABLE):
    return empty if value is None else fmt % value


def shading_text(ms):
    """'2.19 ms', or the reason there is no figure."""
    return cell(ms, "%.2f ms")


# --- A difference of frame times against the noise ------------------------------------------------
# Every study interleaves what it times: frame k of one row ran beside frame k of every other, so
# the frames pair up, and a drift of the machine hits both of a pair alike. The sign test asks how
# often one of the pair was the slower: under "neither is slower" that count is Binomial(n, 1/2).
# It assumes nothing about the noise's shape (llvmpipe's frame times have long tails), and with few
# frames it cannot call any difference (3 frames: p >= 0.25), which is the honest answer.
ALPHA = 0.05


class Difference:
    def __init__(self, a, b):
        pairs = [(x, y) for x, y in zip(a, b) if x != y]  # ties say nothing either way
        self.frames = len(pairs)
        self.slower = sum(x > y for x, y in pairs)
        k = min(self.slower, self.frames - self.slower)
        tail = sum(math.comb(self.frames, i) for i in range(k + 1)) / 2 ** self.frames
        self.p = min(1.0, 2 * tail)
        self.verdict = 0 if self.p >= ALPHA else (1 if 2 * self.slower > self.frames else -1)

    def frames_text(self):
        """'slower in 27 of 30 interleaved frames, sign test p = 1e-05' (or faster)."""
        k = self.slower if 2 * self.slower >= self.frames else self.frames - self.slower
        return "%s in %d of %d interleaved frames, sign test p = %.2g" % (
            "slower" if k == self.slower else "faster", k, self.frames, self.p)


def difference(a, b):
    """a against b, frame by frame; None where the data has no per-frame times."""
    return Difference(a, b) if a and b else None


LEVEL = "sign test at the %g%% level" % (100 * ALPHA)


def unjudged(what):
    return "%s is not judged here: this data has no per-frame times (./scripts/tradeoff records them)" % what


def shares(values):
    """'a to b' of a list of ratios, or 'a' if they agree to the digits shown."""
    lo, hi = "%.2f" % min(values), "%.2f" % max(values)
    return lo if lo == hi else "%s to %s" % (lo, hi)


def targets(report):
    m = by_name(report)
    ms = {k: v["ms_median"] for k, v in m.items()}
    rows = [
        ("on-simple <= 1.2x lambert", ms["on-simple"] / ms["lambert"], "<=", 1.2),
        ("on-simple faster than chapter-simple by >= 1.7x", ms["chapter-simple"] / ms["on-simple"], ">=", 1.7),
        ("on-simple faster than chapter-simple+lut by >= 1.7x", ms["chapter-simple+lut"] / ms["on-simple"], ">=", 1.7),
        ("on-full <= 1.6x lambert", ms["on-full"] / ms["lambert"], "<=", 1.6),
        ("on-full keeps its bound (max vs own <= 1e-5)", m["on-full"]["err_vs_own_max"], "<=", 1e-5),
        ("on-full faster than chapter-full by >= 1.5x", ms["chapter-full"] / ms["on-full"], ">=", 1.5),
    ]
    out = ["| target | measured | met |", "|---|---|---|"]
    for name, value, op, limit in rows:
        ok = value <= limit if op == "<=" else value >= limit
        out.append("| %s | %.3g | %s |" % (name, value, "yes" if ok else "**no**"))
    floor = ms["unlit"]
    # (floor + chapter shading) / (floor + onlab shading) < (floor + chapter shading) / floor, so
    # a speed-up of x needs the chapter shader's shading alone above (x - 1) * floor.
    needs = []
    for name, speedup in (("chapter-full", 1.5), ("chapter-simple", 1.7)):
        shading, need = m[name]["shading_ms"], (speedup - 1) * floor
        if shading is None:
            needs.append("`%s`'s %.1fx needs more than %.1f ms, and its shading is %s (within the "
                         "floor's noise), so the floor cannot rule it in or out" % (
                             name, speedup, need, NOT_MEASURABLE))
            continue
        needs.append("`%s`'s %.1fx needs more than %.1f ms, and it shades in %.2f ms (%s)" % (
            name, speedup, need, shading,
            "ruled out on this renderer" if shading <= need else "not ruled out by the floor"))
    out.append("")
    out.append("Where the time goes: the `unlit` floor (a constant colour through the same geometry "
               "and framebuffer) takes %.1f of lambert's %.1f ms (%.0f%%). A ratio of frame times "
               "cannot exceed (floor + shading) / floor, so a target of x against a chapter shader "
               "needs that shader's shading alone to cost more than (x - 1) times the floor: %s." %
               (floor, ms["lambert"], 100 * floor / ms["lambert"], "; ".join(needs)))
    return "\n".join(out)


def geometry_section(report, production):
    """The impostors against the mesh (the earlier renderer), measured in one run: frame
    ratios and each path's shading; then the floor's share and the shading targets in the
    production run (the impostors alone); and the image quality against the 16x-supersampled
    CPU frame."""
    if not report.get("mesh"):
        return "Not measured in this run (`bench --geometry both` measures it)."
    new, old = by_name(report), {m["name"]: m for m in report["mesh"]}
    out = ["Both geometries timed in the same run (`bench --geometry both`, "
           "docs/data/bench-mesh.json), frames interleaved: %s. The floor and shading targets "
           "below are the production run's (each model through its own impostor program, "
           "docs/data/bench.json, as in the sections after this one): interleaved with costlier "
           "frames, a cheap frame takes longer than in a run of its own (unlit %.2f ms here "
           "against %.2f ms there), so that this run's floor share is not the renderer's." % (
               report["geometry"], new["unlit"]["ms_median"],
               by_name(production)["unlit"]["ms_median"]), "",
           "| model | mesh ms | impostor ms | mesh / impostor | impostor shading ms | mesh shading ms |",
           "|---|---|---|---|---|---|"]
    cell = lambda v: NOT_MEASURABLE if v is None else "%.2f" % v
    for name, m in new.items():
        if name in old:
            out.append("| %s | %.2f | %.2f | %.2f | %s | %s |" % (
                name, old[name]["ms_median"], m["ms_median"], old[name]["ms_median"] / m["ms_median"],
                cell(m["shading_ms"]), cell(old[name]["shading_ms"])))
    ms = {k: v["ms_median"] for k, v in new.items()}
    prod = by_name(production)
    shade = {k: v["shading_ms"] for k, v in prod.items()}
    rows = [("lambert frame >= 5x faster than the mesh", old["lambert"]["ms_median"] / ms["lambert"], ">=", 5),
            ("on-full frame >= 5x faster than the mesh", old["on-full"]["ms_median"] / ms["on-full"], ">=", 5),
            ("unlit floor <= %.0f%% of an on-full frame (production run)" % (100 * FLOOR_SHARE_GOAL),
             prod["unlit"]["ms_median"] / prod["on-full"]["ms_median"], "<=", FLOOR_SHARE_GOAL)]
    # Shading is frame time above the unlit floor; a ratio needs both shadings measurable.
    ratio = lambda a, b: shade[a] / shade[b] if shade.get(a) and shade.get(b) else None
    rows += [("on-simple shading <= 1/1.7 (0.588) of chapter-simple's (production run)", ratio("on-simple", "chapter-simple"), "<=", 1 / 1.7),
             ("on-simple shading <= 1.5x lambert's (production run)", ratio("on-simple", "lambert"), "<=", 1.5),
             ("on-full shading <= 1/1.5 (0.667) of chapter-full's (production run)", ratio("on-full", "chapter-full"), "<=", 1 / 1.5)]
    counts = scaling["sphere_count"]
    rows.append(("on-full frame at %d spheres <= 1.5x at %d, the same screen covered (scaling run)" % (
        counts[-1]["spheres"], counts[0]["spheres"]), counts[-1]["on_full_ratio_to_24"], "<=", 1.5))
    out += ["", "| target | measured | met |", "|---|---|---|"]
    for name, value, op, limit in rows:
        if value is None:
            out.append("| %s | %s | - |" % (name, NOT_MEASURABLE))
            continue
        ok = value <= limit if op == "<=" else value >= limit
        out.append("| %s | %.3g | %s |" % (name, value, "yes" if ok else "**no**"))
    out += ["", "Image quality against the same frame rendered on the CPU with 16 subsamples a pixel, "
            "each the double reference at its exact normal (|difference| in radiance, E0 = pi, over "
            "every pixel a sphere reaches; silhouette: centre within a pixel of a rim):", "",
            "| model | geometry | max | RMS | silhouette max | silhouette RMS |", "|---|---|---|---|---|---|"]
    for m in report["models"] + report["mesh"]:
        q = m.get("vs_supersampled")
        if q:
            out.append("| %s | %s | %.3g | %.3g | %.3g | %.3g |" % (
                m["name"], m.get("geometry", "impostor"), q["max"], q["rms"], q["silhouette_max"],
                q["silhouette_rms"]))
    return "\n".join(out)


def replaced_time_doc(ft, counts, dearer):
    """The impostor's normal and on_geometry's sines in production's form and in the one each
    replaced, timed by scripts/floor_time.py and counted by scripts/instructions.py: what
    llvmpipe's shading time follows. `dearer`: on-full costs more a shading instruction than
    chapter-full in this run (the paragraph above)."""
    timed = ft.get("replaced_shading_ms") if ft else None
    if not timed:
        return ""
    variants = {v["variant"]: v for v in (counts or {}).get("variants", [])}
    base = {r["model"]: r["total"] for r in (counts or {}).get("rows", [])
            if r["geometry"] == "impostor" and not r["uniform_switch"]}
    new = timed["production"]

    def more(name, model):
        """How many % more shading instructions the variant `name` runs in `model`'s frame."""
        rows = {r["model"]: r["total"] for r in variants[name]["rows"]}
        return 100 * ((rows[model] - rows["unlit"]) / (base[model] - base["unlit"]) - 1)

    def fewer_and_slower(name, model):
        """Whether the old form ran fewer instructions and more time in `model`'s frame."""
        return name in variants and more(name, model) < 0 and timed[name][model] > new[model]

    def counted(name, models):
        """' Counted (the variant "...", below), the old form runs 24% fewer shading ...'."""
        if name not in variants:
            return ""
        parts = []
        for model in models:
            m = more(name, model)
            parts.append(("%.0f%% %s shading instructions in `%s`'s frame" if not parts else
                          "%.0f%% %s in `%s`'s") % (abs(m), "more" if m >= 0 else "fewer", model))
        return " Counted (the variant \"%s\", below), the old form runs %s." % (
            variants[name]["what"], " and ".join(parts))

    normal, sines = timed["normal_one_path"], timed["sines_after_dot"]
    if fewer_and_slower("normal_one_path", "lambert"):
        normal_lesson = ("So a pixel's shading time here follows the chain of slow operations "
                         "that it waits on, one after another, more than the number of "
                         "instructions it runs%s." % (
                             ": one reason why `on-full` costs more a shading instruction than "
                             "the chapter's shaders (above)" if dearer else ""))
    else:
        normal_lesson = "In this run the old form did not run fewer instructions and more time."
    sines_opening = ("on_geometry's sines are the same lesson."
                     if fewer_and_slower("sines_after_dot", "on-full") else
                     "on_geometry's sines, timed the same way.")
    return ("The impostor's normal shows what the shading time follows. llvmpipe computes both "
            "sides of the choice between a fully covered pixel's normal and a silhouette "
            "pixel's, for every pixel, and every shading step waits for the normal. In the form "
            "that production replaced, the silhouette's scale was a division after dist's square "
            "root, and z a square root after the scaled xy: one slow operation after another, "
            "on every pixel's path. Production's inside waits on d alone, and the silhouette's "
            "slow operations run side by side (glsl/sphere.frag). Timed in the same rounds "
            "(`scripts/floor_time.py`, docs/data/floor-time.json), `on-full` shades in %.2f ms "
            "with production's normal against %.2f ms with the old one, and `lambert` in %.2f "
            "against %.2f.%s %s\n\n"
            "%s Production takes them as |N x L| and |N x V|, which do not wait for N.L; the "
            "form it replaced took them as the lengths of the tangent-plane projections, which "
            "are computed from N.L. Timed in the same rounds, `on-full` shades in %.2f ms with "
            "production's sines against %.2f ms with the projections'.%s" % (
                new["on-full"], normal["on-full"], new["lambert"], normal["lambert"],
                counted("normal_one_path", ("lambert", "on-full")), normal_lesson,
                sines_opening, new["on-full"], sines["on-full"],
                counted("sines_after_dot", ("on-full",))))


def shading_analysis(report):
    """Where the shading time goes, from this run's figures: each model's shading above the unlit
    floor beside its SPIR-V size (spirv-opt -O of the same program), so that a reader sees whether
    time follows the instruction count; the conclusion is chosen from the figures."""
    m = by_name(report)
    out = ["| model | shading ms | SPIR-V instructions | shading us per instruction |", "|---|---|---|---|"]
    per = {}
    for name in ("lambert", "on-simple", "chapter-simple", "on-full", "chapter-full", "on-simple+lut"):
        row = m.get(name)
        if not row:
            continue
        sh, n = row["shading_ms"], row["instructions"]
        if sh is not None and n:
            per[name] = 1000 * sh / n
        out.append("| %s | %s | %s | %s |" % (name, NOT_MEASURABLE if sh is None else "%.2f" % sh,
                                            n if n else "-", "%.1f" % per[name] if name in per else "-"))
    out.append("")
    pairs = [("on-simple", "chapter-simple"), ("on-full", "chapter-full")]
    words = []
    for a, b in pairs:
        if a in m and b in m and m[a]["instructions"] and m[b]["instructions"] and a in per and b in per:
            words.append("`%s` compiles to %d instructions against `%s`'s %d (%.2fx) and shades in "
                         "%.2fx its time" % (a, m[a]["instructions"], b, m[b]["instructions"],
                                             m[a]["instructions"] / m[b]["instructions"],
                                             m[a]["shading_ms"] / m[b]["shading_ms"]))
    if words:
        trig = [per[k] for k in ("chapter-simple", "chapter-full") if k in per]
        free = [per[k] for k in ("on-simple", "on-full") if k in per]
        out.append("SPIR-V counts a built-in (`acos`, `atan`, `sin`, `tan`, `sqrt`) as one "
                   "instruction, while llvmpipe expands the trigonometric ones into inline "
                   "polynomial code: " + "; ".join(words) + ". " +
                   ("Per SPIR-V instruction the chapter's shaders cost %s us against "
                    "onlab's %s. " % (span(trig), span(free))
                    if trig and free else "") + speedup_verdict(m))
    out += ["", instruction_analysis(instructions, report), "", replaced_forms(instructions)]
    return "\n".join(out)


def span(values):
    """'26 to 31', or '26' where both ends round alike."""
    lo, hi = "%.0f" % min(values), "%.0f" % max(values)
    return lo if lo == hi else lo + " to " + hi


def speedup_verdict(m):
    """Whether onlab's forms reach the chapter's claimed speed-ups in shading time, from the
    figures: the conclusion of the paragraph above."""
    met, unmet = [], []
    for a, b, claim in (("on-simple", "chapter-simple", 1.7), ("on-full", "chapter-full", 1.5)):
        if a in m and b in m and m[a]["shading_ms"] and m[b]["shading_ms"]:
            speedup = m[b]["shading_ms"] / m[a]["shading_ms"]
            (met if speedup >= claim else unmet).append(
                "`%s` shades %.2fx as fast as `%s` (the chapter claims %.1fx)" % (a, speedup, b,
                                                                                 claim))
    parts = []
    if met:
        parts.append("; ".join(met) + ": the claim holds on llvmpipe")
    if unmet:
        parts.append("; ".join(unmet) + ": short of the claim here")
    return ". ".join(parts) + "." if parts else ""


def replaced_forms(counts):
    """What the production shaders' forms save: the frames counted again with the forms they
    replaced patched back in (scripts/instructions.py, VARIANTS)."""
    found = counts.get("variants") if counts else None
    if not found:
        return ""
    base = {r["model"]: r for r in counts["rows"]
            if r["geometry"] == "impostor" and not r["uniform_switch"]}

    def floor_of(rows):
        return next(r["total"] for r in rows if r["model"] == "unlit")

    def shading_of(rows):
        floor = floor_of(rows)
        return {r["model"]: r["total"] - floor for r in rows}

    cols = [(v["what"], shading_of(v["rows"])) for v in found]
    names = [n for n in found[0]["rows"] if n["model"] != "unlit"]
    floor = floor_of(base.values())
    # The floor's frame in the variants' runs that leave it unpatched (within 1%) against the
    # production run's: how far two runs of the same frame came apart.
    apart = [abs(floor_of(v["rows"]) - floor) for v in found
             if abs(floor_of(v["rows"]) / floor - 1) < 0.01]
    noise = (" Each variant is counted in a run of its own: there the unpatched floor's frame came "
             "out up to %.2f M from the production run's, so a shading figure here is good to "
             "about that." % (max(apart) / 1e6)) if apart else ""
    out = ["The forms the shaders replaced, patched back into a copy of glsl/ one at a time "
           "(`./scripts/instructions`, docs/data/instructions.json \"variants\"): the shading "
           "instructions of each model's frame, in M above the unlit floor, and the floor's "
           "whole frame." + noise, "",
           "| model | production | " + " | ".join(w for w, _ in cols) + " |",
           "|---|---|" + "---|" * len(cols),
           "| unlit (the floor's frame) | %.2f | %s |" % (floor / 1e6, " | ".join(
               "%.2f (%+.0f%%)" % (floor_of(v["rows"]) / 1e6,
                                   100 * (floor_of(v["rows"]) / floor - 1)) for v in found))]
    for row in names:
        name = row["model"]
        out.append("| %s | %.2f | %s |" % (name, base[name]["shading"] / 1e6, " | ".join(
            "%.2f (%+.0f%%)" % (c[name] / 1e6, 100 * (c[name] / base[name]["shading"] - 1))
            for _, c in cols)))
    out.append("")

    def most(variant):
        c = next((c for v, (_, c) in zip(found, cols) if v["variant"] == variant), None)
        if not c:
            return None
        name = max((r["model"] for r in names), key=lambda n: c[n] / base[n]["shading"])
        return name, 100 * (c[name] / base[name]["shading"] - 1)

    words = []
    lut = most("lut_uniform")
    if lut:
        words.append(("With the LUT switch a uniform, `%s` runs %.0f%% more shading instructions: "
                      "llvmpipe runs at least part of the side of a uniform's branch that no "
                      "pixel takes, so each model's program is compiled with the switch a "
                      "constant (glsl/sphere.frag); the chapter's one program keeps it a "
                      "uniform." if lut[1] > 5 else "The LUT switch as a uniform costs at most "
                      "`%s`'s %+.0f%%.") % lut)
    atan = most("gl_atan")
    if atan:
        words.append(("With the GL's atan, `%s` runs %.0f%% more: on_angle's polynomial "
                      "(glsl/brdf/oren_nayar.glsl) replaces it." if atan[1] > 5 else
                      "The GL's atan would cost at most `%s`'s %+.0f%%.") % atan)
    view = most("view_uniform")
    if view:
        words.append(("With the view a uniform, `%s` runs %.0f%% more: the orthographic "
                      "camera views every pixel along +z, so glsl/sphere.frag has the view a "
                      "constant, which each model's code folds in." if view[1] > 5 else
                      "The view as a uniform would cost at most `%s`'s %+.0f%%.") % view)
    frame = next((v for v in found if v["variant"] == "frame_uniforms"), None)
    if frame:
        more = 100 * (floor_of(frame["rows"]) / floor - 1)
        c = shading_of(frame["rows"])
        every = all(c[r["model"]] > base[r["model"]]["shading"] for r in names)
        if more > 2:
            words.append("With the frame's values (the light, E0, the background) read as "
                         "uniforms in sphere.frag, the floor runs %+.0f%%%s: llvmpipe reads a "
                         "uniform in a fragment shader at a far higher cost than a flat input, so "
                         "impostor.vert passes them on flat." % (
                             more, " and every model more shading" if every else ""))
        else:
            words.append("Reading the frame's values as uniforms in sphere.frag moves the floor "
                         "by %+.0f%%." % more)
    division = next((v for v in found if v["variant"] == "constant_divisions"), None)
    if division:
        c = shading_of(division["rows"])
        more = {n: 100 * (c[n] / base[n]["shading"] - 1) for n in ("lambert", "on-full")}
        words.append("With the divisions by constants written as divisions (x / PI), `lambert` "
                     "runs %.0f%% more shading instructions and `on-full` %.0f%% more: llvmpipe "
                     "divides, one division for each channel of a vec3, so the shaders multiply "
                     "by the reciprocal, which the compiler folds, and by the colour last." % (
                         more["lambert"], more["on-full"]))
    out.append(" ".join(words))
    return "\n".join(out)


def floor_time_doc(ft):
    """The floor's time taken apart (docs/data/floor-time.json), with what it means for the
    floor's target."""
    if not ft:
        return []
    steps = ft["steps"]
    out = ["", "The same steps timed (`scripts/floor_time.py`, run by `./scripts/tradeoff`; "
           "docs/data/floor-time.json), with a first step of the points drawn off the screen, no "
           "fragment shaded: each step a bench process of its own, the steps alternating over %d "
           "rounds, each figure the median of the rounds' median frames:" % ft["rounds"],
           "", "| step | ms | added |", "|---|---|---|"]
    before = 0.0
    for st in steps + [{"what": "`on-full`'s frame, beside the floor's", "ms": ft["on_full_ms"]}]:
        out.append("| %s | %.2f | %.2f |" % (st["what"], st["ms"], st["ms"] - before))
        before = st["ms"]
    ms = {st["step"]: st["ms"] for st in steps}
    # Every model's frame is the floor plus its shading, so the floor's share of on-full's frame
    # is F / (F + S): at most the goal g where F <= g / (1 - g) S, 3/7 S for g = 0.3. The frame
    # shrinks with the floor; holding it fixed would ask less of the floor than the target does.
    shading = ft["on_full_ms"] - ms["unlit"]
    limit = FLOOR_SHARE_GOAL / (1 - FLOOR_SHARE_GOAL) * shading
    constant_share = ms["constant"] / (ms["constant"] + shading)
    words = ("%.0f%% of the floor's %.2f ms is llvmpipe writing the impostors' pixels with a "
             "constant colour (%.2f ms above the frame without a fragment), and %.0f%% the "
             "coverage and the colour that the floor adds to it. " % (
                 100 * (ms["constant"] - ms["off-screen"]) / ms["unlit"], ms["unlit"],
                 ms["constant"] - ms["off-screen"],
                 100 * (ms["unlit"] - ms["constant"]) / ms["unlit"]))
    words += ("`on-full` shades in %.2f ms above the floor, and every frame is the floor plus its "
              "shading, so a floor of at most %.0f%% of `on-full`'s frame costs at most %g/%g of that "
              "shading: %.2f ms. " % (shading, 100 * FLOOR_SHARE_GOAL, FLOOR_SHARE_GOAL,
                                      1 - FLOOR_SHARE_GOAL, limit))
    if ms["unlit"] <= limit:
        words += "The floor, at %.2f ms, is within it." % ms["unlit"]
    elif ms["constant"] > limit:
        words += ("The constant colour's frame alone takes %.2f ms, the least that any shader "
                  "writing these pixels costs: as a floor it would be %.2f of `on-full`'s frame. "
                  "So on llvmpipe no shader brings this frame's floor to its target: only a "
                  "cheaper write of each pixel would (fewer pixels take as much off the shading "
                  "as off the floor)." % (ms["constant"], constant_share))
    else:
        words += ("The constant colour's frame takes %.2f ms, %.2f of `on-full`'s frame as a "
                  "floor: the coverage and the colour are what stand between." % (
                      ms["constant"], constant_share))
    return out + ["", words]


def instruction_analysis(counts, report):
    """The same frames counted by callgrind (./scripts/instructions): what each costs in executed
    instructions, JIT shader code and llvmpipe's C code apart, against the bench's time."""
    if not counts:
        return "Instruction counts of llvmpipe's code under callgrind were not taken for this run."
    rows = [r for r in counts["rows"] if r["geometry"] == "impostor" and not r["uniform_switch"]]
    mesh = {r["model"]: r for r in counts["rows"] if r["geometry"] == "mesh"}
    c = {r["model"]: r for r in rows}
    t = by_name(report)
    out = ["### Instructions a frame (callgrind)", "",
           "Counted by `./scripts/instructions` (docs/data/instructions.json): the bench's frame, "
           "one of each model after the warm-up, under callgrind with llvmpipe on the calling "
           "thread (LP_NUM_THREADS=0) and no shader cache; only the instructions run inside the "
           "timed frame. Unlike time, the counts repeat on one machine: to the instruction on "
           "CTest's valgrind_instructions frame (96x54), within 0.01% on the bench's (two runs "
           "of `./scripts/instructions` differed by 0.001% at most); another CPU "
           "may get other JIT code. "
           "\"JIT\": llvmpipe's compiled shaders (and its per-state fragment pipeline); \"C "
           "code\": libOSMesa (binning, rasterization, clears). Time: the production run's "
           "(docs/data/bench.json).",
           "",
           "| model | M instructions | JIT | C code | shading M (above unlit) | shading x lambert "
           "| shading ms | ns per shading instruction | mesh M instructions |",
           "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        tm = t.get(r["model"], {})
        sh = tm.get("shading_ms")
        per = "%.3f" % (1e6 * sh / r["shading"]) if sh and r["shading"] > 0 else "-"
        sx = r["shading_x_lambert"]
        out.append("| %s | %.2f | %.2f | %.2f | %.2f | %s | %s | %s | %s |" % (
            r["model"], r["total"] / 1e6, r["jit"] / 1e6, r["llvmpipe_c"] / 1e6, r["shading"] / 1e6,
            "-" if sx is None else "%.2f" % sx, NOT_MEASURABLE if sh is None else "%.2f" % sh, per,
            "%.1f" % (mesh[r["model"]]["total"] / 1e6) if r["model"] in mesh else "-"))
    out.append("")
    words = []
    if "unlit" in c and "on-full" in c:
        words.append("The unlit floor is %.0f%% of an `on-full` frame's instructions (%.0f%% of its "
                     "time above)." % (100 * c["unlit"]["total"] / c["on-full"]["total"],
                                       100 * t["unlit"]["ms_median"] / t["on-full"]["ms_median"]))
    for a, b, target in (("on-simple", "chapter-simple", 1 / 1.7), ("on-full", "chapter-full", 1 / 1.5),
                         ("on-simple", "lambert", 1.5)):
        if a in c and b in c and c[b]["shading"] > 0:
            ta, tb = t.get(a, {}).get("shading_ms"), t.get(b, {}).get("shading_ms")
            words.append("`%s` shades in %.2fx `%s`'s instructions%s (target %.2g)" % (
                a, c[a]["shading"] / c[b]["shading"], b,
                " and %.2fx its time" % (ta / tb) if ta and tb else "", target))
    if len(words) > 1:
        words = [words[0], "; ".join(words[1:]) + "."]
    out.append(" ".join(words))
    steps = counts.get("floor_steps")
    if steps:
        out += ["", "The floor taken apart (`./scripts/instructions` again: the unlit frame with "
                "sphere.frag's main() replaced, step by step, in a copy of glsl/):", "",
                "| step | M instructions | JIT | C code | JIT added |", "|---|---|---|---|---|"]
        before = 0
        for st in steps:
            out.append("| %s | %.2f | %.2f | %.2f | %.2f |" % (
                st["what"], st["total"] / 1e6, st["jit"] / 1e6, st["llvmpipe_c"] / 1e6,
                (st["jit"] - before) / 1e6))
            before = st["jit"]
        last = steps[-1]
        out += ["", "Of the floor's %.1f M instructions, %.0f%% are llvmpipe's C code (binning, "
                "rasterization, the clear of the RGBA16F target), the same for every model; %.0f%% "
                "run the impostors' fragments with a constant colour, %.0f%% the coverage and "
                "%.0f%% the colour and its compositing over the background." % (
                    last["total"] / 1e6, 100 * last["llvmpipe_c"] / last["total"],
                    100 * steps[0]["jit"] / last["total"],
                    100 * (steps[1]["jit"] - steps[0]["jit"]) / last["total"],
                    100 * (last["jit"] - steps[1]["jit"]) / last["total"])]
    out += floor_time_doc(floor_time)
    fine = counts.get("fine_grid")
    if fine:
        f = {r["model"]: r for r in fine["rows"]}
        coarse = {r["model"]: r for r in fine["coarse_rows"]}  # the same run, 24 spheres
        n = fine["grid"][0] * fine["grid"][1]
        parts = []
        for name in ("unlit", "on-full"):
            if name in f and name in coarse:
                parts.append("%s %.1f M against %.1f M (JIT code %.2fx, C code %.2fx)" % (
                    "the unlit floor" if name == "unlit" else "`on-full`", f[name]["total"] / 1e6,
                    coarse[name]["total"] / 1e6, f[name]["jit"] / coarse[name]["jit"],
                    f[name]["llvmpipe_c"] / coarse[name]["llvmpipe_c"]))
        if parts:
            out += ["", "The same frame with %d spheres covering the same screen (`bench --grid "
                    "%dx%d`, drawn as %s; counted by `./scripts/instructions` too): %s. %s" % (
                        n, fine["grid"][0], fine["grid"][1], fine.get("drawn_as", "points"),
                        "; ".join(parts),
                        "The tiles shade every pixel of the grid's cells, gaps included, and each "
                        "pays for finding its cell and reading its sigma; they set up a triangle "
                        "a program, not a point a sphere (Scaling, below)."
                        if fine.get("drawn_as") == "tiles" else
                        "The pixels are the same; the C code grows with the points set up and "
                        "binned, the JIT code with the 4x4 blocks shaded whole along the points' "
                        "edges (Scaling, below).")]
    def ns_per_instruction(name):
        sh = t.get(name, {}).get("shading_ms")
        return 1e6 * sh / c[name]["shading"] if name in c and sh and c[name]["shading"] > 0 else None

    pairs = [(a, b, ns_per_instruction(a), ns_per_instruction(b))
             for a, b in (("on-simple", "chapter-simple"), ("on-full", "chapter-full"))]
    pairs = [p for p in pairs if p[2] and p[3]]
    slower = [p for p in pairs if p[2] > 1.15 * p[3]]  # onlab's form dearer a shading instruction
    if pairs:
        figures = "; ".join("`%s` %.3f ns a shading instruction against `%s`'s %.3f" % (a, na, b, nb)
                            for a, b, na, nb in pairs)
        out.append("")
        if slower:
            out.append("Time does not follow the instruction count between onlab's forms and the "
                       "chapter's: %s. %s %s fewer or as many instructions, but slower ones. "
                       "Which ones a count of the whole frame cannot say (callgrind sees "
                       "llvmpipe's JIT code as one anonymous function a shader)." % (
                           figures, " and ".join("`%s`" % p[0] for p in slower),
                           "runs" if len(slower) == 1 else "run"))
        else:
            out.append("Time follows the instruction count: %s. The trig-free forms are not "
                       "shorter on llvmpipe, whose `acos`, `sin` and `tan` are polynomials of "
                       "multiply-adds about as long as what the trig-free forms do instead." %
                       figures)
    replaced = replaced_time_doc(floor_time, counts, any(p[0] == "on-full" for p in slower))
    if replaced:
        out += ["", replaced]
    return "\n".join(out)


def robustness(report):
    m = by_name(report)
    pairs = (("L1", "on-full-l1", "chapter-full"),
             ("the simplified model with 0.57", "on-simple-057", "chapter-simple"))
    parts, verdicts = [], []
    for what, guarded, chapter in pairs:
        d = difference(m[guarded]["ms"], m[chapter]["ms"])
        verdicts.append(d.verdict if d else None)
        parts.append("%s, `%s` %s against `%s` %s%s" % (
            what, guarded, shading_text(m[guarded]["shading_ms"]), chapter,
            shading_text(m[chapter]["shading_ms"]),
            " (the guarded form %s)" % d.frames_text() if d else ""))
    if None in verdicts:
        conclusion = unjudged("Whether the guards cost anything") + "."
    elif all(v < 0 for v in verdicts):
        conclusion = ("The guards cost nothing measurable: both guarded forms ran faster than the "
                      "chapter's, as the trig-free and tangent-folded forms they live in are "
                      "cheaper than the acos/tan/pow they replace.")
    elif any(v > 0 for v in verdicts):
        conclusion = ("Here a guarded form ran slower than the chapter's code: the guards, or the "
                      "forms they live in, cost time on this renderer.")
    else:
        conclusion = ("No cost of the guards is measurable in this run: %s within the "
                      "frame-to-frame noise." % (
                          "both differences are" if all(v == 0 for v in verdicts) else
                          "one guarded form ran faster, the other's difference is"))
    return ("The guarded forms (docs/stability.md) against the chapter's unguarded literal code for "
            "the same terms, shading ms above the unlit floor in the production run: %s. %s The "
            "chapter's code also skips normalising gamma (errata M1), which would otherwise cost it "
            "a division and two square roots." % ("; ".join(parts), conclusion))


def uniform_table(report):
    per = by_name(report)
    out = ["The same frames through the uniform-switch program (every model's code in one shader, "
           "the model chosen by a uniform), interleaved in one run (docs/data/bench-uniform.json) "
           "with each model through its own program:", "",
           "| model | ms median, uniform switch | ms median, its own program | uniform / own | SPIR-V (uniform) |",
           "|---|---|---|---|---|"]
    for m in report["uniform"]:
        own = per[m["name"]]["ms_median"]
        out.append("| %s | %.2f | %.2f | %.2f | %s |" % (m["name"], m["ms_median"], own, m["ms_median"] / own,
                                                      m["instructions"] if m["instructions"] is not None else "-"))
    out.append("")
    out.append(uniform_commentary(report))
    return "\n".join(out)


def uniform_commentary(report):
    per, rows = by_name(report), report["uniform"]
    if not rows:
        return ""
    # The costliest uniform-switch row against the cheapest: choosing the extremes makes a
    # difference easier to find, so "no difference" is the cautious reading.
    lo = min(rows, key=lambda m: m["ms_median"])
    hi = max(rows, key=lambda m: m["ms_median"])
    spread = difference(hi["ms"], lo["ms"])
    against_own = [difference(m["ms"], per[m["name"]]["ms"]) for m in rows]
    if spread is None or None in against_own:
        return unjudged("How the uniform switch compares with each model's own program") + "."
    counts = [sum(d.verdict == v for d in against_own) for v in (1, 0, -1)]
    text = ("The uniform-switch program took %.2f ms (`%s`) to %.2f ms (`%s`): %s (`%s` against "
            "`%s`: %s). Against each model's own program it was slower for %d of the %d models, "
            "indistinguishable for %d and faster for %d (%s)." % (
                lo["ms_median"], lo["name"], hi["ms_median"], hi["name"],
                "the same for every model within the noise of %d frames" % spread.frames
                if spread.verdict == 0 else
                "what it costs depends on the model it runs",
                hi["name"], lo["name"], spread.frames_text(), counts[0], len(rows), counts[1],
                counts[2], LEVEL))
    if spread.verdict == 0 and counts[2] == 0:
        text += (" That is what masked SIMD execution predicts: llvmpipe runs a switch on a uniform "
                 "as masked vector code, so every model pays for all of them.")
    return text


def counts_and_time(report):
    """Where the SPIR-V count and the frame time disagree, judged on this run."""
    m = by_name(report)
    out = ["SPIR-V counts `acos`, `atan`, `sin`, `tan` and `pow` as one instruction each "
           "(GLSL.std.450 extended instructions), while llvmpipe expands each into a polynomial of "
           "a dozen or more vector operations."]
    if m["chapter-full"]["instructions"] is None:
        out.append("This run has no SPIR-V counts (glslangValidator or spirv-tools missing).")
        return " ".join(out)

    def timed(a, b):
        """(verdict, 'runs slower than `b` (slower in ...)') for a against b."""
        d = difference(m[a]["ms"], m[b]["ms"])
        if d is None:
            return None, "against `%s`: %s" % (b, unjudged("its speed"))
        word = {1: "runs slower than", 0: "runs neither faster nor slower, within the noise, than",
                -1: "runs faster than"}
        return d.verdict, "%s `%s` (%s)" % (word[d.verdict], b, d.frames_text())

    ins = {k: m[k]["instructions"] for k in ("chapter-full", "on-full", "on-simple", "on-simple+lut")}
    verdict, text = timed("chapter-full", "on-full")
    fewer = ins["chapter-full"] < ins["on-full"]
    out.append("`chapter-full` (4 acos, sin, 2 tan, 2 pow) counts %d instructions and `on-full` "
               "(two angles by polynomial, divisions, selects) %d, and `chapter-full` %s%s" % (
                   ins["chapter-full"], ins["on-full"], text,
                   ": fewer instructions, no less time." if fewer and verdict is not None and verdict >= 0
                   else "."))
    verdict, text = timed("on-simple+lut", "on-simple")
    out.append("A texture fetch (`+lut`) counts as one instruction: `on-simple+lut` counts %d, "
               "`on-simple` %d, and `on-simple+lut` %s%s" % (
                   ins["on-simple+lut"], ins["on-simple"], text,
                   ": the fetch runs through llvmpipe's sampler (coordinate scaling, 4 texel reads, "
                   "filtering), which costs more than the arithmetic it replaces." if verdict == 1
                   else "."))
    return " ".join(out)


# The closed forms against the V-cavity simulation (scripts/energy), where it has been run.
truth_path = data / "truth-errors.json"
truth = json.loads(truth_path.read_text()) if truth_path.exists() else None


def truth_cell(name):
    """max / RMS against the simulation: 1 bounce for the single-scattering forms, all for the rest."""
    e = truth["models"].get(name.replace("+lut", "")) if truth else None
    if e is None:
        return "-"
    k = e["compared_with"]
    return "%.3g / %.3g (%s)" % (e[k]["max"], e[k]["rms"], "1 bounce" if k == "1bounce" else "all")


def bench_table(report):
    out = ["| model | ms median (min-max) | x lambert | shading ms | shading x lambert | max vs on-full "
           "| RMS vs on-full | max vs own | RMS vs own | frame max vs own | SPIR-V | max / RMS vs V-cavity simulation |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for m in report["models"]:
        frame = m["frame_vs_own"]
        out.append("| %s | %.2f (%.2f-%.2f) | %.2f | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            m["name"], m["ms_median"], m["ms_min"], m["ms_max"], m["ratio_to_lambert"],
            cell(m["shading_ms"], "%.2f"), cell(m["shading_ratio_to_lambert"], "%.2f"),
            cell(m["err_vs_on_full_max"], "%.3g", "-"), cell(m["err_vs_on_full_rms"], "%.3g", "-"),
            cell(m["err_vs_own_max"], "%.3g", "-"), cell(m["err_vs_own_rms"], "%.3g", "-"),
            cell(frame and frame["max"], "%.3g", "-"), cell(m["instructions"], "%s", "-"),
            truth_cell(m["name"])))
    return "\n".join(out)


def same_frame(bench, scaling):
    """The benchmark frame is timed by the bench and twice by the scaling study: whether the three
    agree, and what a difference between runs means."""
    size = tuple(bench["size"])
    rows = [r for r in scaling["resolution"] if (r["width"], r["height"]) == size]
    if not rows or size != (1280, 720) or bench["samples"] != scaling["samples"]:
        return ""
    at_size, at_24 = rows[0], scaling["sphere_count"][0]
    b = by_name(bench)
    lam, full = b["lambert"], b["on-full"]
    text = ("The benchmark frame (1280x720, 24 spheres, %dx MSAA) is timed three times in these "
            "pages: `lambert` takes %.2f ms in the production table (%.2f to %.2f over its %d "
            "frames), %.2f ms at 1280x720 against resolution and %.2f ms at 24 spheres against "
            "count. The studies draw it alike (the bench's scene, timing loop and warm-up), so " % (
                bench["samples"], lam["ms_median"], lam["ms_min"], lam["ms_max"], bench["frames"],
                at_size["lambert"], at_24["lambert"]))
    if all(lam["ms_min"] <= r["lambert"] <= lam["ms_max"] for r in (at_size, at_24)):
        return text + "the three agree within the bench's frame-to-frame spread."
    shading = (full["ms_median"] - lam["ms_median"], at_size["on-full"] - at_size["lambert"])
    text += ("a difference beyond the bench's frame-to-frame spread is not the frame's: the bench "
             "and the scaling study are separate runs, minutes apart, and on a shared machine a "
             "frame time is the machine's state as well as the frame's (llvmpipe splits each frame "
             "over one thread a CPU: a neighbour that takes a CPU can double it). Compare within "
             "one table, "
             "where the models are interleaved: `on-full` over `lambert` is %.2f ms in the bench "
             "and %.2f ms in the scaling run" % shading)
    drift = abs(lam["ms_median"] - at_size["lambert"])
    if abs(shading[0] - shading[1]) < drift / 2:
        text += (", closer than the frame times (%.2f ms apart): what moved between the runs is "
                 "mostly the fixed cost around the shading" % drift)
    return text + "."


def scaling_commentary(report):
    res, counts = report["resolution"], report["sphere_count"]
    frames = lambda row, model: row.get("ms", {}).get(model)  # noqa: E731
    marginal = [(b["lambert"] - a["lambert"]) / (b["pixels"] - a["pixels"]) * 1e6
                for a, b in zip(res, res[1:])]
    fixed = res[0]["lambert"] - res[0]["pixels"] * marginal[0] / 1e6
    share = fixed / res[0]["lambert"]
    text = []
    # A per-frame cost of a tenth of the smallest frame or more is what "affine" is taken to mean.
    text.append("Against resolution the cost is %s: a per-frame cost of about %.1f ms (%.0f%% of "
                "the smallest frame; clearing the float framebuffer, the draws, llvmpipe's thread "
                "hand-off)." % ("affine rather than linear" if share >= 0.1 else "close to linear",
                                fixed, 100 * share))
    trend = ("falls" if marginal[-1] < 0.9 * marginal[0] else
             "rises" if marginal[-1] > 1.1 * marginal[0] else "stays about the same")
    text.append("The marginal cost of a `lambert` pixel %s from %.0f ns between the two smallest "
                "sizes to %.0f ns between the two largest%s" % (
                    trend, marginal[0], marginal[-1],
                    ": a sphere's point is set up and binned once whatever its size, and the "
                    "4x4 blocks only partly inside it, shaded whole along its edge, grow with its "
                    "radius while its pixels grow with the square." if trend == "falls" else "."))
    at_1280 = [r for r in res if r["width"] == 1280][0]
    big = res[-1]
    ratio = lambda r: r["on-full"] / r["lambert"]  # noqa: E731
    # The share is "near-constant" if the two ratios differ less than one ratio varies over the
    # frames of one size (its interquartile range).
    spread = []
    for r in (at_1280, big):
        a, b = frames(r, "on-full"), frames(r, "lambert")
        if a and b:
            q = sorted(x / y for x, y in zip(a, b))
            spread.append(q[(3 * len(q)) // 4] - q[len(q) // 4])
    figures = "at %dx%d, `on-full` is %.2fx `lambert`, against %.2fx at 1280x720" % (
        big["width"], big["height"], ratio(big), ratio(at_1280))
    if len(spread) < 2:
        text.append("The shading models add a share on top (%s); %s." % (
            figures, unjudged("whether it is constant")))
    elif abs(ratio(big) - ratio(at_1280)) <= max(spread):
        text.append("The shading models add a near-constant share on top (%s: a difference within "
                    "the spread of that ratio over one size's frames, %.2f)." % (figures, max(spread)))
    else:
        text.append("The shading models' share changes with size (%s: a difference beyond the "
                    "spread of that ratio over one size's frames, %.2f)." % (figures, max(spread)))
    para = ["Against sphere count the pixel count is held constant."]
    both = [c for c in counts if "on-full as points" in c and "on-full as tiles" in c]
    if both:
        para += count_primitives(both, report.get("tile_cell_px"))
    else:
        per_draw = ((counts[-1]["lambert"] - counts[0]["lambert"]) /
                    (counts[-1]["spheres"] - counts[0]["spheres"]))  # ms a sphere
        para.append("The frame time %s by about %.1f us a sphere%s" % (
            "grows" if per_draw > 0 else "changes", 1e3 * per_draw,
            ": every sphere is one draw call with its uniforms, and llvmpipe sets up and bins "
            "each draw separately." if per_draw > 0 else "."))
    para.append("The renderer's own `on-full` frame at %d spheres costs %.2fx its frame at %d." % (
        counts[-1]["spheres"], counts[-1]["on_full_ratio_to_24"], counts[0]["spheres"]))
    last = counts[-1]
    d = difference(frames(last, "on-full"), frames(last, "lambert"))
    para.append("At %d spheres (%.1f, %.1f and %.1f ms for lambert, on-simple and on-full) %s." % (
        last["spheres"], last["lambert"], last["on-simple"], last["on-full"],
        unjudged("whether the models still differ") if d is None else
        "the models cannot be told apart within the noise of %d frames (`on-full` against "
        "`lambert`: %s)" % (d.frames, d.frames_text())
        if d.verdict == 0 else
        "`on-full` still differs from `lambert`, by %.0f%% (%s)" % (
            100 * (last["on-full"] / last["lambert"] - 1), d.frames_text())))
    return " ".join(text) + "\n\n" + " ".join(para)


def count_primitives(rows, tile_cell_px):
    """The sphere-count rows' on-full frames as points and as tiles: what each costs, and where
    the one becomes the cheaper."""
    points = [r["on-full as points"] for r in rows]
    tiles = [r["on-full as tiles"] for r in rows]
    first, last = rows[0], rows[-1]
    per_point = (points[-1] - points[0]) / (last["spheres"] - first["spheres"])  # ms a sphere
    out = ["As points, `on-full`'s frame grows from %.2f ms at %d spheres to %.2f ms at %d, about "
           "%.2f us a sphere: llvmpipe sets up and bins a point a sphere, and shades every 4x4 "
           "block a point touches whole (under a mask), so that a sphere a few pixels across pays "
           "for a block several times its size." % (points[0], first["spheres"], points[-1],
                                                     last["spheres"], 1e3 * per_point)]
    out.append("As tiles (one triangle per rectangle of a program's cells, cut by the scissor) it "
               "stays between %.2f and %.2f ms: every block inside a rectangle is shaded whole, "
               "and each pixel pays instead for finding its cell and reading its column's sigma; "
               "the gaps between the spheres are shaded too, so that tiles cost more where the "
               "spheres are few and large (%.2f against %.2f ms at %d spheres)." % (
                   min(tiles), max(tiles), tiles[0], points[0], first["spheres"]))
    cheaper = [r for r in rows if r["on-full as tiles"] < r["on-full as points"]]
    dearer = [r for r in rows if r["on-full as tiles"] >= r["on-full as points"]]
    if cheaper and dearer and tile_cell_px:
        out.append("Tiles are the cheaper from cells of %.1f px down, points from %.1f px up: the "
                   "renderer draws tiles where the grid's cells are at most %g px "
                   "(RenderOptions::tile_cell_px)." % (
                       max(r["cell_px"] for r in cheaper), min(r["cell_px"] for r in dearer),
                       tile_cell_px))
    return out


def full_model_section(table_md):
    """The LUT study's full-model part (arithmetic, 2D RGBA table, the chapter's 3D table), measured
    in its run: the section as the study wrote it."""
    heading = "## The full model through a table"
    if heading not in table_md:
        return ""
    return heading + " (from the LUT study's run)" + table_md.split(heading, 1)[1].rstrip("\n")


def lut_study_doc(report, table_md, bench):
    tables = report["tables"]
    exact = report["on_simple_ms"]
    exact_frames = report.get("baseline_ms", {}).get("on-simple")
    best = min(tables, key=lambda t: t["err_away_max"])
    fastest = min(tables, key=lambda t: t["ms_median"])
    # The exact form's own error over the same grid: this run's if it has it, else the bench's
    # (on-simple against its own double reference, the whole grid).
    exact_err = report.get("on_simple_err_away_max", by_name(bench)["on-simple"]["err_vs_own_max"])

    def label(t):
        return "%s, %d^2 %s %s" % (t["mapping"], t["size"], t["format"], t["filter"])

    def find(mapping_part, size=512, fmt="R32F", flt="linear"):
        return [t for t in tables if mapping_part in t["mapping"] and t["size"] == size
                and t["format"] == fmt and t["filter"] == flt][0]

    def series(key):
        """Tables that differ only in `key`, grouped."""
        groups = {}
        for t in tables:
            groups.setdefault(tuple(t[k] for k in ("mapping", "size", "format", "filter") if k != key), []).append(t)
        return list(groups.values())

    lines = [
        "# The LUT study", "",
        "Generated by `./scripts/tradeoff` (`build/onlab bench --lut-study`). The exact, "
        "trig-free `on-simple` takes %.2f ms in the same run; `lambert` %.2f ms." % (exact, report["lambert_ms"]),
        "",
        "- **Does any table beat the exact trig-free form on this renderer?** " +
        lut_speed(tables, exact_frames, exact_err, best, label),
        lut_domain(find),
        "- **Size:** %s, and memory grows with its square. The most accurate table is %s: %.3g "
        "away from grazing, %d bytes." % (lut_size(series("size")), label(best), best["err_away_max"], best["bytes"]),
        lut_format_filter(series("format"), series("filter"), fastest, label),
        lut_grazing(series("size")),
        "",
        table_md,
    ]
    (docs / "lut-study.md").write_text("\n".join(lines) + "\n")


def lut_speed(tables, exact_frames, exact_err, best, label):
    ratios = [t["ratio_to_on_simple"] for t in tables]
    verdicts = [difference(t.get("ms"), exact_frames) for t in tables]
    if None in verdicts:
        # No per-frame times: the medians alone, said as such.
        beats = [t for t in tables if t["ratio_to_on_simple"] < 1]
        speed = ("By the medians (%.2fx to %.2fx on-simple's time), %s; %s." % (
            min(ratios), max(ratios),
            "no table was faster" if not beats else
            "%d of %d tables were faster" % (len(beats), len(tables)),
            unjudged("whether that exceeds the noise")))
    else:
        faster = [t for t, d in zip(tables, verdicts) if d.verdict < 0]
        same = sum(d.verdict == 0 for d in verdicts)
        speed = "%s Against on-simple's frames, %d of %d tables were slower, %d indistinguishable and %d faster (%s; %.2fx to %.2fx its time by the medians)%s." % (
            "Yes, in this run:" if faster else "No." if same == 0 else "Not measurably.",
            len(tables) - same - len(faster), len(tables), same, len(faster), LEVEL,
            min(ratios), max(ratios),
            "" if not faster else " (%s)" % ", ".join(label(t) for t in faster[:4]))
    worse = sum(t["err_away_max"] > exact_err for t in tables)
    if worse == len(tables):
        accuracy = ("Every one is less accurate: the best errs by %.3g away from grazing, the "
                    "exact form by %.2g (float rounding), as a table can only add error to the "
                    "formula it tabulates." % (best["err_away_max"], exact_err))
    else:
        accuracy = ("%d tables are as accurate as the exact form's float rounding (%.2g) away from "
                    "grazing." % (len(tables) - worse, exact_err))
    return speed + " " + accuracy


def lut_domain(find):
    onlab, cos01 = find("(onlab)"), find("cos on [0,1]")
    chap, chap_c = find("(chapter)"), find("texel at its centre")
    e = lambda t: t["err_away_max"]  # noqa: E731
    centring = ("centring helps" if e(chap_c) < e(chap) else "centring does not help")
    half = ("the wasted half of each axis does not" if e(chap_c) > e(onlab) else
            "even with the wasted half of each axis it matches onlab's layout")
    return ("- **Domain and centring, at 512^2 R32F linear (max error away from grazing):** onlab's "
            "sqrt(1 - cos) layout %.3g; the same domain indexed by cos %.3g%s; the chapter's "
            "[-1, 1) with its half-texel offset %.3g; [-1, 1] centred %.3g (%s; %s)." % (
                e(onlab), e(cos01),
                " (sqrt(1 - cos^2) has an infinite slope at cos = 1, which bilinear filtering in "
                "cos follows badly near the normal)" if e(cos01) > e(onlab) else "",
                e(chap), e(chap_c), centring, half))


def lut_size(groups):
    falls = sum(all(a["err_away_max"] > b["err_away_max"]
                    for a, b in zip(g, g[1:])) for g in
                [sorted(g, key=lambda t: t["size"]) for g in groups])
    if falls == len(groups):
        return "error falls with size in every series"
    return ("error falls with every doubling of size in %d of the %d series of one mapping, format "
            "and filter (in the other %d some doubling does not lower it)" % (
                falls, len(groups), len(groups) - falls))


def lut_format_filter(by_format, by_filter, fastest, label):
    def ratios(groups, key, num, den):
        out = []
        for g in groups:
            t = {x[key]: x for x in g}
            if t[den]["err_away_max"] > 0:
                out.append(t[num]["err_away_max"] / t[den]["err_away_max"])
        return sorted(out)

    fmt, flt = ratios(by_format, "format", "R16F", "R32F"), ratios(by_filter, "filter", "nearest", "linear")
    fmt_median, flt_median = fmt[len(fmt) // 2], flt[len(flt) // 2]
    format_line = ("- **Format:** R16F's error is %s times R32F's (median %.2f)%s; it halves the "
                   "memory." % (shares(fmt), fmt_median,
                                ", so half precision costs less accuracy than nearest filtering "
                                "does" if abs(fmt_median - 1) < abs(flt_median - 1) else ""))
    # Speed of nearest against linear, frame by frame where the data has the frames.
    diffs = []
    for g in by_filter:
        t = {x["filter"]: x for x in g}
        diffs.append(difference(t["nearest"].get("ms"), t["linear"].get("ms")))
    if None in diffs:
        speed = unjudged("whether it is faster")
    else:
        faster = sum(d.verdict < 0 for d in diffs)
        slower = sum(d.verdict > 0 for d in diffs)
        speed = ("it was faster than linear for %d of %d tables and slower for %d (%s)"
                 % (faster, len(diffs), slower, LEVEL))
    return format_line + "\n" + (
        "- **Filtering:** nearest errs %s times as much as linear at equal size (median %.2f); %s. "
        "The fastest table in this run was %s (%.2f ms)." % (
            shares(flt), flt_median, speed, label(fastest), fastest["ms_median"]))


def lut_grazing(by_size):
    """The grazing error, and whether size changes it (by more than 10% within a series)."""
    g = [t["err_grazing_max"] for series in by_size for t in series]
    fixed = all(max(t["err_grazing_max"] for t in series) <= 1.1 * min(t["err_grazing_max"] for t in series)
                for series in by_size)
    return ("- **At grazing** (either direction beyond 80 deg) every table errs by %s%s" % (
        "%.2g" % min(g) if "%.2g" % min(g) == "%.2g" % max(g) else "%.2g to %.2g" % (min(g), max(g)),
        ", whatever its size: the singular corner holds ~1/cos, which no bilinear table follows "
        "within a texel of 0." if fixed else "; in some series size changes it."))


lut_study_doc(json.loads((data / "lut-study.json").read_text()), (data / "lut-study.md").read_text(), bench)
tradeoff_plot(bench, docs / "tradeoff.png")
scaling_plot(scaling, docs / "scaling.png")

md = [
    "# The speed/accuracy trade",
    "",
    "Generated by `./scripts/tradeoff` (the figures: `docs/data/*.json`). Machine: " + machine + ".",
    "Renderer: " + bench["renderer"] + "; LP_NUM_THREADS " +
    (bench["lp_num_threads"] or "unset (llvmpipe's default)") + ".",
    "",
    ("Every model renders a %dx%d frame of 24 spheres (its own model only, sigma 0.1 to 1.1), %d "
    "times after a warm-up, each frame bounded by glFinish, the models interleaved within every "
    "repetition. Errors are in pi Lr/(rho E0) over the dense angle grid of `onlab compare` "
    "(371 800 points: theta_i, theta_r 0 to 90 deg with points at 1e-6 rad and 89.99 deg, phi "
    "0 to 360 deg, sigma 0 to pi/2), through the GLSL; \"own\" is the model's own double "
    "reference, which isolates float and table error; \"frame\" is every pixel of the benchmark "
    "frame read back as float, against the reference at the normal and sigma it was shaded with. "
    "SPIR-V: instructions of the sphere shader specialised for the model, after "
    "`glslangValidator -G` and `spirv-opt -O` (function bodies, labels excluded). \"shading ms\": "
    "the median above the `unlit` floor (a constant colour through the same geometry and "
    "framebuffer), given where the model's frames were slower than the floor's beside them "
    "beyond the floor's noise (sign test at the 5%% level), else \"" + NOT_MEASURABLE + "\". The "
    "last column "
    "is each closed form against the V-cavity simulation of the paper's own surface (`onlab truth`, "
    "`./scripts/energy`; [truth.md](truth.md)): single-scattering forms against its 1-bounce "
    "value, the others against all bounces, in pi Lr/(rho E0); a `+lut` model is the function its "
    "table approximates plus the table's own error (\"max vs own\").")
    % (bench["size"][0], bench["size"][1], bench["frames"]),
    "",
    "![cost against error](tradeoff.png)",
    "",
    "## The renderer: impostors against the mesh",
    "",
    geometry_section(bench_mesh, bench),
    "",
    "## Where the shading time goes",
    "",
    shading_analysis(bench),
    "",
    "## The production renderer (%s)" % bench.get("geometry", "%dx MSAA RGBA32F" % bench["samples"]).split(";")[0],
    "",
    bench_table(bench),
    "",
    "### Targets",
    "",
    targets(bench),
    "",
    "## The chapter's design: one program, the model a uniform",
    "",
    uniform_table(bench_uniform),
    "",
    "## The mesh single-sampled (its fixed cost without MSAA)",
    "",
    bench_table(bench1),
    "",
    targets(bench1),
    "",
    "## The cost of robustness",
    "",
    robustness(bench),
    "",
    "## Where counts and time disagree",
    "",
    counts_and_time(bench),
    "",
    "## Scaling",
    "",
    "![scaling](scaling.png)",
    "",
    (data / "scaling.md").read_text(),
    "",
    scaling_commentary(scaling),
    "",
    same_frame(bench, scaling),
    "",
    "## The LUT study",
    "",
    "Every table layout, size, format and filter: [lut-study.md](lut-study.md).",
    "",
    full_model_section((data / "lut-study.md").read_text()),
]
(docs / "tradeoff.md").write_text("\n".join(md) + "\n")
