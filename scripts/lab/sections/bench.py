"""The bench's sections of docs/tradeoff.md: the table of every model, the targets, the
impostors against the mesh, the chapter's one program, the cost of robustness and where the
SPIR-V count and the time disagree."""
from lab.load import by_name
from lab.sections.common import FLOOR_SHARE_GOAL, NOT_MEASURABLE, cell, met_rows, shading_text
from lab.stats import between, level_text, unjudged

# The chapter's claims and onlab's targets against the production run: (what, a over b of the
# frames' medians, or of a figure; "<=" or ">="; the limit).
FRAME_TARGETS = [
    ("on-simple <= 1.2x lambert", ("on-simple", "lambert"), "<=", 1.2),
    ("on-simple faster than chapter-simple by >= 1.7x", ("chapter-simple", "on-simple"), ">=", 1.7),
    ("on-simple faster than chapter-simple+lut by >= 1.7x", ("chapter-simple+lut", "on-simple"),
     ">=", 1.7),
    ("on-full <= 1.6x lambert", ("on-full", "lambert"), "<=", 1.6),
    ("on-full keeps its bound (max vs own <= 1e-5)", "on-full", "<=", 1e-5),
    ("on-full faster than chapter-full by >= 1.5x", ("chapter-full", "on-full"), ">=", 1.5),
]
# The speed-ups a chapter shader must reach, for the floor's bound on them.
SPEEDUPS = (("chapter-full", 1.5), ("chapter-simple", 1.7))

FLOOR_BOUND = (
    "Where the time goes: the `unlit` floor (a constant colour through the same geometry and "
    "framebuffer) takes %.1f of lambert's %.1f ms (%.0f%%). A ratio of frame times cannot exceed "
    "(floor + shading) / floor, so a target of x against a chapter shader needs that shader's "
    "shading alone to cost more than (x - 1) times the floor: %s.")


def floor_need(name, speedup, floor, shading):
    """Whether the floor alone rules out a chapter shader's speed-up: (floor + chapter shading) /
    (floor + onlab shading) < (floor + chapter shading) / floor, so a speed-up of x needs the
    chapter shader's shading above (x - 1) * floor."""
    need = (speedup - 1) * floor
    if shading is None:
        return ("`%s`'s %.1fx needs more than %.1f ms, and its shading is %s (within the floor's "
                "noise), so the floor cannot rule it in or out" % (name, speedup, need,
                                                                   NOT_MEASURABLE))
    return "`%s`'s %.1fx needs more than %.1f ms, and it shades in %.2f ms (%s)" % (
        name, speedup, need, shading,
        "ruled out on this renderer" if shading <= need else "not ruled out by the floor")


def targets(report):
    m = by_name(report)
    ms = {k: v["ms_median"] for k, v in m.items()}
    rows = [(what, ms[of[0]] / ms[of[1]] if isinstance(of, tuple) else m[of]["err_vs_own_max"],
             op, limit) for what, of, op, limit in FRAME_TARGETS]
    floor = ms["unlit"]
    needs = [floor_need(name, x, floor, m[name]["shading_ms"]) for name, x in SPEEDUPS]
    return "\n".join(met_rows(rows) + ["", FLOOR_BOUND % (
        floor, ms["lambert"], 100 * floor / ms["lambert"], "; ".join(needs))])


GEOMETRY_INTRO = (
    "Both geometries timed in the same run (`bench --geometry both`, docs/data/bench-mesh.json), "
    "frames interleaved: %s. The floor and shading targets below are the production run's (each "
    "model through its own impostor program, docs/data/bench.json, as in the sections after this "
    "one): interleaved with costlier frames, a cheap frame takes longer than in a run of its own "
    "(unlit %.2f ms here against %.2f ms there), so that this run's floor share is not the "
    "renderer's.")
QUALITY_INTRO = (
    "Image quality against the same frame rendered on the CPU with 16 subsamples a pixel, each the "
    "double reference at its exact normal (|difference| in radiance, E0 = pi, over every pixel a "
    "sphere reaches; silhouette: centre within a pixel of a rim):")
# Shading against shading in the production run: (what, a, b, limit on a's over b's).
SHADING_TARGETS = [
    ("on-simple shading <= 1/1.7 (0.588) of chapter-simple's (production run)", "on-simple",
     "chapter-simple", 1 / 1.7),
    ("on-simple shading <= 1.5x lambert's (production run)", "on-simple", "lambert", 1.5),
    ("on-full shading <= 1/1.5 (0.667) of chapter-full's (production run)", "on-full",
     "chapter-full", 1 / 1.5),
]


def geometry_targets(new, old, production, scaling):
    """The impostors' targets: the frame against the mesh's, the floor's share, the shading
    ratios (a ratio needs both shadings measurable) and the frame's growth with sphere count."""
    prod = by_name(production)
    shade = {k: v["shading_ms"] for k, v in prod.items()}
    rows = [("%s frame >= 5x faster than the mesh" % name,
             old[name]["ms_median"] / new[name]["ms_median"], ">=", 5)
            for name in ("lambert", "on-full")]
    rows.append(("unlit floor <= %.0f%% of an on-full frame (production run)" %
                 (100 * FLOOR_SHARE_GOAL),
                 prod["unlit"]["ms_median"] / prod["on-full"]["ms_median"], "<=", FLOOR_SHARE_GOAL))
    rows += [(what, shade[a] / shade[b] if shade.get(a) and shade.get(b) else None, "<=", limit)
             for what, a, b, limit in SHADING_TARGETS]
    counts = scaling["sphere_count"]
    rows.append(("on-full frame at %d spheres <= 1.5x at %d, the same screen covered (scaling run)"
                 % (counts[-1]["spheres"], counts[0]["spheres"]),
                 counts[-1]["on_full_ratio_to_24"], "<=", 1.5))
    return met_rows(rows)


def geometry_section(report, production, scaling):
    """The impostors against the mesh (the earlier renderer), measured in one run: frame
    ratios and each path's shading; then the floor's share and the shading targets in the
    production run (the impostors alone); and the image quality against the 16x-supersampled
    CPU frame."""
    if not report.get("mesh"):
        return "Not measured in this run (`bench --geometry both` measures it)."
    new, old = by_name(report), {m["name"]: m for m in report["mesh"]}
    out = [GEOMETRY_INTRO % (report["geometry"], new["unlit"]["ms_median"],
                             by_name(production)["unlit"]["ms_median"]), "",
           "| model | mesh ms | impostor ms | mesh / impostor | impostor shading ms | mesh shading "
           "ms |", "|---|---|---|---|---|---|"]
    for name, m in new.items():
        if name in old:
            out.append("| %s | %.2f | %.2f | %.2f | %s | %s |" % (
                name, old[name]["ms_median"], m["ms_median"],
                old[name]["ms_median"] / m["ms_median"], cell(m["shading_ms"], "%.2f"),
                cell(old[name]["shading_ms"], "%.2f")))
    out += [""] + geometry_targets(new, old, production, scaling)
    out += ["", QUALITY_INTRO, "", "| model | geometry | max | RMS | silhouette max | silhouette "
            "RMS |", "|---|---|---|---|---|---|"]
    for m in report["models"] + report["mesh"]:
        q = m.get("vs_supersampled")
        if q:
            out.append("| %s | %s | %.3g | %.3g | %.3g | %.3g |" % (
                m["name"], m.get("geometry", "impostor"), q["max"], q["rms"], q["silhouette_max"],
                q["silhouette_rms"]))
    return "\n".join(out)


# The guarded forms against the chapter's unguarded code for the same terms.
GUARDED = (("L1", "on-full-l1", "chapter-full"),
           ("the simplified model with 0.57", "on-simple-057", "chapter-simple"))
ROBUSTNESS = (
    "The guarded forms (docs/stability.md) against the chapter's unguarded literal code for the "
    "same terms, shading ms above the unlit floor in the production run: %s. %s The chapter's code "
    "also skips normalising gamma (errata M1), which would otherwise cost it a division and two "
    "square roots.")
GUARDS_FASTER = (
    "The guards cost nothing measurable: both guarded forms ran faster than the chapter's, as the "
    "trig-free and tangent-folded forms they live in are cheaper than the acos/tan/pow they "
    "replace.")
GUARDS_SLOWER = (
    "Here a guarded form ran slower than the chapter's code: the guards, or the forms they live "
    "in, cost time on this renderer.")


def guards_conclusion(verdicts):
    if None in verdicts:
        return unjudged("Whether the guards cost anything") + "."
    if all(v < 0 for v in verdicts):
        return GUARDS_FASTER
    if any(v > 0 for v in verdicts):
        return GUARDS_SLOWER
    return ("No cost of the guards is measurable in this run: %s within the frame-to-frame "
            "noise." % ("both differences are" if all(v == 0 for v in verdicts) else
        "one guarded form ran faster, the other's difference is"))


def robustness(report):
    m = by_name(report)
    parts, verdicts = [], []
    for what, guarded, chapter in GUARDED:
        d = between(report, guarded, chapter)
        verdicts.append(d.verdict if d else None)
        parts.append("%s, `%s` %s against `%s` %s%s" % (
            what, guarded, shading_text(m[guarded]["shading_ms"]), chapter,
            shading_text(m[chapter]["shading_ms"]),
            " (the guarded form %s)" % d.frames_text() if d else ""))
    return ROBUSTNESS % ("; ".join(parts), guards_conclusion(verdicts))


UNIFORM_INTRO = (
    "The same frames through the uniform-switch program (every model's code in one shader, the "
    "model chosen by a uniform), interleaved in one run (docs/data/bench-uniform.json) with each "
    "model through its own program:")


def uniform_table(report):
    per = by_name(report)
    out = [UNIFORM_INTRO, "",
           "| model | ms median, uniform switch | ms median, its own program | uniform / own | "
           "SPIR-V (uniform) |", "|---|---|---|---|---|"]
    for m in report["uniform"]:
        own = per[m["name"]]["ms_median"]
        out.append("| %s | %.2f | %.2f | %.2f | %s |" % (
            m["name"], m["ms_median"], own, m["ms_median"] / own,
            m["instructions"] if m["instructions"] is not None else "-"))
    return "\n".join(out + ["", uniform_commentary(report)])


UNIFORM_SPREAD = (
    "The uniform-switch program took %.2f ms (`%s`) to %.2f ms (`%s`): %s (`%s` against `%s`: "
    "%s). Against each model's own program it was slower for %d of the %d models, "
    "indistinguishable for %d and faster for %d (%s).")
MASKED_SIMD = (
    " That is what masked SIMD execution predicts: llvmpipe runs a switch on a uniform as masked "
    "vector code, so every model pays for all of them.")


def uniform_commentary(report):
    rows = report["uniform"]
    if not rows:
        return ""
    # The costliest uniform-switch row against the cheapest: choosing the extremes makes a
    # difference easier to find, so "no difference" is the cautious reading.
    lo = min(rows, key=lambda m: m["ms_median"])
    hi = max(rows, key=lambda m: m["ms_median"])
    spread = between(report, hi["label"], lo["label"]) if "label" in hi else None
    against_own = [between(report, m.get("label"), m["name"]) for m in rows]
    if spread is None or None in against_own:
        return unjudged("How the uniform switch compares with each model's own program") + "."
    counts = [sum(d.verdict == v for d in against_own) for v in (1, 0, -1)]
    text = UNIFORM_SPREAD % (
        lo["ms_median"], lo["name"], hi["ms_median"], hi["name"],
        "the same for every model within the noise of %d frames" % spread.frames
        if spread.verdict == 0 else "what it costs depends on the model it runs",
        hi["name"], lo["name"], spread.frames_text(), counts[0], len(rows), counts[1], counts[2],
        level_text(report))
    return text + (MASKED_SIMD if spread.verdict == 0 and counts[2] == 0 else "")


SPIRV_BUILTINS = (
    "SPIR-V counts `acos`, `atan`, `sin`, `tan` and `pow` as one instruction each (GLSL.std.450 "
    "extended instructions), while llvmpipe expands each into a polynomial of a dozen or more "
    "vector operations.")
TIMED_WORDS = {1: "runs slower than", 0: "runs neither faster nor slower, within the noise, than",
               -1: "runs faster than"}
FETCH_COST = (
    ": the fetch runs through llvmpipe's sampler (coordinate scaling, 4 texel reads, filtering), "
    "which costs more than the arithmetic it replaces.")


def timed(report, a, b):
    """(verdict, 'runs slower than `b` (slower in ...)') for row a against row b."""
    d = between(report, a, b)
    if d is None:
        return None, "against `%s`: %s" % (b, unjudged("its speed"))
    return d.verdict, "%s `%s` (%s)" % (TIMED_WORDS[d.verdict], b, d.frames_text())


def counts_and_time(report):
    """Where the SPIR-V count and the frame time disagree, judged on this run."""
    m = by_name(report)
    out = [SPIRV_BUILTINS]
    if m["chapter-full"]["instructions"] is None:
        out.append("This run has no SPIR-V counts (glslangValidator or spirv-tools missing).")
        return " ".join(out)
    ins = {k: m[k]["instructions"] for k in ("chapter-full", "on-full", "on-simple",
                                             "on-simple+lut")}
    verdict, text = timed(report, "chapter-full", "on-full")
    fewer = ins["chapter-full"] < ins["on-full"]
    out.append("`chapter-full` (4 acos, sin, 2 tan, 2 pow) counts %d instructions and `on-full` "
               "(two angles by polynomial, divisions, selects) %d, and `chapter-full` %s%s" % (
                   ins["chapter-full"], ins["on-full"], text,
                   ": fewer instructions, no less time."
                   if fewer and verdict is not None and verdict >= 0 else "."))
    verdict, text = timed(report, "on-simple+lut", "on-simple")
    out.append("A texture fetch (`+lut`) counts as one instruction: `on-simple+lut` counts %d, "
               "`on-simple` %d, and `on-simple+lut` %s%s" % (
                   ins["on-simple+lut"], ins["on-simple"], text,
                   FETCH_COST if verdict == 1 else "."))
    return " ".join(out)


def truth_cell(truth, name):
    """max / RMS against the simulation: 1 bounce for the single-scattering forms, all for the
    rest; "-" where the simulation has not been compared (scripts/energy)."""
    e = truth["models"].get(name.replace("+lut", "")) if truth else None
    if e is None:
        return "-"
    k = e["compared_with"]
    return "%.3g / %.3g (%s)" % (e[k]["max"], e[k]["rms"], "1 bounce" if k == "1bounce" else "all")


def bench_table(report, truth):
    out = ["| model | ms median (min-max) | x lambert | shading ms | shading x lambert | max vs "
           "on-full | RMS vs on-full | max vs own | RMS vs own | frame max vs own | SPIR-V | max / "
           "RMS vs V-cavity simulation |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for m in report["models"]:
        frame = m["frame_vs_own"]
        out.append("| %s | %.2f (%.2f-%.2f) | %.2f | %s | %s | %s | %s | %s | %s | %s | %s | %s |"
                   % (
            m["name"], m["ms_median"], m["ms_min"], m["ms_max"], m["ratio_to_lambert"],
            cell(m["shading_ms"], "%.2f"), cell(m["shading_ratio_to_lambert"], "%.2f"),
            cell(m["err_vs_on_full_max"], "%.3g", "-"), cell(m["err_vs_on_full_rms"], "%.3g", "-"),
            cell(m["err_vs_own_max"], "%.3g", "-"), cell(m["err_vs_own_rms"], "%.3g", "-"),
            cell(frame and frame["max"], "%.3g", "-"), cell(m["instructions"], "%s", "-"),
            truth_cell(truth, m["name"])))
    return "\n".join(out)
