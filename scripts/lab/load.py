"""Reads the studies' JSON of docs/data/ (written by onlab bench, scripts/instructions.py,
scripts/floor_time.py, scripts/energy.py and scripts/old-forms) into one Data. Usage:
python3 -m lab.load DOCS prints what it found."""
import json
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Optional


def read_json(path, optional=False):
    """The JSON at `path`; None where `optional` and the file is missing."""
    path = Path(path)
    if optional and not path.exists():
        return None
    return json.loads(path.read_text())


def split_dispatch(report):
    """The per-model rows of the main geometry stay in report["models"]; the uniform-switch rows
    move to "uniform", and the rows of the compared mesh geometry (bench --geometry both) to
    "mesh"."""
    rows = report["models"]
    main = [m for m in rows if m.get("geometry", "impostor") != "mesh" or
            all(r.get("geometry") == "mesh" for r in rows)]
    report["mesh"] = [m for m in rows if m not in main]
    report["models"] = [m for m in main
                        if m.get("dispatch", "per-model program") != "uniform switch"]
    report["uniform"] = [m for m in main if m.get("dispatch") == "uniform switch"]
    return report


def by_name(report):
    """The main rows of a bench report by model name."""
    return {m["name"]: m for m in report["models"]}


@dataclass
class Data:
    # The production path, each model through its own program: every section's figures but two.
    bench: dict
    # Those two compare designs in one run, frames interleaved: the uniform switch beside the
    # per-model programs, and the mesh beside the impostors. Interleaved with costlier frames, a
    # cheap frame takes longer than in a run of its own (the unlit floor most: docs/tradeoff.md),
    # so neither run gives the production figures.
    bench_uniform: dict
    bench_mesh: dict
    bench1: dict  # the mesh single-sampled
    scaling: dict
    scaling_md: str
    lut: dict
    lut_md: str
    machine: str
    instructions: Optional[dict] = None  # ./scripts/instructions (callgrind)
    floor_time: Optional[dict] = None  # scripts/floor_time.py
    old_forms: Optional[dict] = None  # ./scripts/old-forms
    truth: Optional[dict] = None  # scripts/energy (the V-cavity simulation)


def load(docs):
    """Every file of DOCS/data that the pages read; the optional ones None where missing."""
    data = Path(docs) / "data"
    bench = [split_dispatch(read_json(data / (name + ".json")))
             for name in ("bench", "bench-uniform", "bench-mesh", "bench-1x")]
    return Data(*bench, scaling=read_json(data / "scaling.json"),
                scaling_md=(data / "scaling.md").read_text(),
                lut=read_json(data / "lut-study.json"), lut_md=(data / "lut-study.md").read_text(),
                machine=(data / "machine.txt").read_text().strip(),
                instructions=read_json(data / "instructions.json", optional=True),
                floor_time=read_json(data / "floor-time.json", optional=True),
                old_forms=read_json(data / "old-forms.json", optional=True),
                truth=read_json(data / "truth-errors.json", optional=True))


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: python3 -m lab.load DOCS", file=sys.stderr)
        return 2
    d = load(argv[0])
    for name in ("bench", "bench_uniform", "bench_mesh", "bench1"):
        r = getattr(d, name)
        print("%s: %d rows, %d uniform-switch, %d mesh; %s frames" % (
            name, len(r["models"]), len(r["uniform"]), len(r["mesh"]), r["frames"]))
    print("scaling: %d sizes, %d sphere counts" % (len(d.scaling["resolution"]),
                                                   len(d.scaling["sphere_count"])))
    print("lut: %d tables, %d full-model forms" % (len(d.lut["tables"]),
                                                   len(d.lut["full_model"]["forms"])))
    for name in ("instructions", "floor_time", "old_forms", "truth"):
        print("%s: %s" % (name, "missing" if getattr(d, name) is None else "read"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
