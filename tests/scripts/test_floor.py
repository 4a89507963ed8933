"""lab.floor's steps replace whole files from scripts/floor/ and read none of glsl/'s text."""
from conftest import ROOT

from lab import floor


def test_each_step_replaces_whole_files_and_copies_the_rest(tmp_path):
    glsl = tmp_path / "glsl"
    glsl.mkdir()
    (glsl / "sphere.frag").write_text("any text at all\n")
    (glsl / "impostor.vert").write_text("void main() {}\n")
    (glsl / "other.glsl").write_text("kept\n")
    for step in [floor.OFF_SCREEN] + floor.STEPS:
        tree = floor.step_tree(str(glsl), str(tmp_path), step)
        for target, replacement in step[2].items():
            assert open(f"{tree}/{target}").read() == (floor.SHADERS / replacement).read_text()
        assert open(f"{tree}/other.glsl").read() == "kept\n"
    assert (glsl / "sphere.frag").read_text() == "any text at all\n"  # the source untouched


def test_the_steps_and_their_order():
    assert [s[0] for s in [floor.OFF_SCREEN] + floor.STEPS] == ["off-screen", "constant",
                                                                 "coverage"]
    for _, _, files in [floor.OFF_SCREEN] + floor.STEPS:
        for replacement in files.values():
            assert (floor.SHADERS / replacement).read_text().startswith("#version 330 core\n")


def test_glsl_dir_is_the_bench_s_option_or_glsl():
    assert floor.glsl_dir(["--size", "96x54", "--glsl-dir", "/x"]) == "/x"
    assert floor.glsl_dir(["--size", "96x54"]) == str(ROOT / "glsl")


def test_commit_of_names_the_tree_s_commit(tmp_path):
    commit = floor.commit_of(ROOT / "glsl")
    assert commit and len(commit.split("-")[0]) == 40
    assert floor.commit_of(tmp_path) is None
