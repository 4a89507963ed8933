"""docs/tradeoff.md's paragraphs on the forms the shaders replaced: each old form measured in a
worktree of a commit whose scripts patched it back into that commit's glsl/ (./scripts/old-forms,
docs/data/old-forms.json, which names the commit): its instructions a frame and, for the
impostor's normal and on_geometry's sines, its shading time beside production's."""

REPLACED_INTRO = (
    "The forms the shaders replaced, each patched back into a copy of glsl/ one at a time, on "
    "commit %s by that commit's scripts (`./scripts/old-forms`, docs/data/old-forms.json): the "
    "shading instructions of each model's frame, in M above the unlit floor, and the floor's whole "
    "frame.%s")
NOISE = (
    " Each variant is counted in a run of its own: there the unpatched floor's frame came out up "
    "to %.2f M from the production run's, so a shading figure here is good to about that.")
# What each variant's count means: (variant, the text where it costs more than 5%, else), each
# filled with the model that it costs most and by how many %.
LESSONS = (
    ("lut_uniform",
     "With the LUT switch a uniform, `%s` runs %.0f%% more shading instructions: llvmpipe runs at "
     "least part of the side of a uniform's branch that no pixel takes, so each model's program is "
     "compiled with the switch a constant (glsl/sphere.frag); the chapter's one program keeps it a "
     "uniform.", "The LUT switch as a uniform costs at most `%s`'s %+.0f%%."),
    ("gl_atan",
     "With the GL's atan, `%s` runs %.0f%% more: on_angle's polynomial (glsl/brdf/oren_nayar.glsl) "
     "replaces it.", "The GL's atan would cost at most `%s`'s %+.0f%%."),
    ("view_uniform",
     "With the view a uniform, `%s` runs %.0f%% more: the orthographic camera views every pixel "
     "along +z, so glsl/sphere.frag has the view a constant, which each model's code folds in.",
     "The view as a uniform would cost at most `%s`'s %+.0f%%."),
)
FRAME_UNIFORMS = (
    "With the frame's values (the light, E0, the background) read as uniforms in sphere.frag, the "
    "floor runs %+.0f%%%s: llvmpipe reads a uniform in a fragment shader at a far higher cost than "
    "a flat input, so impostor.vert passes them on flat.")
DIVISIONS = (
    "With the divisions by constants written as divisions (x / PI), `lambert` runs %.0f%% more "
    "shading instructions and `on-full` %.0f%% more: llvmpipe divides, one division for each "
    "channel of a vec3, so the shaders multiply by the reciprocal, which the compiler folds, and "
    "by the colour last.")


def floor_of(rows):
    return next(r["total"] for r in rows if r["model"] == "unlit")


def shading_of(rows):
    floor = floor_of(rows)
    return {r["model"]: r["total"] - floor for r in rows}


def production_rows(counts):
    return {r["model"]: r for r in counts["rows"]
            if r["geometry"] == "impostor" and not r["uniform_switch"]}


def variant_table(found, base, names):
    floor = floor_of(base.values())
    cols = [(v["what"], shading_of(v["rows"])) for v in found]
    out = ["| model | production | " + " | ".join(w for w, _ in cols) + " |",
           "|---|---|" + "---|" * len(cols),
           "| unlit (the floor's frame) | %.2f | %s |" % (floor / 1e6, " | ".join(
               "%.2f (%+.0f%%)" % (floor_of(v["rows"]) / 1e6,
                                   100 * (floor_of(v["rows"]) / floor - 1)) for v in found))]
    for name in names:
        out.append("| %s | %.2f | %s |" % (name, base[name]["shading"] / 1e6, " | ".join(
            "%.2f (%+.0f%%)" % (c[name] / 1e6, 100 * (c[name] / base[name]["shading"] - 1))
            for _, c in cols)))
    return out


def lessons(found, base, names):
    """What each variant's count says, in the order of LESSONS, then the frame's uniforms and the
    divisions."""
    variants = {v["variant"]: shading_of(v["rows"]) for v in found}
    floor = floor_of(base.values())
    words = []
    for name, costly, cheap in LESSONS:
        if name in variants:
            c = variants[name]
            model = max(names, key=lambda n: c[n] / base[n]["shading"])
            more = 100 * (c[model] / base[model]["shading"] - 1)
            words.append((costly if more > 5 else cheap) % (model, more))
    frame = next((v for v in found if v["variant"] == "frame_uniforms"), None)
    if frame:
        more = 100 * (floor_of(frame["rows"]) / floor - 1)
        c = shading_of(frame["rows"])
        every = all(c[n] > base[n]["shading"] for n in names)
        words.append(FRAME_UNIFORMS % (more, " and every model more shading" if every else "")
                     if more > 2 else
                     "Reading the frame's values as uniforms in sphere.frag moves the floor by "
                     "%+.0f%%." % more)
    if "constant_divisions" in variants:
        c = variants["constant_divisions"]
        words.append(DIVISIONS % tuple(100 * (c[n] / base[n]["shading"] - 1)
                                       for n in ("lambert", "on-full")))
    return " ".join(words)


def replaced_forms(old):
    """What the production shaders' forms save: the frames counted again with the forms they
    replaced patched back in, at the commit old-forms.json names."""
    counts = (old or {}).get("instructions")
    found = counts.get("variants") if counts else None
    if not found:
        return ""
    base = production_rows(counts)
    names = [n["model"] for n in found[0]["rows"] if n["model"] != "unlit"]
    floor = floor_of(base.values())
    # The floor's frame in the variants' runs that leave it unpatched (within 1%) against the
    # production run's: how far two runs of the same frame came apart.
    apart = [abs(floor_of(v["rows"]) - floor) for v in found
             if abs(floor_of(v["rows"]) / floor - 1) < 0.01]
    out = [REPLACED_INTRO % (old["commit"][:7], NOISE % (max(apart) / 1e6) if apart else ""), ""]
    out += variant_table(found, base, names) + ["", lessons(found, base, names)]
    return "\n".join(out)


NORMAL = (
    "The impostor's normal shows what the shading time follows. llvmpipe computes both sides of "
    "the choice between a fully covered pixel's normal and a silhouette pixel's, for every pixel, "
    "and every shading step waits for the normal. In the form that production replaced, the "
    "silhouette's scale was a division after dist's square root, and z a square root after the "
    "scaled xy: one slow operation after another, on every pixel's path. Production's inside waits "
    "on d alone, and the silhouette's slow operations run side by side (glsl/sphere.frag). Timed "
    "in the same rounds (`./scripts/old-forms`: scripts/floor_time.py on commit %s, "
    "docs/data/old-forms.json), `on-full` shades in %.2f ms with production's normal against %.2f "
    "ms with the old one, and `lambert` in %.2f against %.2f.%s %s")
CHAIN = (
    "So a pixel's shading time here follows the chain of slow operations that it waits on, one "
    "after another, more than the number of instructions it runs%s.")
SINES = (
    "%s Production takes them as |N x L| and |N x V|, which do not wait for N.L; the form it "
    "replaced took them as the lengths of the tangent-plane projections, which are computed from "
    "N.L. Timed in the same rounds, `on-full` shades in %.2f ms with production's sines against "
    "%.2f ms with the projections'.%s")


def replaced_time_doc(old, dearer):
    """The impostor's normal and on_geometry's sines in production's form and in the one each
    replaced, timed and counted at the commit old-forms.json names: what llvmpipe's shading time
    follows. `dearer`: on-full costs more a shading instruction than chapter-full in this run
    (the paragraph above)."""
    timed = (old or {}).get("floor_time", {}).get("replaced_shading_ms")
    if not timed:
        return ""
    counts = old.get("instructions") or {}
    variants = {v["variant"]: v for v in counts.get("variants", [])}
    base = {n: r["total"] for n, r in production_rows(counts).items()} if counts else {}
    new = timed["production"]

    def more(name, model):
        """How many % more shading instructions the variant `name` runs in `model`'s frame."""
        rows = {r["model"]: r["total"] for r in variants[name]["rows"]}
        return 100 * ((rows[model] - rows["unlit"]) / (base[model] - base["unlit"]) - 1)

    def fewer_and_slower(name, model):
        """Whether the old form ran fewer instructions and more time in `model`'s frame."""
        return name in variants and more(name, model) < 0 and timed[name][model] > new[model]

    def counted(name, models):
        """' Counted (the variant "...", below), the old form runs 24% fewer shading ...'."""
        if name not in variants:
            return ""
        parts = []
        for model in models:
            m = more(name, model)
            parts.append(("%.0f%% %s shading instructions in `%s`'s frame" if not parts else
                          "%.0f%% %s in `%s`'s") % (abs(m), "more" if m >= 0 else "fewer", model))
        return " Counted (the variant \"%s\", below), the old form runs %s." % (
            variants[name]["what"], " and ".join(parts))

    normal, sines = timed["normal_one_path"], timed["sines_after_dot"]
    lesson = (CHAIN % (": one reason why `on-full` costs more a shading instruction than the "
                       "chapter's shaders (above)" if dearer else "")
              if fewer_and_slower("normal_one_path", "lambert") else
              "In this run the old form did not run fewer instructions and more time.")
    opening = ("on_geometry's sines are the same lesson." if
               fewer_and_slower("sines_after_dot", "on-full") else
               "on_geometry's sines, timed the same way.")
    return (NORMAL % (old["commit"][:7], new["on-full"], normal["on-full"], new["lambert"],
                      normal["lambert"], counted("normal_one_path", ("lambert", "on-full")),
                      lesson) + "\n\n" +
            SINES % (opening, new["on-full"], sines["on-full"],
                     counted("sines_after_dot", ("on-full",))))
