#!/usr/bin/env python3
"""The unlit floor's time taken apart, step by step, as scripts/instructions.py --floor takes
apart its instructions: the bench frame timed with its points moved off the screen (the clear,
the draw calls and glFinish, no fragment), then with sphere.frag replaced by each of lab.floor's
steps (scripts/floor/), each in a copy of the shader tree; then the unlit frame itself, and
on-full's beside it, through the renderer's RGBA16F target. Each step is a bench process of its
own (its own shader tree), alternating over ROUNDS rounds; a figure is the median over the rounds
of each run's median frame. Not through RGBA32F: there the constant colour's frame time changed
from one bench process to the next by more than the steps differ, so a median of a few runs would
only say which state came up more. Writes OUT/floor-time.json ("commit": the git commit of the
shader tree timed) and OUT/floor-time.md. Usage: floor_time.py ONLAB OUT [--rounds N] [BENCH
OPTIONS...]; scripts/tradeoff runs it for docs/data."""

import json
import os
import statistics
import subprocess
import sys
import tempfile

from lab import floor


def trees(glsl, tmp):
    """(step, what, shader tree) for each step, the production tree last."""
    steps = [floor.OFF_SCREEN] + floor.STEPS
    return ([(name, what, floor.step_tree(glsl, tmp, (name, what, files)))
             for name, what, files in steps] + [("unlit", floor.FLOOR_WHAT, glsl)])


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


def parse(args):
    """(onlab, out, rounds, bench options); exits 2 with a line naming a bad --rounds."""
    rounds = 5
    if args[2:3] == ["--rounds"]:
        value = args[3] if len(args) > 3 else ""
        if not value.isdigit() or int(value) < 1:
            print(f"floor_time.py: --rounds '{value}': expected a whole number from 1",
                  file=sys.stderr)
            sys.exit(2)
        rounds = int(value)
        del args[2:4]
    if len(args) < 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    return args[0], args[1], rounds, args[2:]


def main():
    onlab, out, rounds, bench_args = parse(sys.argv[1:])
    runs = {}  # step -> [{model: ms}] over the rounds
    glsl = floor.glsl_dir(bench_args)
    with tempfile.TemporaryDirectory() as tmp:
        steps = trees(glsl, tmp)
        for k in range(rounds):
            for name, _, tree in steps:
                path = os.path.join(tmp, "%s-%d.json" % (name, k))
                runs.setdefault(name, []).append(bench(onlab, tree, bench_args, path))
        with open(os.path.join(tmp, "unlit-0.json")) as f:
            renderer = json.load(f)["renderer"]
    table = [{"step": name, "what": what, "ms": statistics.median(r["unlit"] for r in runs[name])}
             for name, what, _ in steps]
    on_full = statistics.median(r["on-full"] for r in runs["unlit"])
    os.makedirs(out, exist_ok=True)
    data = {"commit": floor.commit_of(glsl), "renderer": renderer, "rounds": rounds,
            "bench_args": bench_args, "steps": table, "on_full_ms": on_full}
    for name, text in (("floor-time.json", json.dumps(data, indent=1) + "\n"),
                       ("floor-time.md", markdown(table, on_full))):
        with open(os.path.join(out, name + ".tmp"), "w") as f:
            f.write(text)
        os.replace(os.path.join(out, name + ".tmp"), os.path.join(out, name))
    sys.stdout.write(markdown(table, on_full))


if __name__ == "__main__":
    main()
