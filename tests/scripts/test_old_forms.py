"""lab.old_forms: the arguments checked, and the old commit's two JSON files put together."""
import pytest

from lab import old_forms


def test_a_bad_commit_or_rounds_exits_2_naming_it(capsys):
    with pytest.raises(SystemExit) as e:
        old_forms.parse(["out", "--commit", "no-such-commit"])
    assert e.value.code == 2
    assert "'no-such-commit'" in capsys.readouterr().err
    with pytest.raises(SystemExit) as e:
        old_forms.parse(["out", "--rounds", "0"])
    assert e.value.code == 2
    assert "--rounds '0'" in capsys.readouterr().err


def test_parse_resolves_the_commit_and_passes_the_bench_options_on():
    out, commit, rounds, rest = old_forms.parse(["out", "--rounds", "2", "--size", "96x54"])
    assert (out, commit, rounds, rest) == ("out", old_forms.DEFAULT_COMMIT, 2, ["--size", "96x54"])


def test_old_forms_keeps_the_production_frames_beside_the_variants():
    row = {"model": "unlit", "total": 1, "geometry": "impostor", "uniform_switch": False}
    mesh = dict(row, geometry="mesh")
    counts = {"renderer": "r", "size": [96, 54], "rows": [row, mesh],
              "variants": [{"variant": "v", "what": "w", "rows": [row]}]}
    timed = {"renderer": "r", "rounds": 1, "bench_args": [],
             "replaced_shading_ms": {"production": {"lambert": 1.0}}}
    out = old_forms.old_forms("c" * 40, counts, timed)
    assert out["commit"] == "c" * 40
    assert out["instructions"]["rows"] == [row]
    assert out["floor_time"]["replaced_shading_ms"] == timed["replaced_shading_ms"]


def test_a_commit_that_measured_no_old_forms_is_refused():
    with pytest.raises(SystemExit):
        old_forms.old_forms("c" * 40, {"rows": []}, {"replaced_shading_ms": {}})
