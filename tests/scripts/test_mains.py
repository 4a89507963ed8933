"""Each module's main(): a bad argument exits 2 with its usage; a good one prints what it says."""
from conftest import ROOT

from lab import figures, floor, load, sections


def test_load_main_lists_what_it_read(capsys):
    assert load.main([str(ROOT / "docs")]) == 0
    out = capsys.readouterr().out
    assert "bench: 16 rows, 0 uniform-switch, 0 mesh; 30 frames" in out
    assert "old_forms: read" in out
    assert load.main([]) == 2


def test_sections_main_prints_one_section(capsys):
    assert sections.main([str(ROOT / "docs"), "robustness"]) == 0
    assert capsys.readouterr().out.startswith("The guarded forms (docs/stability.md)")
    assert sections.main([str(ROOT / "docs"), "no-such-section"]) == 2
    assert "robustness" in capsys.readouterr().err  # the usage names the sections


def test_every_section_is_in_a_committed_page():
    d = load.load(ROOT / "docs")
    pages = (ROOT / "docs" / "tradeoff.md").read_text() + (ROOT / "docs" / "lut-study.md").read_text()
    for name, section in sections.sections().items():
        assert section(d) in pages, name


def test_figures_and_floor_mains_refuse_bad_arguments(tmp_path):
    assert figures.main([]) == 2
    assert floor.main([]) == 2
    assert floor.main([str(tmp_path)]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["glsl-constant", "glsl-coverage",
                                                         "glsl-off-screen"]
