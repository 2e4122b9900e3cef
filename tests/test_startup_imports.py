"""What a small ``striptheory rao`` process loads (issue 19, start-up): only the code of its path.

Reference: the import system (``sys.modules`` after one deep-water Frank run at forward speed in a
fresh interpreter). Speed itself is measured in benchmarks/, not here.
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

_RUN = """
import json, sys
from striptheory.cli import main
assert main(["rao", "series60_cb060", "--froude", "0,0.2", "--headings", "180,90", "--omega", "1:2.5:45",
      "--quiet", "-o", sys.argv[1]]) == 0
print(json.dumps(sorted(sys.modules)))
"""


@pytest.fixture(scope="module")
def rao_modules(tmp_path_factory) -> set[str]:
    out = tmp_path_factory.mktemp("startup") / "r.nc"
    res = subprocess.run([sys.executable, "-c", _RUN, str(out)], capture_output=True, text=True, check=True)
    assert out.exists()
    return set(json.loads(res.stdout.strip().splitlines()[-1]))


def test_a_deep_water_frank_rao_loads_no_other_method_and_no_plotting(rao_modules):
    unused = ["striptheory.sections.frank_depth", "striptheory.sections.green_finite_depth",
              "striptheory.timedomain", "striptheory.manoeuvring", "striptheory.seakeeping",
              "striptheory.plotting", "matplotlib", "trimesh", "capytaine",
              "dask.distributed", "striptheory.sweep",
              # the section-grid and surge splines, the double-body loft and the equilibrium are numpy
              # (striptheory/cubic.py, hull/equilibrium.py): ~0.2 s of imports (docs/startup.md)
              "scipy.optimize", "scipy.interpolate"]
    assert [m for m in unused if m in rao_modules] == []
    assert "striptheory.sections.frank_fast" in rao_modules  # it did run the Frank path
