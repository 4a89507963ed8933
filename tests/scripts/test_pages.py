"""The committed pages are what their command makes of the committed data: lab.pages on a copy
of docs/ gives docs/tradeoff.md, docs/lut-study.md and both figures, byte for byte."""
import shutil

import pytest
from conftest import ROOT

from lab import pages


@pytest.fixture(scope="module")
def made(tmp_path_factory):
    docs = tmp_path_factory.mktemp("docs")
    shutil.copytree(ROOT / "docs" / "data", docs / "data")
    assert pages.main([str(docs)]) == 0
    return docs


@pytest.mark.parametrize("name", ["tradeoff.md", "lut-study.md", "tradeoff.png", "scaling.png"])
def test_committed_page_is_its_command_s(made, name):
    assert (made / name).read_bytes() == (ROOT / "docs" / name).read_bytes(), (
        "docs/%s is not what `cd scripts && python3 -m lab.pages ../docs` writes from docs/data/"
        % name)


def test_a_bad_argument_exits_2(capsys):
    assert pages.main([]) == 2
    assert pages.main(["docs", "--figures"]) == 2
    assert "usage" in capsys.readouterr().err


def test_missing_optional_data_reads_as_not_taken(tmp_path):
    """Without the callgrind counts, the floor's times and the old forms, the page says so."""
    shutil.copytree(ROOT / "docs" / "data", tmp_path / "data")
    for name in ("instructions.json", "floor-time.json", "old-forms.json", "truth-errors.json"):
        (tmp_path / "data" / name).unlink()
    assert pages.main([str(tmp_path), "--no-figures"]) == 0
    text = (tmp_path / "tradeoff.md").read_text()
    assert "Instruction counts of llvmpipe's code under callgrind were not taken" in text
    assert "old-forms" not in text
