#!/usr/bin/env python3
"""The unlit floor's time taken apart, step by step, as scripts/instructions.py --floor takes
apart its instructions: the bench frame timed with impostor.vert's points moved off the screen
(the clear, the draw calls and glFinish, no fragment), then with sphere.frag's main() replaced by
each of instructions.py's FLOOR_STEPS, each in a copy of glsl/; then the unlit frame itself, and
on-full's beside it, through the renderer's RGBA16F target. Beside them, the production tree
with a form that it replaced patched back in, each of REPLACED (instructions.py's variants): its
lambert and on-full shading against production's. Each step and variant is a bench process of
its own (its own shader tree), alternating over ROUNDS rounds; a figure is the median over the
rounds of each run's median frame. Not through RGBA32F: there the constant colour's frame
took 1.1 ms in one bench process and 2.3 ms in the next on a 2-CPU EPYC, so a median of a few
runs would only say which of the two came up more. Writes OUT/floor-time.json and
OUT/floor-time.md. Usage: floor_time.py ONLAB OUT [--rounds N] [BENCH OPTIONS...];
scripts/tradeoff runs it for docs/data."""

import json
import os
import statistics
import subprocess
import sys
import tempfile

from instructions import (FLOOR_STEPS, FLOOR_WHAT, floor_step_tree, glsl_dir, replace_once,
                          variant_tree)

# impostor.vert's point position, and the same point off the screen: no fragment is shaded.
ON_SCREEN = "    gl_Position = vec4(px / onlab_viewport_px * 2.0 - 1.0, 0.0, 1.0);\n"
OFF_SCREEN = "    gl_Position = vec4(4.0, 4.0, 0.0, 1.0); // off the screen\n"
# The variants timed beside production: the forms of the impostor's normal and of on_geometry's
# sines that production's replaced; docs/tradeoff.md sets their times beside their instruction
# counts (instructions.py's variants of the same names).
REPLACED = ["normal_one_path", "sines_after_dot"]


def trees(glsl, tmp):
    """(step, what, shader tree) for each step, the production tree last."""
    constant_body = FLOOR_STEPS[0][2]
    out = []
    for name, what, body, off_screen in (
            [("off-screen", "the clear, the draw calls and glFinish: the points off the screen, "
              "no fragment", constant_body, True)] +
            [(name, what, body, False) for name, what, body in FLOOR_STEPS]):
        tree = floor_step_tree(glsl, tmp, name, body)
        if off_screen:
            replace_once(os.path.join(tree, "impostor.vert"), ON_SCREEN, OFF_SCREEN)
        out.append((name, what, tree))
    out.append(("unlit", FLOOR_WHAT, glsl))
    return out


def bench(onlab, tree, bench_args, path):
    """{model: median ms} of one bench run."""
    run = subprocess.run([onlab, "bench", "--timing-only", "--frames", "30", "--models", "on-full",
                          "--dispatch", "per-model", "--geometry", "impostor"] + bench_args +
                         ["--glsl-dir", tree, "--json", path],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if run.returncode != 0:  # the bench's progress lines otherwise stay unprinted
        sys.exit(f"floor_time.py: the bench failed with {tree}:\n{run.stderr}")
    with open(path) as f:
        run = json.load(f)
    if run["primitive"] != "points":  # the steps replace the points' shader
        sys.exit(f"floor_time.py: the frame was drawn as {run['primitive']}, not as points: "
                 "take a --size or --grid whose cells are wider than 40 px")
    return {m["name"]: m["ms_median"] for m in run["models"]}


def markdown(steps, on_full):
    lines = ["| step | ms | added |", "|---|---|---|"]
    before = 0.0
    for st in steps + [{"what": "`on-full`'s frame, beside the floor's", "ms": on_full}]:
        lines.append("| %s | %.2f | %.2f |" % (st["what"], st["ms"], st["ms"] - before))
        before = st["ms"]
    return "\n".join(lines) + "\n"


def main():
    args = sys.argv[1:]
    rounds = 5
    if args[2:3] == ["--rounds"]:
        rounds = int(args[3])
        del args[2:4]
    if len(args) < 2:
        sys.exit(__doc__)
    onlab, out, *bench_args = args
    runs = {}  # step -> [{model: ms}] over the rounds
    with tempfile.TemporaryDirectory() as tmp:
        glsl = glsl_dir(bench_args)
        steps = trees(glsl, tmp)
        timed = [(name, tree) for name, _, tree in steps] + [
            (name, variant_tree(glsl, tmp, name)) for name in REPLACED]  # in each round
        for k in range(rounds):
            for name, tree in timed:
                path = os.path.join(tmp, "%s-%d.json" % (name, k))
                runs.setdefault(name, []).append(bench(onlab, tree, bench_args, path))
        with open(os.path.join(tmp, "unlit-0.json")) as f:
            renderer = json.load(f)["renderer"]
    table = [{"step": name, "what": what, "ms": statistics.median(r["unlit"] for r in runs[name])}
             for name, what, _ in steps]
    on_full = statistics.median(r["on-full"] for r in runs["unlit"])

    def shading(name, model):  # the median over the rounds of each run's model above its floor
        return statistics.median(r[model] - r["unlit"] for r in runs[name])

    replaced = {tree: {model: shading(name, model) for model in ("lambert", "on-full")}
                for tree, name in [("production", "unlit")] + [(n, n) for n in REPLACED]}
    os.makedirs(out, exist_ok=True)
    data = {"renderer": renderer, "rounds": rounds, "bench_args": bench_args, "steps": table,
            "on_full_ms": on_full, "replaced_shading_ms": replaced}
    for name, text in (("floor-time.json", json.dumps(data, indent=1) + "\n"),
                       ("floor-time.md", markdown(table, on_full))):
        with open(os.path.join(out, name + ".tmp"), "w") as f:
            f.write(text)
        os.replace(os.path.join(out, name + ".tmp"), os.path.join(out, name))
    sys.stdout.write(markdown(table, on_full))


if __name__ == "__main__":
    main()
