"""What a small ``striptheory rao`` process loads (issue 19, start-up): only the code of its path.

Reference: the import system (``sys.modules`` after one deep-water Frank run at forward speed in a
fresh interpreter). Speed itself is measured in benchmarks/, not here.
"""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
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


_PROGRAM = """
import atexit, json, sys
from striptheory import cli
atexit.register(lambda: print(json.dumps({"dask": "dask.array" in sys.modules,
                                          "hidden": "dask" in sys.modules and sys.modules["dask"] is None})))
sys.argv = ["striptheory", "rao", "series60_cb060", "--froude", "0", "--headings", "180", "--omega",
            "1:2:5", "--quiet", "-o", sys.argv[1]]
cli.run_command_line()
"""


def test_the_program_runs_a_rao_without_importing_dask(tmp_path):
    # where dask is installed, xarray would import dask.array on its first Variable (0.3-0.4 s of a small
    # run); the program hides it for commands that do not use it, and the run is complete without it
    pytest.importorskip("dask.array")
    out = tmp_path / "r.nc"
    res = subprocess.run([sys.executable, "-c", _PROGRAM, str(out)], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    assert json.loads(res.stdout.strip().splitlines()[-1]) == {"dask": False, "hidden": True}
    import xarray as xr

    with xr.open_dataset(out) as ds:
        assert ds.RAO.shape[-1] == 6 and bool(np.isfinite(ds.RAO.values).all())


def test_dask_stays_importable_for_the_sweep_command_and_when_already_imported():
    from striptheory import cli
    from striptheory.commands import rao, sweep

    saved = sys.modules.get("dask", _ABSENT)
    try:
        sys.modules.pop("dask", None)
        assert cli._hide_unused_dask(sweep) is False and "dask" not in sys.modules
        assert cli._hide_unused_dask(rao) is True and sys.modules["dask"] is None
        sys.modules["dask"] = object()  # imported already (e.g. a user's session): left alone
        assert cli._hide_unused_dask(rao) is False and sys.modules["dask"] is not None
    finally:
        if saved is _ABSENT:
            sys.modules.pop("dask", None)
        else:
            sys.modules["dask"] = saved


_ABSENT = object()
