#!/usr/bin/python3
"""Turns the benchmark's JSON (docs/data/) into docs/tradeoff.md, docs/tradeoff.png and
docs/scaling.png. Run by scripts/tradeoff; matplotlib from Debian (python3-matplotlib)."""
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

docs = Path(sys.argv[1])
data = docs / "data"
def split_dispatch(report):
    """The per-model rows stay in report["models"]; the uniform-switch rows move to "uniform"."""
    rows = report["models"]
    report["models"] = [m for m in rows if m.get("dispatch", "per-model program") != "uniform switch"]
    report["uniform"] = [m for m in rows if m.get("dispatch") == "uniform switch"]
    return report


bench = split_dispatch(json.loads((data / "bench.json").read_text()))
bench1 = split_dispatch(json.loads((data / "bench-1x.json").read_text()))
scaling = json.loads((data / "scaling.json").read_text())
machine = (data / "machine.txt").read_text().strip()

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


def tradeoff_plot(report, path):
    pts = [(m["ms_median"], max(m["err_vs_on_full_max"], 1e-8), m["name"])
           for m in report["models"] if m["name"] != "unlit"]
    rms = {m["name"]: max(m["err_vs_on_full_rms"], 1e-8) for m in report["models"]}
    fig, ax = plt.subplots(figsize=(9, 5.5), dpi=110)
    for i, (cost, err, name) in enumerate(sorted(pts)):
        ax.scatter(cost, err, color="tab:blue", zorder=3)
        ax.scatter(cost, rms[name], color="tab:orange", marker="x", zorder=3)
        # alternate above and below so that neighbours' labels do not overlap
        ax.annotate(name, (cost, err), textcoords="offset points",
                    xytext=(4, 8 if i % 2 == 0 else -14), fontsize=8, rotation=20)
    front = pareto(pts)
    ax.plot([p[0] for p in front], [p[1] for p in front], "--", color="tab:green",
            label="Pareto front (max error)", zorder=2)
    ax.scatter([], [], color="tab:blue", label="max error vs on-full (dense grid)")
    ax.scatter([], [], color="tab:orange", marker="x", label="RMS error vs on-full")
    ax.set_yscale("log")
    ax.set_xlabel("frame time, ms (median; %dx%d, 24 spheres, %dx MSAA)" %
                  (report["size"][0], report["size"][1], report["samples"]))
    ax.set_ylabel("error against on-full, pi Lr/(rho E0)")
    ax.set_title("onlab: cost against error of every model (%s)" % report["renderer"].split(",")[0])
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    fig.savefig(path, metadata=PNG_META)


def scaling_plot(report, path):
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5), dpi=110)
    for model in ("lambert", "on-simple", "on-full"):
        a.plot([r["pixels"] / 1e6 for r in report["resolution"]],
               [r[model] for r in report["resolution"]], "o-", label=model)
        b.plot([r["spheres"] for r in report["sphere_count"]],
               [r[model] for r in report["sphere_count"]], "o-", label=model)
    a.set_xlabel("pixels (millions), 24 spheres")
    a.set_ylabel("frame time, ms")
    a.set_title("against resolution")
    b.set_xscale("log")
    b.set_xlabel("spheres at the same screen coverage, 1280x720")
    b.set_title("against sphere count")
    for ax in (a, b):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("onlab frame time (%s, %dx MSAA)" % (report["renderer"].split(",")[0],
                                                      report["samples"]))
    fig.tight_layout()
    fig.savefig(path, metadata=PNG_META)


def by_name(report):
    return {m["name"]: m for m in report["models"]}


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
    floor = ms["unlit"] / ms["lambert"]
    out.append("")
    out.append("Where the time goes: the `unlit` floor (a constant colour through the same geometry "
               "and framebuffer) takes %.1f of lambert's %.1f ms (%.0f%%). A ratio of frame times "
               "cannot exceed (floor + shading) / floor, so a target of 1.5x or 1.7x against a "
               "chapter shader needs that shader's shading alone to cost more than %.1f ms; "
               "measured, `chapter-full` shades in %.2f ms and `chapter-simple` in %.2f ms." %
               (ms["unlit"], ms["lambert"], 100 * floor, ms["unlit"] * 0.5,
                m["chapter-full"]["shading_ms"], m["chapter-simple"]["shading_ms"]))
    return "\n".join(out)


def robustness(report):
    m = by_name(report)
    return (
        "The guarded forms (docs/stability.md) against the chapter's unguarded literal code for "
        "the same terms, shading ms above the unlit floor in the production run: L1, `on-full-l1` "
        "%.2f ms against `chapter-full` %.2f ms; the simplified model with 0.57, `on-simple-057` "
        "%.2f ms against `chapter-simple` %.2f ms. The guards cost nothing measurable: the "
        "trig-free and tangent-folded forms they live in are cheaper than the acos/tan/pow they "
        "replace. The chapter's code also skips normalising gamma (errata M1), which would "
        "otherwise cost it a division and two square roots." % (
            m["on-full-l1"]["shading_ms"], m["chapter-full"]["shading_ms"],
            m["on-simple-057"]["shading_ms"], m["chapter-simple"]["shading_ms"]))


def uniform_table(report):
    per = by_name(report)
    out = ["The same frames through the uniform-switch program (every model's code in one shader, "
           "the model chosen by a uniform), interleaved with the rows above in the same run:", "",
           "| model | ms median, uniform switch | ms median, its own program | uniform / own | SPIR-V (uniform) |",
           "|---|---|---|---|---|"]
    for m in report["uniform"]:
        own = per[m["name"]]["ms_median"]
        out.append("| %s | %.2f | %.2f | %.2f | %s |" % (m["name"], m["ms_median"], own, m["ms_median"] / own,
                                                      m["instructions"] if m["instructions"] is not None else "-"))
    out.append("")
    out.append("llvmpipe runs a switch on a uniform as masked SIMD code, so every model pays for "
               "all of them: the uniform-switch program costs about the same for every model, and "
               "more than any model's own program.")
    return "\n".join(out)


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
        out.append("| %s | %.2f (%.2f-%.2f) | %.2f | %.2f | %.2f | %.3g | %.3g | %.3g | %.3g | %.3g | %s | %s |" % (
            m["name"], m["ms_median"], m["ms_min"], m["ms_max"], m["ratio_to_lambert"],
            m["shading_ms"], m["shading_ratio_to_lambert"], m["err_vs_on_full_max"],
            m["err_vs_on_full_rms"], m["err_vs_own_max"], m["err_vs_own_rms"],
            m["frame_vs_own"]["max"], m["instructions"] if m["instructions"] is not None else "-",
            truth_cell(m["name"])))
    return "\n".join(out)


def scaling_commentary(report):
    res = report["resolution"]
    marginal = [(b["lambert"] - a["lambert"]) / (b["pixels"] - a["pixels"]) * 1e6
                for a, b in zip(res, res[1:])]
    fixed = res[0]["lambert"] - res[0]["pixels"] * marginal[0] / 1e6
    counts = report["sphere_count"]
    per_draw = (counts[-1]["lambert"] - counts[0]["lambert"]) / (counts[-1]["spheres"] - counts[0]["spheres"]) * 1e3
    return (
        "Against resolution the cost is affine rather than linear. The marginal cost of a "
        "`lambert` pixel falls from %.0f ns between the two smallest sizes to %.0f ns between "
        "the two largest, and there is a per-frame cost of about %.1f ms (clearing the float "
        "framebuffer, 24 draws, llvmpipe's thread hand-off). The marginal cost falls because a "
        "sphere's triangle count grows with its radius but its pixel count with the square, so "
        "each triangle covers more pixels and its setup and binning are shared among more of "
        "them. "
        "The shading models add a near-constant share on top (at 3840x2160, `on-full` is "
        "%.2fx `lambert`, against %.2fx at 1280x720).\n\n"
        "Against sphere count the pixel count is held constant, yet the frame time grows by "
        "about %.0f us a sphere: every sphere is one draw call with its uniforms, and llvmpipe "
        "sets up and bins each draw separately. From a few hundred spheres on, that per-draw "
        "cost exceeds the shading, and the models' differences shrink to noise (6144 spheres: "
        "%.1f, %.1f and %.1f ms). Instancing would remove it. onlab's grids are small, so it "
        "draws one sphere a call." % (
            marginal[0], marginal[-1], fixed, res[-1]["on-full"] / res[-1]["lambert"],
            [r for r in res if r["width"] == 1280][0]["on-full"] /
            [r for r in res if r["width"] == 1280][0]["lambert"],
            per_draw, counts[-1]["lambert"], counts[-1]["on-simple"], counts[-1]["on-full"]))


def lut_study_doc(report, table_md):
    tables = report["tables"]
    exact = report["on_simple_ms"]
    best = min(tables, key=lambda t: t["err_away_max"])
    fastest = min(tables, key=lambda t: t["ms_median"])
    beats = [t for t in tables if t["ms_median"] < exact]

    def label(t):
        return "%s, %d^2 %s %s" % (t["mapping"], t["size"], t["format"], t["filter"])

    def find(mapping_part, size=512, fmt="R32F", flt="linear"):
        return [t for t in tables if mapping_part in t["mapping"] and t["size"] == size
                and t["format"] == fmt and t["filter"] == flt][0]

    onlab, cos01 = find("(onlab)"), find("cos on [0,1]")
    chap, chap_c = find("(chapter)"), find("texel at its centre")
    lines = [
        "# The LUT study", "",
        "Generated by `./scripts/tradeoff` (`build/onlab bench --lut-study`). The exact, "
        "trig-free `on-simple` takes %.2f ms in the same run; `lambert` %.2f ms." % (exact, report["lambert_ms"]),
        "",
        "- **Does any table beat the exact trig-free form on this renderer?** %s" % (
            "No. Every table is slower than `on-simple` (%.2fx to %.2fx its time), and every one "
            "is less accurate: a table can only add error to the formula it tabulates." % (
                min(t["ratio_to_on_simple"] for t in tables), max(t["ratio_to_on_simple"] for t in tables))
            if not beats else
            "%d of %d tables ran faster than `on-simple` in this run (%s), all of them less accurate." % (
                len(beats), len(tables), ", ".join(label(t) for t in beats[:4]))),
        "- **Domain and centring, at 512^2 R32F linear (max error away from grazing):** onlab's "
        "sqrt(1 - cos) layout %.3g; the same domain indexed by cos %.3g (sqrt(1 - cos^2) has an "
        "infinite slope at cos = 1, which bilinear filtering in cos follows badly near the "
        "normal); the chapter's [-1, 1) with its half-texel offset %.3g; [-1, 1] centred %.3g "
        "(centring helps; the wasted half of each axis does not)." % (
            onlab["err_away_max"], cos01["err_away_max"], chap["err_away_max"], chap_c["err_away_max"]),
        "- **Size:** error falls with size, and memory grows with its square. The most accurate "
        "table is %s: %.3g away from grazing, %d bytes." % (label(best), best["err_away_max"], best["bytes"]),
        "- **Format:** R16F and R32F give nearly the same error. The table's values are smooth "
        "away from the corner, so half precision costs less than the filtering does; it halves "
        "the memory.",
        "- **Filtering:** nearest roughly doubles the error of linear at equal size, and can be "
        "slightly faster. The fastest table in this run was %s (%.2f ms)." % (label(fastest), fastest["ms_median"]),
        "- **At grazing** (either direction beyond 80 deg) every table errs by about 0.43. The "
        "singular corner holds ~1/cos, which no bilinear table follows within a texel of 0.",
        "",
        table_md,
    ]
    (docs / "lut-study.md").write_text("\n".join(lines) + "\n")


lut_study_doc(json.loads((data / "lut-study.json").read_text()), (data / "lut-study.md").read_text())
tradeoff_plot(bench, docs / "tradeoff.png")
scaling_plot(scaling, docs / "scaling.png")

md = [
    "# The speed/accuracy trade",
    "",
    "Generated by `./scripts/tradeoff` (the figures: `docs/data/*.json`). Machine: " + machine + ".",
    "Renderer: " + bench["renderer"] + "; LP_NUM_THREADS " +
    (bench["lp_num_threads"] or "unset (llvmpipe's default)") + ".",
    "",
    "Every model renders a %dx%d frame of 24 spheres (its own model only, sigma 0.1 to 1.1), %d "
    "times after a warm-up, each frame bounded by glFinish, the models interleaved within every "
    "repetition. Errors are in pi Lr/(rho E0) over the dense angle grid of `onlab compare` "
    "(371 800 points: theta_i, theta_r 0 to 90 deg with points at 1e-6 rad and 89.99 deg, phi "
    "0 to 360 deg, sigma 0 to pi/2), through the GLSL; \"own\" is the model's own double "
    "reference, which isolates float and table error; \"frame\" is every pixel of the benchmark "
    "frame read back as float, against the reference at the normal and sigma it was shaded with. "
    "SPIR-V: instructions of the sphere shader specialised for the model, after "
    "`glslangValidator -G` and `spirv-opt -O` (function bodies, labels excluded). The last column "
    "is each closed form against the V-cavity simulation of the paper's own surface (`onlab truth`, "
    "`./scripts/energy`; [truth.md](truth.md)): single-scattering forms against its 1-bounce "
    "value, the others against all bounces, in pi Lr/(rho E0); a `+lut` model is the function its "
    "table approximates plus the table's own error (\"max vs own\")."
    % (bench["size"][0], bench["size"][1], bench["frames"]),
    "",
    "![cost against error](tradeoff.png)",
    "",
    "## The production framebuffer (RGBA32F, %dx MSAA)" % bench["samples"],
    "",
    bench_table(bench),
    "",
    "### Targets",
    "",
    targets(bench),
    "",
    "## The chapter's design: one program, the model a uniform",
    "",
    uniform_table(bench),
    "",
    "## Single-sampled (less fixed cost around the shading)",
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
    "SPIR-V counts `acos`, `atan`, `sin`, `tan` and `pow` as one instruction each (GLSL.std.450 "
    "extended instructions), while llvmpipe expands each into a polynomial of a dozen or more "
    "vector operations. So `chapter-full` (4 acos, sin, 2 tan, 2 pow) counts fewer instructions "
    "than `on-full` (2 atan, divisions, selects) but does not run faster, and a texture fetch "
    "(`+lut`) counts as one instruction but costs more than the arithmetic it replaces: the "
    "fetch runs through llvmpipe's sampler (coordinate scaling, 4 texel reads, filtering).",
    "",
    "## Scaling",
    "",
    "![scaling](scaling.png)",
    "",
    (data / "scaling.md").read_text(),
    "",
    scaling_commentary(scaling),
    "",
    "## The LUT study",
    "",
    "Every table layout, size, format and filter: [lut-study.md](lut-study.md).",
]
(docs / "tradeoff.md").write_text("\n".join(md) + "\n")
