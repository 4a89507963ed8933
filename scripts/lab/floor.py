"""The unlit floor taken apart, step by step: what every model's frame pays before its shading.
Each step is a copy of the bench's shader tree (--glsl-dir, default glsl/) with whole files
replaced by the step's shaders of scripts/floor/, which hold only that step's work and none of
glsl/'s text. Shared by scripts/instructions.py (the steps' instructions) and
scripts/floor_time.py (their time). Usage: python3 -m lab.floor OUT writes each step's tree to
OUT/glsl-NAME, to read or to hand to `onlab bench --glsl-dir`."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

SCRIPTS = Path(__file__).resolve().parent.parent
SHADERS = SCRIPTS / "floor"

# (step, what it adds, {file of the tree: its replacement in scripts/floor/}).
OFF_SCREEN = ("off-screen", "the clear, the draw calls and glFinish: the points off the screen, "
              "no fragment", {"sphere.frag": "constant.frag", "impostor.vert": "off_screen.vert"})
STEPS = [
    ("constant", "a constant colour over every fragment of the impostors: rasterization and the "
     "write", {"sphere.frag": "constant.frag"}),
    ("coverage", "and the analytic coverage, written as alpha", {"sphere.frag": "coverage.frag"}),
]
# The floor itself, the last step: the production tree's unlit model.
FLOOR_WHAT = "and the unlit model's colour composited over the background: the floor"


def glsl_dir(bench_args):
    """The bench's --glsl-dir among its options, else glsl/."""
    for k, a in enumerate(bench_args[:-1]):
        if a == "--glsl-dir":
            return bench_args[k + 1]
    return str(SCRIPTS.parent / "glsl")


def step_tree(glsl, tmp, step):
    """A copy of `glsl` in `tmp` with the files of `step` (one of STEPS or OFF_SCREEN) replaced."""
    name, _, files = step
    tree = os.path.join(tmp, "glsl-" + name)
    shutil.copytree(glsl, tree)
    for target, replacement in files.items():
        shutil.copyfile(SHADERS / replacement, os.path.join(tree, target))
    return tree


def commit_of(path):
    """The commit of the git tree that holds `path`, '-dirty' added where its glsl/ or app/ differ
    from it; None outside a git tree."""
    def git(*args):
        return subprocess.run(["git", "-C", str(path), *args], capture_output=True, text=True)
    head = git("rev-parse", "HEAD")
    if head.returncode != 0:
        return None
    dirty = git("status", "--porcelain", "--", ":/glsl", ":/app", ":/scripts/floor").stdout.strip()
    return head.stdout.strip() + ("-dirty" if dirty else "")


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: python3 -m lab.floor OUT", file=sys.stderr)
        return 2
    os.makedirs(argv[0], exist_ok=True)
    for step in [OFF_SCREEN] + STEPS:
        print(step_tree(glsl_dir([]), argv[0], step))
    return 0


if __name__ == "__main__":
    sys.exit(main())
