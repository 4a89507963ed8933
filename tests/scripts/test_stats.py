"""lab.stats words the sign tests that the studies' JSON carries, and computes none."""
import json

from lab import stats


def record(slower, frames, p, verdict):
    return {"slower": slower, "frames": frames, "p": p, "verdict": verdict}


def test_verdict_words_the_majority_side():
    v = stats.Verdict(record(27, 30, 8.4e-6, "slower"))
    assert v.verdict == 1
    assert v.frames_text() == "slower in 27 of 30 interleaved frames, sign test p = 8.4e-06"
    v = stats.Verdict(record(2, 30, 8.7e-7, "faster"))
    assert v.verdict == -1
    assert v.frames_text() == "faster in 28 of 30 interleaved frames, sign test p = 8.7e-07"
    assert stats.Verdict(record(3, 6, 1.0, "same")).verdict == 0


def test_the_verdict_is_the_study_s_not_recomputed():
    """A p below the level with the JSON saying "same" stays "same": Python judges nothing."""
    assert stats.Verdict(record(30, 30, 1e-9, "same")).verdict == 0


def test_between_finds_a_row_by_label_and_none_without_a_test():
    report = {"models": [{"name": "a", "label": "a", "sign_tests": {"b": record(5, 6, 0.2, "same")}}],
              "uniform": [{"name": "a", "label": "a [uniform switch]",
                           "sign_tests": {"a": record(6, 6, 0.03, "slower")}}]}
    assert stats.between(report, "a", "b").frames == 6
    assert stats.between(report, "a [uniform switch]", "a").verdict == 1
    assert stats.between(report, "a", "c") is None
    assert stats.between({"models": [{"name": "a"}]}, "a", "b") is None  # older data: no tests


def test_level_text_is_the_study_s_level():
    assert stats.level_text({"sign_test_level": 0.05}) == "sign test at the 5% level"
    assert stats.level_text({"sign_test_level": 0.01}) == "sign test at the 1% level"


def test_pareto_keeps_only_the_undominated():
    points = [(1, 5, "a"), (2, 3, "b"), (3, 4, "c"), (4, 1, "d")]
    assert stats.pareto(points) == [(1, 5, "a"), (2, 3, "b"), (4, 1, "d")]


def test_shares_and_span_collapse_equal_ends():
    assert stats.shares([1.001, 1.004]) == "1.00"
    assert stats.shares([0.5, 2]) == "0.50 to 2.00"
    assert stats.span([26.2, 30.9]) == "26 to 31"
    assert stats.span([26.2, 25.9]) == "26"


def test_main_prints_a_pair_and_names_a_missing_row(tmp_path, capsys, fixture_json):
    path = tmp_path / "bench.json"
    path.write_text(json.dumps(fixture_json("bench-small.json")))
    assert stats.main([str(path), "on-full", "lambert"]) == 0
    assert capsys.readouterr().out.startswith("on-full against lambert: ")
    assert stats.main([str(path), "no-such-model", "lambert"]) == 2
    err = capsys.readouterr().err
    assert "'no-such-model'" in err and len(err.splitlines()) == 1
    assert stats.main([str(path)]) == 0
    assert "against the floor" in capsys.readouterr().out
    assert stats.main([]) == 2
