#!/usr/bin/python3
"""The energy figures (run by scripts/energy; matplotlib from Debian, python3-matplotlib).

energy.py directions    the directions of the stored V-cavity table, as eval's CSV, on stdout
energy.py plots DOCS    docs/albedo.png, docs/truth.png, docs/data/truth-errors.{json,md}
"""
import csv
import json
import math
import sys
from pathlib import Path

# Rows of the stored table: the plane of incidence (the paper's figures) for three light angles,
# and a coarse hemisphere off it; three roughnesses, rho = 0.9 (strong inter-reflection).
SIGMAS = [0.2, 0.5, 1.0]
RHO = 0.9
PLANE_THETA_I = [30, 60, 75]
PLANE_THETA_R = list(range(-85, 90, 5))  # signed: > 0 towards the light (phi = 0), < 0 away
OFF_THETA = [0, 20, 40, 60, 80]
OFF_PHI = [45, 90, 135]

# Which simulated value each closed form approximates (the paper's terms: L1 is one bounce).
SINGLE = ["on-full-l1", "on-simple", "on-simple-057", "chapter-full", "chapter-simple"]
ALL = ["lambert", "on-full", "fujii", "eon", "eon-approx"]
PNG_META = {"Software": None}  # matplotlib's version and date would make the bytes differ


def directions():
    rows = []
    for s in SIGMAS:
        for ti in PLANE_THETA_I:
            for tr in PLANE_THETA_R:
                rows.append((math.radians(ti), math.radians(abs(tr)), 0.0 if tr >= 0 else math.pi, s))
        for ti in OFF_THETA:
            for tr in OFF_THETA:
                for p in OFF_PHI:
                    rows.append((math.radians(ti), math.radians(tr), math.radians(p), s))
    print("theta_i,theta_r,phi,sigma,rho")
    for ti, tr, p, s in rows:
        print("%.17g,%.17g,%.17g,%g,%g" % (ti, tr, p, s, RHO))


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def plots(docs):
    """docs/albedo.png, the closed forms' errors against the simulation and docs/truth.png."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    data = docs / "data"
    albedo_plot(plt, docs, read_csv(data / "albedo.csv"))
    truth = read_csv(data / "truth.csv")
    closed = read_csv(data / "truth-closed.csv")
    assert len(truth) == len(closed)
    truth_errors(data, truth, closed)
    truth_plot(plt, docs, truth, closed)


def albedo_plot(plt, docs, albedo):
    """albedo.png: E(theta_i) per model, one curve per sigma, rho = 1."""
    models = list(dict.fromkeys(r["model"] for r in albedo))
    cols = 5
    fig, axes = plt.subplots((len(models) + cols - 1) // cols, cols, figsize=(15, 6.4), dpi=100,
                             sharex=True, sharey=True)
    for ax, m in zip(axes.flat, models):
        rows = [r for r in albedo if r["model"] == m]
        for s in dict.fromkeys(r["sigma"] for r in rows):
            pts = [(math.degrees(float(r["theta_i"])), float(r["albedo"])) for r in rows if r["sigma"] == s]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], label="sigma %s" % s)
        ax.axhline(1.0, color="black", lw=0.6, ls=":")
        ax.set_title(m, fontsize=10)
        ax.grid(alpha=0.3)
    for ax in axes.flat[len(models):]:
        ax.axis("off")
    for ax in axes[-1]:
        ax.set_xlabel("theta_i (deg)")
    for ax in axes[:, 0]:
        ax.set_ylabel("E(theta_i), rho = %s" % albedo[0]["rho"])
    axes.flat[0].legend(fontsize=7)
    fig.suptitle("onlab albedo: directional albedo of every model (white furnace: 1 loses nothing)")
    fig.tight_layout()
    fig.savefig(docs / "albedo.png", metadata=PNG_META)
    plt.close(fig)


def truth_errors(data, truth, closed):
    """data/truth-errors.json and .md: each closed form against the simulation."""
    errors = {}
    for m in SINGLE + ALL:
        out = {}
        for key, bounce in (("1bounce", "truth_1bounce"), ("2bounce", "truth_2bounce"), ("all", "truth_all")):
            e = [math.pi * abs(float(c[m]) - float(t[bounce])) / float(t["rho"]) for t, c in zip(truth, closed)]
            out[key] = {"max": max(e), "rms": math.sqrt(sum(x * x for x in e) / len(e))}
            per_sigma = {}
            for s in SIGMAS:
                es = [x for x, t in zip(e, truth) if float(t["sigma"]) == s]
                per_sigma["%g" % s] = {"max": max(es), "rms": math.sqrt(sum(x * x for x in es) / len(es))}
            out[key]["per_sigma"] = per_sigma
        out["compared_with"] = "1bounce" if m in SINGLE else "all"
        errors[m] = out
    noise = {k: max(math.pi * float(t["stderr_" + k]) / float(t["rho"]) for t in truth)
             for k in ("1bounce", "2bounce", "all")}
    report = {"what": "|closed form - V-cavity simulation| in pi Lr/(rho E0) over the rows of truth.csv",
              "rows": len(truth), "sigmas": SIGMAS, "rho": RHO, "max_stderr": noise, "models": errors}
    (data / "truth-errors.json").write_text(json.dumps(report, indent=1) + "\n")

    md = ["Each closed form against the V-cavity simulation (`docs/data/truth.csv`, %d directions, "
          "sigma %s, rho %g), in pi Lr/(rho E0); the simulation's largest standard error is %.1e "
          "(1 bounce), %.1e (2 bounces), %.1e (all)." % (len(truth), ", ".join("%g" % s for s in SIGMAS),
                                                          RHO, noise["1bounce"], noise["2bounce"], noise["all"]),
          "", "| model | against | max | RMS | " + " | ".join("max at sigma %g" % s for s in SIGMAS) +
          " | max vs 2 bounces | max vs all bounces |",
          "|---|---|---|---|" + "---|" * len(SIGMAS) + "---|---|"]
    for m, e in errors.items():
        k = e["compared_with"]
        md.append("| %s | %s | %.3g | %.3g | %s | %.3g | %.3g |" % (
            m, "1 bounce" if k == "1bounce" else "all bounces", e[k]["max"], e[k]["rms"],
            " | ".join("%.3g" % e[k]["per_sigma"]["%g" % s]["max"] for s in SIGMAS),
            e["2bounce"]["max"], e["all"]["max"]))
    (data / "truth-errors.md").write_text("\n".join(md) + "\n")


def truth_plot(plt, docs, truth, closed):
    """truth.png: the plane of incidence, the simulation with error bars against closed forms."""
    r_of_sigma = fujii_r(truth, closed)
    fig, axes = plt.subplots(len(SIGMAS), len(PLANE_THETA_I), figsize=(15, 11), dpi=90, sharex=True)
    styles = {"on-full-l1": ("tab:blue", "--"), "on-full": ("tab:blue", "-"),
              "on-simple": ("tab:green", "--"), "fujii": ("tab:orange", "-."),
              "eon": ("tab:red", "-"), "lambert": ("gray", ":")}
    for i, s in enumerate(SIGMAS):
        for j, ti in enumerate(PLANE_THETA_I):
            ax = axes[i][j]
            sel = [(t, c) for t, c in zip(truth, closed)
                   if float(t["sigma"]) == s and abs(math.degrees(float(t["theta_i"])) - ti) < 1e-9
                   and (float(t["phi"]) == 0 or abs(float(t["phi"]) - math.pi) < 1e-12)]
            x = [math.degrees(float(t["theta_r"])) * (1 if float(t["phi"]) == 0 else -1) for t, _ in sel]
            order = sorted(range(len(x)), key=lambda k: x[k])
            xs = [x[k] for k in order]
            for key, label, colour in (("1bounce", "simulation, 1 bounce", "black"),
                                       ("all", "simulation, all bounces", "tab:purple")):
                y = [float(sel[k][0]["truth_" + key]) for k in order]
                err = [3 * float(sel[k][0]["stderr_" + key]) for k in order]
                ax.errorbar(xs, y, yerr=err, fmt="o", ms=2.5, color=colour, label=label, capsize=1.5)
            for m, (colour, ls) in styles.items():
                ax.plot(xs, [float(sel[k][1][m]) for k in order], ls, color=colour, lw=1.2, label=m)
            ax.set_title("sigma %g (r %.3f), theta_i %d deg" % (s, r_of_sigma[s], ti), fontsize=10)
            ax.grid(alpha=0.3)
            if i == len(SIGMAS) - 1:
                ax.set_xlabel("theta_r (deg), > 0 towards the light")
            if j == 0:
                ax.set_ylabel("Lr/E0 (1/sr), rho %g" % RHO)
    axes[0][0].legend(fontsize=7)
    fig.suptitle("onlab truth: V-cavity Monte Carlo (error bars: 3 standard errors) against the closed forms, "
                 "plane of incidence")
    fig.tight_layout()
    fig.savefig(docs / "truth.png", metadata=PNG_META)
    plt.close(fig)


def fujii_r(truth, closed):
    """Fujii's r for each sigma as onlab maps it (brdf::fon_r_from_sigma, docs/roughness.md), read
    back from onlab eval's `fujii` column, so that the figure follows the C++ without a copy of it.

    FON is rho/pi A (cos_i + r s cos_i / t) with s = sin_i sin_r cos(phi) and t = max(cos_i, cos_r)
    where s > 0, t = 1 where s <= 0. In the plane of incidence with theta_r = theta_i = theta, and
    the same theta_i with theta_r = 0 (s = 0) as f0: towards the light (s = sin^2) r = (f/f0 - 1)
    cos(theta) / sin^2(theta), away from it (s = -sin^2) r = (1 - f/f0) / sin^2(theta). Both
    sides at two angles must agree, or FON's form has changed under this reading and it stops."""
    def value(sigma, ti, tr):  # tr signed as in PLANE_THETA_R
        for t, c in zip(truth, closed):
            if (float(t["sigma"]) == sigma and abs(math.degrees(float(t["theta_i"])) - ti) < 1e-9
                    and abs(math.degrees(float(t["theta_r"])) - abs(tr)) < 1e-9
                    and (float(t["phi"]) == 0) == (tr >= 0)):
                return float(c["fujii"])
        raise SystemExit("energy.py: no row sigma %g theta_i %g theta_r %g in the table" % (sigma, ti, tr))

    out = {}
    for sigma in SIGMAS:
        estimates = []
        for theta in (30, 60):
            f0, s2 = value(sigma, theta, 0), math.sin(math.radians(theta)) ** 2
            estimates.append((value(sigma, theta, theta) / f0 - 1) * math.cos(math.radians(theta)) / s2)
            estimates.append((1 - value(sigma, theta, -theta) / f0) / s2)
        if max(estimates) - min(estimates) > 1e-6:
            raise SystemExit("energy.py: fujii's r at sigma %g read back inconsistently: %s" % (sigma, estimates))
        out[sigma] = sum(estimates) / len(estimates)
    return out


def main():
    if sys.argv[1:2] == ["directions"]:
        directions()
    elif sys.argv[1:2] == ["plots"] and len(sys.argv) == 3:
        plots(Path(sys.argv[2]))
    else:
        print(__doc__, file=sys.stderr)
        sys.exit(2)


if __name__ == "__main__":
    main()
