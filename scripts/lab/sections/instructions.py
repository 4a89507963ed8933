"""docs/tradeoff.md's "Instructions a frame (callgrind)": the bench's frames counted by
./scripts/instructions (docs/data/instructions.json), the unlit floor taken apart in instructions
and in time (docs/data/floor-time.json), the fine grid, and whether time follows the count."""
from lab.load import by_name
from lab.sections.common import FLOOR_SHARE_GOAL, NOT_MEASURABLE
from lab.sections.old_forms import replaced_time_doc

COUNTED = (
    "Counted by `./scripts/instructions` (docs/data/instructions.json): the bench's frame, one of "
    "each model after the warm-up, under callgrind with llvmpipe on the calling thread "
    "(LP_NUM_THREADS=0) and no shader cache; only the instructions run inside the timed frame. "
    "Unlike time, the counts repeat on one machine: to the instruction on CTest's "
    "valgrind_instructions frame (96x54), within 0.01% on the bench's (two runs of "
    "`./scripts/instructions` differed by 0.001% at most); another CPU may get other JIT code. "
    "\"JIT\": llvmpipe's compiled shaders (and its per-state fragment pipeline); \"C code\": "
    "libOSMesa (binning, rasterization, clears). Time: the production run's "
    "(docs/data/bench.json).")
FLOOR_STEPS_INTRO = (
    "The floor taken apart (`./scripts/instructions` again: the unlit frame with sphere.frag "
    "replaced, step by step, by a shader that does only that step's work%s):")
FLOOR_SHARES = (
    "Of the floor's %.1f M instructions, %.0f%% are llvmpipe's C code (binning, rasterization, the "
    "clear of the RGBA16F target), the same for every model; %.0f%% run the impostors' fragments "
    "with a constant colour, %.0f%% the coverage and %.0f%% the colour and its compositing over "
    "the background.")
FLOOR_TIMED = (
    "The same steps timed (`scripts/floor_time.py`, run by `./scripts/tradeoff`; "
    "docs/data/floor-time.json%s), with a first step of the points drawn off the screen, no "
    "fragment shaded: each step a bench process of its own, the steps alternating over %d rounds, "
    "each figure the median of the rounds' median frames:")
TILES_FINE = (
    "The tiles shade every pixel of the grid's cells, gaps included, and each pays for finding its "
    "cell and reading its sigma; they set up a triangle a program, not a point a sphere (Scaling, "
    "below).")
POINTS_FINE = (
    "The pixels are the same; the C code grows with the points set up and binned, the JIT code "
    "with the 4x4 blocks shaded whole along the points' edges (Scaling, below).")
TIME_NOT_COUNT = (
    "Time does not follow the instruction count between onlab's forms and the chapter's: %s. %s %s "
    "fewer or as many instructions, but slower ones. Which ones a count of the whole frame cannot "
    "say (callgrind sees llvmpipe's JIT code as one anonymous function a shader).")
TIME_COUNT = (
    "Time follows the instruction count: %s. The trig-free forms are not shorter on llvmpipe, "
    "whose `acos`, `sin` and `tan` are polynomials of multiply-adds about as long as what the "
    "trig-free forms do instead.")


def measured_on(data, separator=", "):
    """', measured on fd4fed2' where the JSON names the commit it measured."""
    return "%smeasured on %s" % (separator, data["commit"][:7]) if data.get("commit") else ""


def count_table(rows, mesh, t):
    out = ["| model | M instructions | JIT | C code | shading M (above unlit) | shading x lambert "
           "| shading ms | ns per shading instruction | mesh M instructions |",
           "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        sh = t.get(r["model"], {}).get("shading_ms")
        per = "%.3f" % (1e6 * sh / r["shading"]) if sh and r["shading"] > 0 else "-"
        sx = r["shading_x_lambert"]
        out.append("| %s | %.2f | %.2f | %.2f | %.2f | %s | %s | %s | %s |" % (
            r["model"], r["total"] / 1e6, r["jit"] / 1e6, r["llvmpipe_c"] / 1e6,
            r["shading"] / 1e6, "-" if sx is None else "%.2f" % sx,
            NOT_MEASURABLE if sh is None else "%.2f" % sh, per,
            "%.1f" % (mesh[r["model"]]["total"] / 1e6) if r["model"] in mesh else "-"))
    return out


def count_words(c, t):
    """The floor's share of the instructions, and onlab's shading against the chapter's."""
    words = []
    if "unlit" in c and "on-full" in c:
        words.append("The unlit floor is %.0f%% of an `on-full` frame's instructions (%.0f%% of "
                     "its time above)." % (100 * c["unlit"]["total"] / c["on-full"]["total"],
                                       100 * t["unlit"]["ms_median"] / t["on-full"]["ms_median"]))
    for a, b, target in (("on-simple", "chapter-simple", 1 / 1.7),
                         ("on-full", "chapter-full", 1 / 1.5), ("on-simple", "lambert", 1.5)):
        if a in c and b in c and c[b]["shading"] > 0:
            ta, tb = t.get(a, {}).get("shading_ms"), t.get(b, {}).get("shading_ms")
            words.append("`%s` shades in %.2fx `%s`'s instructions%s (target %.2g)" % (
                a, c[a]["shading"] / c[b]["shading"], b,
                " and %.2fx its time" % (ta / tb) if ta and tb else "", target))
    if len(words) > 1:
        words = [words[0], "; ".join(words[1:]) + "."]
    return " ".join(words)


def floor_steps_doc(counts):
    steps = counts.get("floor_steps")
    if not steps:
        return []
    out = ["", FLOOR_STEPS_INTRO % measured_on(counts, "; "), "",
           "| step | M instructions | JIT | C code | JIT added |", "|---|---|---|---|---|"]
    before = 0
    for st in steps:
        out.append("| %s | %.2f | %.2f | %.2f | %.2f |" % (
            st["what"], st["total"] / 1e6, st["jit"] / 1e6, st["llvmpipe_c"] / 1e6,
            (st["jit"] - before) / 1e6))
        before = st["jit"]
    last = steps[-1]
    return out + ["", FLOOR_SHARES % (
        last["total"] / 1e6, 100 * last["llvmpipe_c"] / last["total"],
        100 * steps[0]["jit"] / last["total"],
        100 * (steps[1]["jit"] - steps[0]["jit"]) / last["total"],
        100 * (last["jit"] - steps[1]["jit"]) / last["total"])]


def floor_limit_words(ms, on_full_ms):
    """What the floor's steps mean for its target. Every model's frame is the floor plus its
    shading, so the floor's share of on-full's frame is F / (F + S): at most the goal g where
    F <= g / (1 - g) S. The frame shrinks with the floor; holding it fixed would ask less of the
    floor than the target does."""
    shading = on_full_ms - ms["unlit"]
    limit = FLOOR_SHARE_GOAL / (1 - FLOOR_SHARE_GOAL) * shading
    constant_share = ms["constant"] / (ms["constant"] + shading)
    words = ("%.0f%% of the floor's %.2f ms is llvmpipe writing the impostors' pixels with a "
             "constant colour (%.2f ms above the frame without a fragment), and %.0f%% the "
             "coverage and the colour that the floor adds to it. " % (
                 100 * (ms["constant"] - ms["off-screen"]) / ms["unlit"], ms["unlit"],
                 ms["constant"] - ms["off-screen"],
                 100 * (ms["unlit"] - ms["constant"]) / ms["unlit"]))
    words += ("`on-full` shades in %.2f ms above the floor, and every frame is the floor plus its "
              "shading, so a floor of at most %.0f%% of `on-full`'s frame costs at most %g/%g of "
              "that shading: %.2f ms. " % (shading, 100 * FLOOR_SHARE_GOAL, FLOOR_SHARE_GOAL,
                                           1 - FLOOR_SHARE_GOAL, limit))
    if ms["unlit"] <= limit:
        return words + "The floor, at %.2f ms, is within it." % ms["unlit"]
    if ms["constant"] > limit:
        return words + (
            "The constant colour's frame alone takes %.2f ms, the least that any shader writing "
            "these pixels costs: as a floor it would be %.2f of `on-full`'s frame. So on llvmpipe "
            "no shader brings this frame's floor to its target: only a cheaper write of each pixel "
            "would (fewer pixels take as much off the shading as off the floor)." % (
                ms["constant"], constant_share))
    return words + ("The constant colour's frame takes %.2f ms, %.2f of `on-full`'s frame as a "
                    "floor: the coverage and the colour are what stand between." % (
                        ms["constant"], constant_share))


def floor_time_doc(ft):
    """The floor's time taken apart (docs/data/floor-time.json), with what it means for the
    floor's target."""
    if not ft:
        return []
    steps = ft["steps"]
    out = ["", FLOOR_TIMED % (measured_on(ft), ft["rounds"]), "", "| step | ms | added |",
           "|---|---|---|"]
    before = 0.0
    for st in steps + [{"what": "`on-full`'s frame, beside the floor's", "ms": ft["on_full_ms"]}]:
        out.append("| %s | %.2f | %.2f |" % (st["what"], st["ms"], st["ms"] - before))
        before = st["ms"]
    return out + ["", floor_limit_words({st["step"]: st["ms"] for st in steps}, ft["on_full_ms"])]


def fine_grid_doc(fine):
    if not fine:
        return []
    f = {r["model"]: r for r in fine["rows"]}
    coarse = {r["model"]: r for r in fine["coarse_rows"]}  # the same run, 24 spheres
    parts = ["%s %.1f M against %.1f M (JIT code %.2fx, C code %.2fx)" % (
        "the unlit floor" if name == "unlit" else "`on-full`", f[name]["total"] / 1e6,
        coarse[name]["total"] / 1e6, f[name]["jit"] / coarse[name]["jit"],
        f[name]["llvmpipe_c"] / coarse[name]["llvmpipe_c"])
        for name in ("unlit", "on-full") if name in f and name in coarse]
    if not parts:
        return []
    return ["", "The same frame with %d spheres covering the same screen (`bench --grid %dx%d`, "
            "drawn as %s; counted by `./scripts/instructions` too): %s. %s" % (
                fine["grid"][0] * fine["grid"][1], fine["grid"][0], fine["grid"][1],
                fine.get("drawn_as", "points"), "; ".join(parts),
                TILES_FINE if fine.get("drawn_as") == "tiles" else POINTS_FINE)]


def time_against_count(c, t):
    """(the paragraph's lines, whether on-full costs more a shading instruction than
    chapter-full)."""
    def ns_per_instruction(name):
        sh = t.get(name, {}).get("shading_ms")
        ok = name in c and sh and c[name]["shading"] > 0
        return 1e6 * sh / c[name]["shading"] if ok else None

    pairs = [(a, b, ns_per_instruction(a), ns_per_instruction(b))
             for a, b in (("on-simple", "chapter-simple"), ("on-full", "chapter-full"))]
    pairs = [p for p in pairs if p[2] and p[3]]
    slower = [p for p in pairs if p[2] > 1.15 * p[3]]  # onlab's form dearer a shading instruction
    if not pairs:
        return [], False
    figures = "; ".join("`%s` %.3f ns a shading instruction against `%s`'s %.3f" % (a, na, b, nb)
                        for a, b, na, nb in pairs)
    if slower:
        text = TIME_NOT_COUNT % (figures, " and ".join("`%s`" % p[0] for p in slower),
                                 "runs" if len(slower) == 1 else "run")
    else:
        text = TIME_COUNT % figures
    return ["", text], any(p[0] == "on-full" for p in slower)


def instruction_analysis(data):
    """The same frames counted by callgrind (./scripts/instructions): what each costs in executed
    instructions, JIT shader code and llvmpipe's C code apart, against the bench's time."""
    counts = data.instructions
    if not counts:
        return "Instruction counts of llvmpipe's code under callgrind were not taken for this run."
    rows = [r for r in counts["rows"] if r["geometry"] == "impostor" and not r["uniform_switch"]]
    mesh = {r["model"]: r for r in counts["rows"] if r["geometry"] == "mesh"}
    c = {r["model"]: r for r in rows}
    t = by_name(data.bench)
    out = ["### Instructions a frame (callgrind)", "", COUNTED, ""]
    out += count_table(rows, mesh, t) + ["", count_words(c, t)]
    out += floor_steps_doc(counts) + floor_time_doc(data.floor_time)
    out += fine_grid_doc(counts.get("fine_grid"))
    lines, dearer = time_against_count(c, t)
    out += lines
    replaced = replaced_time_doc(data.old_forms, dearer)
    if replaced:
        out += ["", replaced]
    return "\n".join(out)
