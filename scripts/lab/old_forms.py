"""The forms that the production shaders replaced, measured where they still apply: in a git
worktree of a commit whose scripts patched them back into that commit's glsl/ (fd4fed2's
scripts/instructions.py VARIANTS and scripts/floor_time.py REPLACED). The worktree's own onlab is
built there and its own scripts run it, so nothing in this tree depends on the old shaders' text;
the figures are recorded with that commit (docs/data/old-forms.json), and docs/tradeoff.md names
it. Usage: python3 -m lab.old_forms OUT [--commit C] [--rounds N] [BENCH OPTIONS...];
./scripts/old-forms runs it for docs/data (the instructions under callgrind, and the timed rounds:
about ten minutes); BENCH OPTIONS such as --size 96x54 --grid 1x2 make a small run."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent.parent
# The commit whose glsl/ and scripts measured the committed figures.
DEFAULT_COMMIT = "fd4fed26660f7ff632bc58e598d4f69e6ebb95fe"


def run(cmd, **kw):
    """Runs `cmd`; exits with its last output where it fails."""
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)
    if p.returncode != 0:
        sys.exit(p.stdout[-4000:] + "\nold_forms: %s exited %d" % (cmd[0], p.returncode))
    return p.stdout


def parse(argv):
    """(out, commit, rounds, bench options); exits 2 with a line naming a bad value."""
    if not argv:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    out, rest, commit, rounds = argv[0], list(argv[1:]), DEFAULT_COMMIT, 5
    while rest[:1] in (["--commit"], ["--rounds"]):
        flag, value = rest[0], rest[1] if len(rest) > 1 else ""
        if flag == "--rounds" and (not value.isdigit() or int(value) < 1):
            print("old_forms: --rounds '%s': expected a whole number from 1" % value,
                  file=sys.stderr)
            sys.exit(2)
        if flag == "--commit":
            commit = value
        else:
            rounds = int(value)
        del rest[:2]
    found = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--verify", "-q",
                            commit + "^{commit}"], capture_output=True, text=True)
    if found.returncode != 0:
        print("old_forms: --commit '%s': no such commit in %s" % (commit, ROOT), file=sys.stderr)
        sys.exit(2)
    return out, found.stdout.strip(), rounds, rest


def build(tree):
    """Builds the worktree's onlab (and the valgrind timer shim) in tree/build."""
    launcher = (["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache", "-DCMAKE_C_COMPILER_LAUNCHER=ccache"]
                if shutil.which("ccache") else [])
    run(["cmake", "-S", tree, "-B", os.path.join(tree, "build"), "-DCMAKE_BUILD_TYPE=Release",
         *launcher])
    targets = ["onlab", "onlab_hwy_timer_shim"] if shutil.which("valgrind") else ["onlab"]
    run(["cmake", "--build", os.path.join(tree, "build"), "-j", str(os.cpu_count() or 1),
         "--target", *targets])


def measure(tree, tmp, rounds, bench_args):
    """The old commit's own scripts on its own onlab: (its instructions.json, its
    floor-time.json)."""
    onlab = os.path.join(tree, "build", "onlab")
    env = dict(os.environ, ONLAB_VALGRIND_SHIM=os.path.join(
        tree, "build", "tests", "libonlab_hwy_timer_shim.so"))
    counted, timed = os.path.join(tmp, "instructions"), os.path.join(tmp, "floor-time")
    run([sys.executable, os.path.join(tree, "scripts", "instructions.py"), "--floor", onlab,
         counted, "--geometry", "impostor", *bench_args], env=env, cwd=tree)
    run([sys.executable, os.path.join(tree, "scripts", "floor_time.py"), onlab, timed,
         "--rounds", str(rounds), *bench_args], cwd=tree)
    with open(os.path.join(counted, "instructions.json")) as f, \
            open(os.path.join(timed, "floor-time.json")) as g:
        return json.load(f), json.load(g)


def old_forms(commit, counts, timed):
    """docs/data/old-forms.json: the commit, the variants' counts beside that commit's production
    frames, and the replaced forms' shading times beside production's from the same rounds."""
    if not counts.get("variants") or not timed.get("replaced_shading_ms"):
        sys.exit("old_forms: commit %s's scripts measured no old forms (no \"variants\" or "
                 "\"replaced_shading_ms\")" % commit)
    rows = [r for r in counts["rows"] if r["geometry"] == "impostor" and not r["uniform_switch"]]
    return {"commit": commit,
            "instructions": {"renderer": counts["renderer"], "size": counts["size"],
                             "rows": rows, "variants": counts["variants"]},
            "floor_time": {"renderer": timed["renderer"], "rounds": timed["rounds"],
                           "bench_args": timed["bench_args"],
                           "replaced_shading_ms": timed["replaced_shading_ms"]}}


def main(argv=None):
    out, commit, rounds, bench_args = parse(sys.argv[1:] if argv is None else argv)
    with tempfile.TemporaryDirectory(prefix="onlab-old-forms.") as tmp:
        tree = os.path.join(tmp, "tree")
        run(["git", "-C", str(ROOT), "worktree", "add", "--detach", tree, commit])
        try:
            build(tree)
            counts, timed = measure(tree, tmp, rounds, bench_args)
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", tree],
                           capture_output=True)
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "old-forms.json")
    with open(path + ".tmp", "w") as f:
        f.write(json.dumps(old_forms(commit, counts, timed), indent=1) + "\n")
    os.replace(path + ".tmp", path)
    print("old_forms: wrote %s (commit %s)" % (path, commit[:7]), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
