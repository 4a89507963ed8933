"""docs/tradeoff.md's Scaling section's prose: frame time against resolution and sphere count
(docs/data/scaling.json), points against tiles, and the benchmark frame as the bench and the
scaling study each timed it."""
from lab.load import by_name
from lab.stats import unjudged, verdict

SAME_FRAME = (
    "The benchmark frame (1280x720, 24 spheres, %dx MSAA) is timed three times in these pages: "
    "`lambert` takes %.2f ms in the production table (%.2f to %.2f over its %d frames), %.2f ms at "
    "1280x720 against resolution and %.2f ms at 24 spheres against count. The studies draw it "
    "alike (the bench's scene, timing loop and warm-up), so ")
RUNS_APART = (
    "a difference beyond the bench's frame-to-frame spread is not the frame's: the bench and the "
    "scaling study are separate runs, minutes apart, and on a shared machine a frame time is the "
    "machine's state as well as the frame's (llvmpipe splits each frame over one thread a CPU: a "
    "neighbour that takes a CPU can double it). Compare within one table, where the models are "
    "interleaved: `on-full` over `lambert` is %.2f ms in the bench and %.2f ms in the scaling run")
AS_POINTS = (
    "As points, `on-full`'s frame grows from %.2f ms at %d spheres to %.2f ms at %d, about %.2f us "
    "a sphere: llvmpipe sets up and bins a point a sphere, and shades every 4x4 block a point "
    "touches whole (under a mask), so that a sphere a few pixels across pays for a block several "
    "times its size.")
AS_TILES = (
    "As tiles (one triangle per rectangle of a program's cells, cut by the scissor) it stays "
    "between %.2f and %.2f ms: every block inside a rectangle is shaded whole, and each pixel pays "
    "instead for finding its cell and reading its column's sigma; the gaps between the spheres are "
    "shaded too, so that tiles cost more where the spheres are few and large (%.2f against %.2f ms "
    "at %d spheres).")
CROSSOVER = (
    "Tiles are the cheaper from cells of %.1f px down, points from %.1f px up: the renderer draws "
    "tiles where the grid's cells are at most %g px (RenderOptions::tile_cell_px).")
AFFINE = (
    "Against resolution the cost is %s: a per-frame cost of about %.1f ms (%.0f%% of the smallest "
    "frame; clearing the float framebuffer, the draws, llvmpipe's thread hand-off).")
EDGE_BLOCKS = (
    ": a sphere's point is set up and binned once whatever its size, and the 4x4 blocks only "
    "partly inside it, shaded whole along its edge, grow with its radius while its pixels grow "
    "with the square.")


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
    text = SAME_FRAME % (bench["samples"], lam["ms_median"], lam["ms_min"], lam["ms_max"],
                         bench["frames"], at_size["lambert"], at_24["lambert"])
    if all(lam["ms_min"] <= r["lambert"] <= lam["ms_max"] for r in (at_size, at_24)):
        return text + "the three agree within the bench's frame-to-frame spread."
    shading = (full["ms_median"] - lam["ms_median"], at_size["on-full"] - at_size["lambert"])
    text += RUNS_APART % shading
    drift = abs(lam["ms_median"] - at_size["lambert"])
    if abs(shading[0] - shading[1]) < drift / 2:
        text += (", closer than the frame times (%.2f ms apart): what moved between the runs is "
                 "mostly the fixed cost around the shading" % drift)
    return text + "."


def scaling_commentary(report):
    return " ".join(resolution_words(report["resolution"])) + "\n\n" + " ".join(
        count_words(report))


def resolution_words(res):
    """Against resolution: the fixed cost, the marginal cost of a pixel, the models' share."""
    marginal = [(b["lambert"] - a["lambert"]) / (b["pixels"] - a["pixels"]) * 1e6
                for a, b in zip(res, res[1:])]
    fixed = res[0]["lambert"] - res[0]["pixels"] * marginal[0] / 1e6
    share = fixed / res[0]["lambert"]
    text = []
    # A per-frame cost of a tenth of the smallest frame or more is what "affine" is taken to mean.
    text.append(AFFINE % ("affine rather than linear" if share >= 0.1 else "close to linear",
                          fixed, 100 * share))
    trend = ("falls" if marginal[-1] < 0.9 * marginal[0] else
             "rises" if marginal[-1] > 1.1 * marginal[0] else "stays about the same")
    text.append("The marginal cost of a `lambert` pixel %s from %.0f ns between the two smallest "
                "sizes to %.0f ns between the two largest%s" % (
                    trend, marginal[0], marginal[-1], EDGE_BLOCKS if trend == "falls" else "."))
    at_1280 = [r for r in res if r["width"] == 1280][0]
    big = res[-1]
    ratio = lambda r: r["on-full"] / r["lambert"]  # noqa: E731
    # The share is "near-constant" if the two ratios differ less than one ratio varies over the
    # frames of one size (its interquartile range).
    spread = [r["on_full_x_lambert_iqr"] for r in (at_1280, big) if "on_full_x_lambert_iqr" in r]
    figures = "at %dx%d, `on-full` is %.2fx `lambert`, against %.2fx at 1280x720" % (
        big["width"], big["height"], ratio(big), ratio(at_1280))
    if len(spread) < 2:
        text.append("The shading models add a share on top (%s); %s." % (
            figures, unjudged("whether it is constant")))
    elif abs(ratio(big) - ratio(at_1280)) <= max(spread):
        text.append("The shading models add a near-constant share on top (%s: a difference within "
                    "the spread of that ratio over one size's frames, %.2f)." % (figures,
                                                                                max(spread)))
    else:
        text.append("The shading models' share changes with size (%s: a difference beyond the "
                    "spread of that ratio over one size's frames, %.2f)." % (figures, max(spread)))
    return text


def count_words(report):
    """Against sphere count: what a sphere costs (as points and tiles, where both were timed) and
    whether the models still differ at the most spheres."""
    counts = report["sphere_count"]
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
    d = verdict(last.get("sign_tests", {}).get("on-full", {}).get("lambert"))
    para.append("At %d spheres (%.1f, %.1f and %.1f ms for lambert, on-simple and on-full) %s." % (
        last["spheres"], last["lambert"], last["on-simple"], last["on-full"],
        unjudged("whether the models still differ") if d is None else
        "the models cannot be told apart within the noise of %d frames (`on-full` against "
        "`lambert`: %s)" % (d.frames, d.frames_text())
        if d.verdict == 0 else
        "`on-full` still differs from `lambert`, by %.0f%% (%s)" % (
            100 * (last["on-full"] / last["lambert"] - 1), d.frames_text())))
    return para


def count_primitives(rows, tile_cell_px):
    """The sphere-count rows' on-full frames as points and as tiles: what each costs, and where
    the one becomes the cheaper."""
    points = [r["on-full as points"] for r in rows]
    tiles = [r["on-full as tiles"] for r in rows]
    first, last = rows[0], rows[-1]
    per_point = (points[-1] - points[0]) / (last["spheres"] - first["spheres"])  # ms a sphere
    out = [AS_POINTS % (points[0], first["spheres"], points[-1], last["spheres"],
                        1e3 * per_point),
           AS_TILES % (min(tiles), max(tiles), tiles[0], points[0], first["spheres"])]
    cheaper = [r for r in rows if r["on-full as tiles"] < r["on-full as points"]]
    dearer = [r for r in rows if r["on-full as tiles"] >= r["on-full as points"]]
    if cheaper and dearer and tile_cell_px:
        out.append(CROSSOVER % (max(r["cell_px"] for r in cheaper),
                                min(r["cell_px"] for r in dearer), tile_cell_px))
    return out


