#!/usr/bin/env python3
"""scripts/floor_time.py on a 96x54 frame of two spheres (cells wide enough for points), one
round: every step's shader tree (scripts/floor/'s shaders over a copy of glsl/) must build and
draw, and the JSON must hold the four steps in order, each with a frame time, on-full's frame
beside the floor's, and the commit of the tree it timed. Usage: floor_time.py SCRIPT ONLAB."""
import json
import subprocess
import sys
import tempfile

script, onlab = sys.argv[1:]
with tempfile.TemporaryDirectory() as out:
    subprocess.run([sys.executable, script, onlab, out, "--rounds", "1", "--size", "96x54",
                    "--grid", "1x2"],
                   check=True, stdout=subprocess.DEVNULL)
    with open(f"{out}/floor-time.json") as f:
        data = json.load(f)
    with open(f"{out}/floor-time.md") as f:
        table = f.read().splitlines()
failures = []
names = [st["step"] for st in data["steps"]]
if names != ["off-screen", "constant", "coverage", "unlit"]:
    failures.append(f"steps {names}")
if not all(st["ms"] > 0 for st in data["steps"]) or not data["on_full_ms"] > 0:
    failures.append(f"a frame time not above 0: {data}")
if "commit" not in data:
    failures.append(f"no commit: {sorted(data)}")
if len(table) != 2 + len(names) + 1:
    failures.append(f"floor-time.md: {len(table)} lines:\n" + "\n".join(table))
if failures:
    sys.exit("\n".join(failures))
print("floor_time: " + ", ".join("%s %.3f ms" % (st["step"], st["ms"]) for st in data["steps"]))
