#!/usr/bin/env python3
"""scripts/instructions.py's VARIANTS, the forms the shaders replaced, patched into copies of
glsl/: every patch must still find its text exactly once (the script exits otherwise), and each
patched tree must still compile and draw its models, one frame of a 96x54 bench. Without this, a
shader change that a patch no longer matches fails only in ./scripts/tradeoff, ten minutes in.
Usage: variants.py SCRIPTS_DIR ONLAB GLSL_DIR."""
import subprocess
import sys
import tempfile

scripts, onlab, glsl = sys.argv[1:]
sys.path.insert(0, scripts)
import instructions  # noqa: E402  (the scripts' directory, above)

with tempfile.TemporaryDirectory() as tmp:
    for name, _, patches in instructions.VARIANTS:
        tree = instructions.variant_tree(glsl, tmp, name)
        run = subprocess.run([onlab, "bench", "--timing-only", "--frames", "1", "--size", "96x54",
                              "--grid", "1x2", "--dispatch", "per-model", "--models",
                              instructions.VARIANT_MODELS, "--glsl-dir", tree],
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if run.returncode != 0:
            sys.exit(f"variants: {name}: the patched tree did not draw:\n{run.stderr}")
        print(f"variants: {name}: {len(patches)} patch(es) applied, its tree draws")
