"""pytest's setup for scripts/lab's tests: the package importable, the repository's paths, and
the golden files compared (ONLAB_UPDATE_GOLDEN=1 rewrites them instead: the one way they
change)."""
import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
HERE = Path(__file__).resolve().parent


@pytest.fixture
def golden():
    """golden(name, text): text must equal tests/scripts/golden/NAME."""
    def check(name, text):
        path = HERE / "golden" / name
        if os.environ.get("ONLAB_UPDATE_GOLDEN") == "1":
            path.write_text(text)
        assert path.exists(), "no golden %s (ONLAB_UPDATE_GOLDEN=1 writes it)" % path
        assert text == path.read_text(), "%s differs from its golden" % name
    return check


@pytest.fixture
def fixture_json():
    """fixture_json(name): tests/scripts/data/NAME, read."""
    import json
    return lambda name: json.loads((HERE / "data" / name).read_text())
