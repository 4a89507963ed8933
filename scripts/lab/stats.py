"""Presents the statistics that the studies' JSON carries. The studies interleave what they time
(frame k of one row ran beside frame k of every other) and judge a difference by the sign test
over those pairs (app/studies/timing.h): the JSON holds each result, {"slower", "frames", "p",
"verdict"}, and this module only words it. Usage: python3 -m lab.stats BENCH.json [A B] prints
each row against its unlit floor, or row A against row B (labels as in the JSON)."""
import json
import sys

VERDICTS = {"slower": 1, "same": 0, "faster": -1}


class Verdict:
    """One sign test as the JSON gives it: `verdict` is 1 (slower), 0 (within the noise) or -1."""

    def __init__(self, record):
        self.slower, self.frames, self.p = record["slower"], record["frames"], record["p"]
        self.verdict = VERDICTS[record["verdict"]]

    def frames_text(self):
        """'slower in 27 of 30 interleaved frames, sign test p = 1e-05' (or faster)."""
        k = self.slower if 2 * self.slower >= self.frames else self.frames - self.slower
        return "%s in %d of %d interleaved frames, sign test p = %.2g" % (
            "slower" if k == self.slower else "faster", k, self.frames, self.p)


def verdict(record):
    """A Verdict, or None where the data carries no sign test."""
    return Verdict(record) if record else None


def between(report, a, b):
    """Row `a` of a bench report against row `b` (labels: "on-full", "on-full [uniform switch]",
    "on-full [mesh]"), or None where the report carries no such test."""
    for rows in ("models", "uniform", "mesh"):
        for m in report.get(rows, []):
            if m.get("label", m["name"]) == a:
                return verdict(m.get("sign_tests", {}).get(b))
    return None


def level_text(report):
    """'sign test at the 5% level', the level the study judged at."""
    return "sign test at the %g%% level" % (100 * report.get("sign_test_level", 0.05))


def unjudged(what):
    return ("%s is not judged here: this data carries no sign tests (./scripts/tradeoff records "
            "them)" % what)


def pareto(points):
    """Points (cost, error, name) on the front: none both cheaper and more accurate."""
    front = []
    for p in sorted(points):
        if not front or p[1] < front[-1][1]:
            front.append(p)
    return front


def shares(values):
    """'a to b' of a list of ratios, or 'a' if they agree to the digits shown."""
    lo, hi = "%.2f" % min(values), "%.2f" % max(values)
    return lo if lo == hi else "%s to %s" % (lo, hi)


def span(values):
    """'26 to 31', or '26' where both ends round alike."""
    lo, hi = "%.0f" % min(values), "%.0f" % max(values)
    return lo if lo == hi else lo + " to " + hi


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) not in (1, 3):
        print("usage: python3 -m lab.stats BENCH.json [A B]", file=sys.stderr)
        return 2
    with open(argv[0]) as f:
        report = json.load(f)
    if len(argv) == 3:
        v = between(report, argv[1], argv[2])
        if v is None:
            print("lab.stats: no sign test of '%s' against '%s' in %s" % (argv[1], argv[2],
                                                                         argv[0]), file=sys.stderr)
            return 2
        print("%s against %s: %s" % (argv[1], argv[2], v.frames_text()))
        return 0
    for m in report["models"]:  # each against its own block's floor
        print("%s against the floor: %s" % (m["label"], Verdict(m["shading_test"]).frames_text()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
