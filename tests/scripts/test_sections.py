"""The sections on fixture JSON (tests/scripts/data/, written by onlab bench at 96x54, 6 frames)
against golden Markdown (tests/scripts/golden/): every verdict in them is the JSON's sign test's,
and where the JSON carries none the text says that it is not judged."""
import copy

import pytest

from lab import load
from lab.sections import bench, lut, scaling


@pytest.fixture
def small(fixture_json):
    return load.split_dispatch(fixture_json("bench-small.json"))


@pytest.fixture
def uniform(fixture_json):
    return load.split_dispatch(fixture_json("bench-uniform-small.json"))


def without_sign_tests(report):
    """The report as older data had it: frames, and no sign tests."""
    report = copy.deepcopy(report)
    for rows in ("models", "uniform", "mesh"):
        for m in report[rows]:
            m.pop("sign_tests", None)
    return report


@pytest.mark.parametrize("section", ["bench_table", "targets", "robustness", "counts_and_time"])
def test_bench_sections(small, golden, section):
    text = bench.bench_table(small, None) if section == "bench_table" else getattr(
        bench, section)(small)
    golden("bench-small.%s.md" % section, text + "\n")


def test_uniform_section(uniform, golden):
    golden("bench-uniform-small.uniform_table.md", bench.uniform_table(uniform) + "\n")


@pytest.mark.parametrize("section", ["robustness", "counts_and_time", "uniform_table"])
def test_no_sign_tests_is_not_judged(small, uniform, section):
    report = without_sign_tests(uniform if section == "uniform_table" else small)
    assert "is not judged here: this data carries no sign tests" in getattr(bench, section)(report)


def test_robustness_follows_the_verdicts(small):
    """The conclusion is chosen from the JSON's verdicts: all faster, one slower, none."""
    def with_verdicts(v):
        report = copy.deepcopy(small)
        for m in report["models"]:
            for name in ("chapter-full", "chapter-simple"):
                if name in m["sign_tests"]:
                    m["sign_tests"][name]["verdict"] = v
        return bench.robustness(report)
    assert "The guards cost nothing measurable" in with_verdicts("faster")
    assert "a guarded form ran slower" in with_verdicts("slower")
    assert "both differences are within" in with_verdicts("same")


def test_no_mesh_run_says_how_to_measure_it(small):
    assert bench.geometry_section(small, small, None) == (
        "Not measured in this run (`bench --geometry both` measures it).")


def test_scaling_without_sign_tests_is_not_judged():
    rows = [{"width": w, "height": h, "pixels": w * h, "lambert": 1 + w * h / 1e6,
             "on-simple": 1.1 + w * h / 1e6, "on-full": 1.5 + 2 * w * h / 1e6}
            for w, h in ((320, 180), (1280, 720), (3840, 2160))]
    counts = [{"spheres": n, "lambert": 2.0, "on-simple": 2.1, "on-full": 3.0,
               "on_full_ratio_to_24": 1.0} for n in (24, 6144)]
    text = scaling.scaling_commentary({"resolution": rows, "sphere_count": counts})
    assert "whether it is constant is not judged here" in text
    assert "whether the models still differ is not judged here" in text


def test_lut_speed_without_sign_tests_falls_back_to_the_medians():
    tables = [{"ratio_to_on_simple": r, "err_away_max": 1e-3} for r in (0.9, 1.2)]
    text = lut.lut_speed({"tables": tables}, 1e-7, tables[0], lambda t: "t")
    assert text.startswith("By the medians (0.90x to 1.20x on-simple's time), 1 of 2 tables were "
                           "faster; whether that exceeds the noise is not judged here")
