"""docs/tradeoff.md's "Where the shading time goes": each model's shading above the unlit floor
beside its SPIR-V size, and whether onlab's forms reach the chapter's claimed speed-ups; then the
callgrind counts (lab.sections.instructions) and the forms the shaders replaced
(lab.sections.old_forms)."""
from lab.load import by_name
from lab.sections.common import NOT_MEASURABLE
from lab.sections.instructions import instruction_analysis
from lab.sections.old_forms import replaced_forms
from lab.stats import span

SHADING_MODELS = ("lambert", "on-simple", "chapter-simple", "on-full", "chapter-full",
                  "on-simple+lut")
# onlab's form, the chapter's, and the speed-up the chapter claims for its own.
CLAIMS = (("on-simple", "chapter-simple", 1.7), ("on-full", "chapter-full", 1.5))
BUILTINS = ("SPIR-V counts a built-in (`acos`, `atan`, `sin`, `tan`, `sqrt`) as one instruction, "
            "while llvmpipe expands the trigonometric ones into inline polynomial code: ")


def speedup_verdict(m):
    """Whether onlab's forms reach the chapter's claimed speed-ups in shading time, from the
    figures: the conclusion of the paragraph above."""
    met, unmet = [], []
    for a, b, claim in CLAIMS:
        if a in m and b in m and m[a]["shading_ms"] and m[b]["shading_ms"]:
            speedup = m[b]["shading_ms"] / m[a]["shading_ms"]
            (met if speedup >= claim else unmet).append(
                "`%s` shades %.2fx as fast as `%s` (the chapter claims %.1fx)" % (a, speedup, b,
                                                                                 claim))
    parts = []
    if met:
        parts.append("; ".join(met) + ": the claim holds on llvmpipe")
    if unmet:
        parts.append("; ".join(unmet) + ": short of the claim here")
    return ". ".join(parts) + "." if parts else ""


def per_instruction_table(m):
    """The table, and each model's shading us per SPIR-V instruction where both are known."""
    out = ["| model | shading ms | SPIR-V instructions | shading us per instruction |",
           "|---|---|---|---|"]
    per = {}
    for name in SHADING_MODELS:
        row = m.get(name)
        if not row:
            continue
        sh, n = row["shading_ms"], row["instructions"]
        if sh is not None and n:
            per[name] = 1000 * sh / n
        out.append("| %s | %s | %s | %s |" % (name, NOT_MEASURABLE if sh is None else "%.2f" % sh,
                                            n if n else "-",
                                            "%.1f" % per[name] if name in per else "-"))
    return out, per


def shading_analysis(data):
    """Where the shading time goes, from this run's figures: each model's shading above the unlit
    floor beside its SPIR-V size (spirv-opt -O of the same program), so that a reader sees whether
    time follows the instruction count; the conclusion is chosen from the figures."""
    report = data.bench
    m = by_name(report)
    out, per = per_instruction_table(m)
    out.append("")
    words = []
    for a, b, _ in CLAIMS:
        if (a in m and b in m and m[a]["instructions"] and m[b]["instructions"] and a in per and
                b in per):
            words.append("`%s` compiles to %d instructions against `%s`'s %d (%.2fx) and shades in "
                         "%.2fx its time" % (a, m[a]["instructions"], b, m[b]["instructions"],
                                             m[a]["instructions"] / m[b]["instructions"],
                                             m[a]["shading_ms"] / m[b]["shading_ms"]))
    if words:
        trig = [per[k] for k in ("chapter-simple", "chapter-full") if k in per]
        free = [per[k] for k in ("on-simple", "on-full") if k in per]
        out.append(BUILTINS + "; ".join(words) + ". " +
                   ("Per SPIR-V instruction the chapter's shaders cost %s us against "
                    "onlab's %s. " % (span(trig), span(free)) if trig and free else "") +
                   speedup_verdict(m))
    out += ["", instruction_analysis(data), "", replaced_forms(data.old_forms)]
    return "\n".join(out)
