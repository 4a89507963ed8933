"""scripts/energy.py plots makes the committed energy figures and tables from the committed data:
docs/albedo.png, docs/truth.png and docs/data/truth-errors.{json,md}, byte for byte."""
import shutil
import subprocess
import sys

import pytest
from conftest import ROOT

MADE = ["albedo.png", "truth.png", "data/truth-errors.json", "data/truth-errors.md"]


@pytest.fixture(scope="module")
def made(tmp_path_factory):
    docs = tmp_path_factory.mktemp("docs")
    shutil.copytree(ROOT / "docs" / "data", docs / "data")
    for name in MADE[2:]:
        (docs / name).unlink()
    subprocess.run([sys.executable, str(ROOT / "scripts" / "energy.py"), "plots", str(docs)],
                   check=True)
    return docs


@pytest.mark.parametrize("name", MADE)
def test_committed_figure_is_its_command_s(made, name):
    assert (made / name).read_bytes() == (ROOT / "docs" / name).read_bytes(), (
        "docs/%s is not what `scripts/energy.py plots docs` writes from docs/data/" % name)


def test_a_bad_command_exits_2():
    p = subprocess.run([sys.executable, str(ROOT / "scripts" / "energy.py"), "plot"],
                       capture_output=True, text=True)
    assert p.returncode == 2 and "energy.py plots DOCS" in p.stderr
