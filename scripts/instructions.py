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
with sphere.frag's main() replaced, in a copy of the bench's --glsl-dir (default glsl/), first by
a constant colour written over every fragment of the impostors, then by that with the coverage
computed and written as alpha; the full unlit frame, counted the same way, is the third step.
And the frames of lambert and on-full are counted again with 6144 spheres covering the same
screen (bench --grid 64x96; "fine_grid" in the JSON), where the frame time grows
(docs/tradeoff.md, Scaling). And some models' frames are counted with the forms that the shaders
replaced patched back in ("variants": VARIANTS below).

Where the CPU has no RDTSCP, ONLAB_VALGRIND_SHIM names tests/valgrind/hwy_timer_shim.cpp's library
(tests/valgrind/run says why).
"""

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile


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


# sphere.frag's main() for each step of the floor: what every model's frame pays before shading.
FLOOR_STEPS = [
    ("constant", "a constant colour over every fragment of the impostors: rasterization and the "
     "write",
     """{
    onlab_o_color = vec4(0.5, 0.5, 0.5, 1.0);
    onlab_o_inputs = vec4(0.0);
}
"""),
    ("coverage", "and the analytic coverage, written as alpha",
     """{
    vec2 d = gl_FragCoord.xy - onlab_v_center_radius_px.xy;
    float coverage = onlab_coverage_at(length(d), onlab_v_center_radius_px.z);
    onlab_o_color = vec4(0.5, 0.5, 0.5, coverage);
    onlab_o_inputs = vec4(0.0);
}
"""),
]


# sphere.frag's impostor main() reading the frame's values as impostor.vert's flat outputs, and
# reading them as uniforms of its own.
FRAME_FLAT = """void main()
{
#ifdef ONLAB_IMPOSTOR
    vec3 light = onlab_v_light_dir;
    float irradiance = onlab_v_frame.x;
    float background = onlab_v_frame.y;
    bool over_background = onlab_v_frame.z != 0.0;
"""
FRAME_UNIFORMS = """#ifdef ONLAB_IMPOSTOR
uniform vec3 onlab_light_dir;
uniform float onlab_irradiance;
uniform float onlab_background;
uniform bool onlab_over_background;
#endif
void main()
{
#ifdef ONLAB_IMPOSTOR
    vec3 light = onlab_light_dir;
    float irradiance = onlab_irradiance;
    float background = onlab_background;
    bool over_background = onlab_over_background;
"""
# The impostor's normal as it was, on one path: each slow step after the last.
NORMAL = "vec3 onlab_impostor_normal(vec2 d, float dist, float r, float coverage)"
NORMAL_ONE_PATH = """{
    vec2 xy = d * (coverage < 1.0 ? (r - 0.5 * coverage) / (dist * r) : 1.0 / r);
    return vec3(xy, sqrt(max(0.0, 1.0 - dot(xy, xy))));
}
"""


class Body(str):
    """A patch's text that names a function by its signature: the patch replaces its body, from
    the brace under the signature to the first brace at a line's start."""


# The shader forms that production replaced, each patched back into a copy of glsl/ (name, what,
# and the patches: file, text or Body, its replacement): counted, each shows what production's
# form saves over the one it replaced.
ON = os.path.join("brdf", "oren_nayar.glsl")
VARIANTS = [
    ("lut_uniform", "the LUT switch a uniform in each model's program (both sides compiled)",
     [("sphere.frag", "#ifdef ONLAB_USE_LUT", "#if 0 // ONLAB_USE_LUT ignored")]),
    ("gl_atan", "on_angle as the GL's atan(y, x)",
     [(ON, "float on_angle(float sin_t, float cos_t)\n{\n",
       "float on_angle(float sin_t, float cos_t)\n{\n    return atan(sin_t, cos_t);\n")]),
    ("view_uniform", "the view a uniform",
     [("sphere.frag", "const vec3 onlab_view_dir = vec3(0.0, 0.0, 1.0);",
       "uniform vec3 onlab_view_dir;")]),
    ("frame_uniforms", "the frame's values uniforms in sphere.frag, not flat inputs",
     [("sphere.frag", FRAME_FLAT, FRAME_UNIFORMS)]),
    ("constant_divisions", "the divisions by constants written as divisions (x / PI)",
     [(os.path.join("brdf", "dispatch.glsl"), "f = rho * (1.0 / PI);", "f = rho / PI;"),
      (ON, "return rho * ((1.0 / PI) * clamp(dot(n, l), 0.0, 1.0));",
       "return rho / PI * clamp(dot(n, l), 0.0, 1.0);"),
      (ON, "return rho * (k * (1.0 / PI));", "return rho / PI * k;"),
      (ON, "float two_b_pi = (2.0 / PI) * beta;", "float two_b_pi = 2.0 * beta / PI;"),
      (ON, "float four_ab = (4.0 / (PI * PI)) * alpha * beta;",
       "float four_ab = 4.0 * alpha * beta / (PI * PI);"),
      (ON, "    l1 = rho * ((1.0 / PI) * (g.cos_i * c1 + g.cos_phi * c2 * cos_i_tan_b +\n"
       "                              (1.0 - abs(g.cos_phi)) * c3 * cos_i_tan_half));",
       "    l1 = rho / PI * (g.cos_i * c1 + g.cos_phi * c2 * cos_i_tan_b +\n"
       "                     (1.0 - abs(g.cos_phi)) * c3 * cos_i_tan_half);"),
      (ON, "l2 = rho * rho * ((0.17 / PI) * g.cos_i * r.r13 * (1.0 - g.cos_phi * two_b_pi * "
       "two_b_pi));", "l2 = 0.17 * rho * rho / PI * g.cos_i * r.r13 * (1.0 - g.cos_phi * "
       "two_b_pi * two_b_pi);"),
      (os.path.join("brdf", "eon.glsl"),
       "return rho * ((1.0 / PI) * r.fon_a * (g.cos_i + r.fon_r * fon_cos_s_over_t(g)));",
       "return rho / PI * r.fon_a * (g.cos_i + r.fon_r * fon_cos_s_over_t(g));"),
      (os.path.join("brdf", "eon.glsl"), "return FON_C1 - (1.0 / PI) * g;",
       "return FON_C1 - g / PI;"),
      (os.path.join("brdf", "eon.glsl"),
       "vec3 ms = rho_ms * ((1.0 / (PI * (FON_C1 - FON_C2))) * ar * d_o * d_i * g.cos_i);",
       "vec3 ms = rho_ms / PI * ar * d_o * d_i / (FON_C1 - FON_C2) * g.cos_i;")]),
    ("normal_one_path", "the impostor's normal on one path: the rim's scale after dist, z after xy",
     [("sphere.frag", Body(NORMAL), NORMAL_ONE_PATH)]),
    ("sines_after_dot", "on_geometry's sines from the projections, after n.l",
     [(ON, "    vec3 n_x_l = cross(n, l);\n    vec3 n_x_v = cross(n, v);\n"
       "    float ll = dot(n_x_l, n_x_l);\n    float vv = dot(n_x_v, n_x_v);\n",
       "    float ll = dot(lp, lp);\n    float vv = dot(vp, vp);\n")]),
]
VARIANT_MODELS = "on-simple,chapter-simple,on-full,eon"


def replace_once(path, text, replacement):
    """Replaces the one `text` in the file at `path`; exits where it is not there exactly once
    (a shader changed under the patch)."""
    with open(path) as f:
        source = f.read()
    if source.count(text) != 1:
        sys.exit(f"{os.path.basename(sys.argv[0])}: no one {text!r} in {path} to replace")
    with open(path, "w") as f:
        f.write(source.replace(text, replacement))


def replace_body(path, signature, block):
    """Replaces the body of the one function `signature` in the file at `path` by `block` (its
    braces included); exits where there is no one such function."""
    with open(path) as f:
        source = f.read()
    head = "\n" + signature + "\n"
    if source.count(head) != 1 or "\n}\n" not in source[source.find(head):]:
        sys.exit(f"{os.path.basename(sys.argv[0])}: no one {signature!r} in {path} to replace")
    start = source.index(head) + len(head)
    if not source.startswith("{\n", start) or not block.startswith("{"):
        sys.exit(f"{os.path.basename(sys.argv[0])}: {signature!r} in {path} is not followed by "
                 "a brace on the next line, or the replacement is not a braced block")
    end = source.index("\n}\n", start) + len("\n}\n")
    with open(path, "w") as f:
        f.write(source[:start] + block + source[end:])


def variant_tree(glsl, tmp, name):
    """A copy of `glsl` in `tmp` with the patches of VARIANTS' `name`."""
    patches = {n: p for n, _, p in VARIANTS}
    if name not in patches:
        sys.exit(f"{os.path.basename(sys.argv[0])}: no variant {name!r}: {', '.join(patches)}")
    tree = os.path.join(tmp, "glsl-variant-" + name)  # apart from floor_step_tree's
    shutil.copytree(glsl, tree)
    for file, text, replacement in patches[name]:
        patch = replace_body if isinstance(text, Body) else replace_once
        patch(os.path.join(tree, file), text, replacement)
    return tree


def variants(onlab, bench_args, tmp):
    """The frames of VARIANT_MODELS (and the floor) with each of VARIANTS patched in."""
    glsl = glsl_dir(bench_args)
    out = []
    for name, what, _ in VARIANTS:
        tree = variant_tree(glsl, tmp, name)
        run = os.path.join(tmp, "run-" + name)
        os.mkdir(run)
        bench, dumps = count(onlab, bench_args + ["--models", VARIANT_MODELS, "--geometry",
                                                  "impostor", "--glsl-dir", tree], run)
        out.append({"variant": name, "what": what, "rows": frames(bench, dumps)})
    return out


def impostor_frames(onlab, bench_args, extra, tmp, name):
    """The frames of unlit, lambert and on-full through the impostors alone, with the caller's
    bench options and then `extra` (the bench takes an option's last value)."""
    run = os.path.join(tmp, "run-" + name)
    os.mkdir(run)
    bench, dumps = count(onlab, bench_args + ["--models", "on-full", "--geometry", "impostor",
                                              "--dispatch", "per-model"] + extra, run)
    return bench, {r["model"]: r for r in frames(bench, dumps)}


# The floor itself, the last step.
FLOOR_WHAT = "and the unlit model's colour composited over the background: the floor"


def floor_step_tree(glsl, tmp, name, body):
    """A copy of `glsl` in `tmp` whose sphere.frag main() is `body`: one step of the floor."""
    tree = os.path.join(tmp, "glsl-" + name)
    shutil.copytree(glsl, tree)
    replace_body(os.path.join(tree, "sphere.frag"), "void main()", body)
    return tree


def floor_steps(onlab, bench_args, tmp):
    """The unlit frame's instructions at each step of FLOOR_STEPS, the shader otherwise that of
    the bench's --glsl-dir; then the frame itself, counted the same way. And the same frames
    with 6144 spheres, against the 24 of that last run."""
    glsl = glsl_dir(bench_args)
    steps = []
    for name, what, body in FLOOR_STEPS:
        tree = floor_step_tree(glsl, tmp, name, body)
        unlit = impostor_frames(onlab, bench_args, ["--glsl-dir", tree], tmp, name)[1]["unlit"]
        steps.append({"step": name, "what": what, "total": unlit["total"], "jit": unlit["jit"],
                      "llvmpipe_c": unlit["llvmpipe_c"]})
    coarse = impostor_frames(onlab, bench_args, [], tmp, "floor")[1]
    steps.append({"step": "unlit", "what": FLOOR_WHAT, "total": coarse["unlit"]["total"],
                  "jit": coarse["unlit"]["jit"], "llvmpipe_c": coarse["unlit"]["llvmpipe_c"]})
    fine_bench, fine = impostor_frames(onlab, bench_args, ["--grid", "64x96"], tmp, "fine-grid")
    return steps, {"grid": fine_bench["grid"], "rows": list(fine.values()),
                   "coarse_rows": list(coarse.values()), "drawn_as": fine_bench["primitive"]}


def glsl_dir(bench_args):
    for k, a in enumerate(bench_args[:-1]):
        if a == "--glsl-dir":
            return bench_args[k + 1]
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "glsl")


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
        replaced = variants(onlab, bench_args, tmp) if floor_study else None
    blocks = shading(rows)
    os.makedirs(out, exist_ok=True)
    for name, text in (("instructions.json", json.dumps({"renderer": bench["renderer"],
                                                         "size": bench["size"], "rows": rows,
                                                         "floor_steps": steps,
                                                         "fine_grid": fine,
                                                         "variants": replaced},
                                                        indent=1) + "\n"),
                       ("instructions.md", markdown(blocks))):
        with open(os.path.join(out, name + ".tmp"), "w") as f:
            f.write(text)
        os.replace(os.path.join(out, name + ".tmp"), os.path.join(out, name))
    sys.stdout.write(markdown(blocks))


if __name__ == "__main__":
    main()
