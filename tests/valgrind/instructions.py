#!/usr/bin/env python3
"""scripts/instructions.py on a 96x54 frame of lambert (and the unlit floor), twice: every count
must be the same in both runs (what makes them worth quoting where times are noisy), each frame's
must be split over the JIT code and llvmpipe's C code, and lambert's must exceed the floor's by
the JIT code, nearly alone (the geometry and the framebuffer are the same). Usage:
instructions.py SCRIPT ONLAB."""
import json
import subprocess
import sys
import tempfile

script, onlab = sys.argv[1:]
runs = []
for _ in range(2):
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([sys.executable, script, onlab, out, "--size", "96x54", "--models",
                        "lambert", "--geometry", "impostor"], check=True, stdout=subprocess.DEVNULL)
        with open(f"{out}/instructions.json") as f:
            runs.append({r["model"]: r for r in json.load(f)["rows"]})
failures = []
if runs[0] != runs[1]:
    failures.append(f"two runs differ:\n{runs[0]}\n{runs[1]}")
rows = runs[0]
if sorted(rows) != ["lambert", "unlit"]:
    failures.append(f"rows {sorted(rows)}, not lambert and unlit")
else:
    for name, r in rows.items():
        if not (r["jit"] > 0 and r["llvmpipe_c"] > 0 and r["total"] >= r["jit"] + r["llvmpipe_c"]):
            failures.append(f"{name}: {r}: no JIT or C instructions, or more than the total")
    lam, floor = rows["lambert"], rows["unlit"]
    if not lam["shading"] > 0 or lam["shading"] != lam["total"] - floor["total"]:
        failures.append(f"lambert's shading {lam['shading']}: not above the floor, "
                        "or not the difference")
    # The same impostors and target: the C code's counts within 2% of each other. Not equal:
    # llvmpipe sets up each point's flat inputs in C, and lambert reads one more than the floor
    # (the light). With the frame's values flat, lambert's C code ran 206 791 instructions here
    # and the floor's 204 572 (1.1%); with them uniforms, 202 324 and 202 172.
    if abs(lam["llvmpipe_c"] - floor["llvmpipe_c"]) > 0.02 * floor["llvmpipe_c"]:
        failures.append(f"llvmpipe's C code: {lam['llvmpipe_c']} for lambert, "
                        f"{floor['llvmpipe_c']} unlit")
if failures:
    sys.exit("\n".join(failures))
print(f"instructions: unlit {floor['total']}, lambert {lam['total']} "
      f"(shading {lam['shading']}), the same twice")
