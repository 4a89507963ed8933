#!/usr/bin/env python3
"""Instructions per benchmark frame, counted by callgrind: deterministic where time is not.

Runs `onlab bench --timing-only --frames 1` under callgrind with llvmpipe on the calling thread
(LP_NUM_THREADS=0), collecting inside the timed frames only, one dump per frame named after its
model (app/studies/timing.cpp). Each frame's instructions are split into llvmpipe's JIT code (the
shaders: callgrind's object "???"), llvmpipe's C code (libOSMesa: binning, rasterization, clears)
and the rest, with each model's shading above the unlit floor's. Writes OUT/instructions.json and
OUT/instructions.md. Usage: instructions.py [--floor] ONLAB OUT [BENCH OPTIONS...];
scripts/instructions runs it for docs/data with every model and both geometries, and --floor.

With --floor, the unlit floor is taken apart as well ("floor_steps" in the JSON): the same frame
with sphere.frag replaced, in a copy of the bench's --glsl-dir (default glsl/), by each of
lab.floor's steps (scripts/floor/): first a constant colour written over every fragment of the
impostors, then that with the coverage computed and written as alpha; the full unlit frame,
counted the same way, is the third step. And the frames of lambert and on-full are counted again
with 6144 spheres covering the same screen (bench --grid 64x96; "fine_grid" in the JSON), where
the frame time grows (docs/tradeoff.md, Scaling). "commit": the git commit of the shader tree
counted. The forms that the shaders replaced are counted by ./scripts/old-forms, in a worktree
of a commit that had them.

Where the CPU has no RDTSCP, ONLAB_VALGRIND_SHIM names tests/valgrind/hwy_timer_shim.cpp's library
(tests/valgrind/run says why).
"""

import json
import os
import re
import subprocess
import sys
import tempfile

from lab import floor


def object_costs(path):
    """(trigger name, {object: exclusive Ir}) of one callgrind dump, written with
    --compress-strings=no (every ob= line names its object in full)."""
    costs = {}
    trigger = ""
    current = "?"
    skip_next = False  # the cost line after calls= is the call's inclusive cost
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f:
            if line.startswith("desc: Trigger:"):
                trigger = line.split("Trigger:", 1)[1].strip()
                continue
            if line.startswith("ob="):
                current = line[3:].strip()
                continue
            if line.startswith("calls="):
                skip_next = True
                continue
            if line and (line[0].isdigit() or line[0] in "+-*"):
                fields = line.split()
                if skip_next:
                    skip_next = False
                    continue
                if len(fields) >= 2 and fields[-1].isdigit():
                    costs[current] = costs.get(current, 0) + int(fields[-1])
    return trigger, costs


def count(onlab, bench_args, tmp):
    """Runs the bench under callgrind into tmp: (the bench's JSON, the dump paths)."""
    bench_json = os.path.join(tmp, "bench.json")
    cmd = ["valgrind", "--tool=callgrind", "--compress-strings=no", "--collect-atstart=no",
           "--toggle-collect=*timed_frame*", "--callgrind-out-file=" + os.path.join(tmp, "frame"),
           onlab, "bench", "--timing-only", "--frames", "1", "--dispatch", "per-model",
           "--json", bench_json, *bench_args]
    # No shader cache: its writer thread would run, and be counted, inside a frame of the first run
    # and not of the next.
    env = dict(os.environ, LP_NUM_THREADS="0", MESA_SHADER_CACHE_DISABLE="true")
    with open("/proc/cpuinfo") as f:
        if not re.search(r"\brdtscp\b", f.read()):
            env["LD_PRELOAD"] = os.environ.get("ONLAB_VALGRIND_SHIM", "")
    p = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        sys.exit(p.stderr[-4000:] +
                 f"\ninstructions.py: the bench under callgrind exited {p.returncode}")
    dumps = [os.path.join(tmp, f) for f in os.listdir(tmp) if f.startswith("frame.")]
    with open(bench_json) as f:
        return json.load(f), dumps


def frames(bench, dumps):
    """One row a timed frame: its instructions by object, matched to the bench's row."""
    rows = []
    # frame.1, frame.2, ...: callgrind numbers its dumps in the order they were taken.
    dumps = sorted(dumps, key=lambda p: int(p.rsplit(".", 1)[1]))
    for path in dumps:
        trigger, costs = object_costs(path)
        prefix = "Client Request: "
        if not trigger.startswith(prefix):
            continue  # the end-of-program dump: nothing collected outside the frames
        jit = costs.get("???", 0)
        # llvmpipe's C code: in libOSMesa under OSMesa, in the DRI driver under EGL.
        llvmpipe = sum(v for k, v in costs.items() if "OSMesa" in k or "_dri.so" in k)
        rows.append({"model": trigger[len(prefix):], "total": sum(costs.values()),
                     "jit": jit, "llvmpipe_c": llvmpipe,
                     "other": sum(costs.values()) - jit - llvmpipe})
    # Dumps come in the bench's timing order; the bench JSON's rows are in that order too.
    timed = bench["models"]
    if len(timed) != len(rows):
        sys.exit(f"instructions.py: {len(rows)} frame dumps for {len(timed)} bench rows")
    for row, b in zip(rows, timed):
        if b["name"] != row["model"]:
            sys.exit(f"instructions.py: dump of {row['model']} where the bench timed {b['name']}")
        row["geometry"] = b["geometry"]
        row["uniform_switch"] = b["dispatch"] != "per-model program"
    return rows


def shading(rows):
    """Each row's instructions above its block's unlit floor, and the ratios to lambert."""
    blocks = {}
    for row in rows:
        blocks.setdefault((row["geometry"], row["uniform_switch"]), []).append(row)
    for block in blocks.values():
        floor = next(r for r in block if r["model"] == "unlit")
        lambert = next(r for r in block if r["model"] == "lambert")
        for r in block:
            r["shading"] = r["total"] - floor["total"]
        for r in block:
            r["shading_x_lambert"] = (r["shading"] / lambert["shading"]
                                      if lambert["shading"] else None)
            r["frame_x_lambert"] = r["total"] / lambert["total"]
    return blocks


def markdown(blocks):
    lines = []
    for (geometry, switch), block in blocks.items():
        lines += [f"### {geometry}{', uniform switch' if switch else ''}", "",
                  "| model | M instructions a frame | JIT shader code | llvmpipe C code | other | "
                  "x lambert | shading M (above unlit) | shading x lambert | floor share |",
                  "|---|---|---|---|---|---|---|---|---|"]
        floor = next(r for r in block if r["model"] == "unlit")
        for r in block:
            sx = r["shading_x_lambert"]
            lines.append(
                f"| {r['model']} | {r['total'] / 1e6:.2f} | {r['jit'] / 1e6:.2f} | "
                f"{r['llvmpipe_c'] / 1e6:.2f} | {r['other'] / 1e6:.2f} | "
                f"{r['frame_x_lambert']:.2f} | "
                f"{r['shading'] / 1e6:.2f} | {'-' if sx is None else f'{sx:.2f}'} | "
                f"{floor['total'] / r['total']:.2f} |")
        lines.append("")
    return "\n".join(lines)


def impostor_frames(onlab, bench_args, extra, tmp, name):
    """The frames of unlit, lambert and on-full through the impostors alone, with the caller's
    bench options and then `extra` (the bench takes an option's last value)."""
    run = os.path.join(tmp, "run-" + name)
    os.mkdir(run)
    bench, dumps = count(onlab, bench_args + ["--models", "on-full", "--geometry", "impostor",
                                              "--dispatch", "per-model"] + extra, run)
    return bench, {r["model"]: r for r in frames(bench, dumps)}


def floor_steps(onlab, bench_args, tmp):
    """The unlit frame's instructions at each of lab.floor's STEPS, the shaders otherwise those of
    the bench's --glsl-dir; then the frame itself, counted the same way. And the same frames
    with 6144 spheres, against the 24 of that last run."""
    glsl = floor.glsl_dir(bench_args)
    steps = []
    for step in floor.STEPS:
        name, what, _ = step
        tree = floor.step_tree(glsl, tmp, step)
        unlit = impostor_frames(onlab, bench_args, ["--glsl-dir", tree], tmp, name)[1]["unlit"]
        steps.append({"step": name, "what": what, "total": unlit["total"], "jit": unlit["jit"],
                      "llvmpipe_c": unlit["llvmpipe_c"]})
    coarse = impostor_frames(onlab, bench_args, [], tmp, "floor")[1]
    steps.append({"step": "unlit", "what": floor.FLOOR_WHAT, "total": coarse["unlit"]["total"],
                  "jit": coarse["unlit"]["jit"], "llvmpipe_c": coarse["unlit"]["llvmpipe_c"]})
    fine_bench, fine = impostor_frames(onlab, bench_args, ["--grid", "64x96"], tmp, "fine-grid")
    return steps, {"grid": fine_bench["grid"], "rows": list(fine.values()),
                   "coarse_rows": list(coarse.values()), "drawn_as": fine_bench["primitive"]}


def main():
    args = sys.argv[1:]
    floor_study = args[:1] == ["--floor"]
    args = args[1:] if floor_study else args
    if len(args) < 2:
        sys.exit(__doc__)
    onlab, out, *bench_args = args
    with tempfile.TemporaryDirectory() as tmp:
        bench, dumps = count(onlab, bench_args, tmp)
        rows = frames(bench, dumps)
        steps, fine = floor_steps(onlab, bench_args, tmp) if floor_study else (None, None)
    blocks = shading(rows)
    os.makedirs(out, exist_ok=True)
    data = {"commit": floor.commit_of(floor.glsl_dir(bench_args)), "renderer": bench["renderer"],
            "size": bench["size"], "rows": rows, "floor_steps": steps, "fine_grid": fine}
    for name, text in (("instructions.json", json.dumps(data, indent=1) + "\n"),
                       ("instructions.md", markdown(blocks))):
        with open(os.path.join(out, name + ".tmp"), "w") as f:
            f.write(text)
        os.replace(os.path.join(out, name + ".tmp"), os.path.join(out, name))
    sys.stdout.write(markdown(blocks))


if __name__ == "__main__":
    main()
