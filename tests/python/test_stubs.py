"""The committed type stub python/chairnav/_core.pyi matches the built extension."""

import pathlib
import subprocess
import sys


STUB = pathlib.Path(__file__).parents[2] / "python" / "chairnav" / "_core.pyi"


def test_committed_stub_is_fresh(tmp_path):
    import pybind11_stubgen  # noqa: F401  (pinned by the bootstrap)
    subprocess.run(
        [
            sys.executable, "-m", "pybind11_stubgen", "chairnav._core", "--numpy-array-use-type-var",
            "--enum-class-locations", "Integration:chairnav._core", "-o", str(tmp_path),
        ],
        check=True,
        capture_output=True,
    )
    fresh = (tmp_path / "chairnav" / "_core.pyi").read_text()
    assert STUB.read_text() == fresh, "python/chairnav/_core.pyi is stale: run scripts/gen_stubs.sh"
