"""Fuzzed-input campaign (issue 18): bad input never crashes.

Hypothesis generates malformed inputs per input family (hull.toml, loading TOML and tables, offsets and
section CSVs, meshes, CLI option values, API arguments, datasets for the consumers). Each case must
give either a valid, finite result or an :class:`InputError` (or ConvergenceError, also exit 2 on the
command line) whose one-line message names the offending file, field, station or option; never
another exception, never NaN in a result. Over 10 000 cases run in total (counted and checked by the
last test), on tiny inputs so that the campaign takes well under a minute on one core. Failing
examples hypothesis found are kept as explicit ``@example`` cases.
"""

from __future__ import annotations

import argparse
import math
import tempfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from striptheory.errors import ConvergenceError, InputError

pytestmark = pytest.mark.filterwarnings("ignore")

CASES = {"count": 0}
#: examples per test; their sum is the campaign size (>= 10 000)
N = {"toml_hull": 1500, "toml_loading": 1200, "loading_dict": 1500, "offsets": 1000, "sections": 1000,
     "mesh": 200, "values": 1500, "namespace": 1000, "api": 1500, "dataset": 400, "cli": 300,
     "kernels": 300}


def _settings(family: str):
    return settings(max_examples=N[family], deadline=None, database=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much,
                                           HealthCheck.data_too_large])


_DIR = Path(tempfile.mkdtemp(prefix="striptheory-fuzz-"))


def _file(name: str, content: str | bytes) -> Path:
    path = _DIR / name
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content, encoding="utf-8", errors="surrogatepass")
    return path


def _clean(fn, *names: str):
    """Run ``fn``; return its result, or None after checking the error contract (one line naming one
    of ``names``). Any other exception fails the test."""
    CASES["count"] += 1
    try:
        return fn()
    except (InputError, ConvergenceError) as exc:
        msg = str(exc)
        assert msg and "\n" not in msg, repr(msg)
        assert any(n in msg for n in names), (names, msg)
        return None


def _finite_hydrostatics(hull):
    hs = _clean(hull.hydrostatics, hull.origin, "station", "draught", "waterline")
    if hs is not None:
        values = [v for k, v in hs.as_dict().items()]
        assert all(math.isfinite(v) for v in values), hs


# --------------------------------------------------------------------------- values
_NUMBER = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True, width=64),
    st.integers(-10**30, 10**30),
    st.sampled_from([0.0, -0.0, 1e-300, 1e300, 5.0, 20.0, -1.0]),
)
_SCALAR = st.one_of(_NUMBER, st.booleans(), st.text(max_size=8), st.none())
_VALUE = st.recursive(_SCALAR, lambda c: st.lists(c, max_size=4) | st.dictionaries(st.text(max_size=4), c,
                                                                                    max_size=3),
                      max_leaves=4)


def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return "nan" if math.isnan(v) else ("inf" if v == math.inf else "-inf" if v == -math.inf else repr(v))
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v if x is not None) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f'"{k}" = {_toml_value(x)}' for k, x in v.items() if x is not None) + "}"
    return '"none"'


_GEOMETRY = st.sampled_from(["barge:L=20,B=5,T=2", "wigley:I", "barge:L=0,B=5,T=2", "barge:L=nan",
                             "missing.csv", "wigley:IX", "offsets.csv", "", "barge:L=1e300,B=1,T=1"])
_HULL_KEYS = ["name", "geometry", "lpp", "draught", "rho", "source", "licence", "stations", "bogus"]
_LOADING_KEYS = ["mass", "cog", "radii_of_gyration", "inertia", "products_of_inertia", "draught", "x"]


@st.composite
def hull_toml(draw):
    kind = draw(st.integers(0, 9))
    if kind == 0:
        return draw(st.binary(max_size=60))
    if kind == 1:
        depth = draw(st.integers(1, 3000))
        return "[hull]\ngeometry = 'wigley:I'\nx = " + "[" * depth + "]" * depth + "\n"
    table = {"geometry": draw(_GEOMETRY)} if draw(st.booleans()) else {}
    for key in draw(st.lists(st.sampled_from(_HULL_KEYS), max_size=4, unique=True)):
        table[key] = draw(_VALUE)
    lines = ["[hull]"] + [f"{k} = {_toml_value(v)}" for k, v in table.items() if v is not None]
    if draw(st.booleans()):
        lines.append("[loading]")
        for key in draw(st.lists(st.sampled_from(_LOADING_KEYS), max_size=4, unique=True)):
            v = draw(_VALUE)
            if v is not None:
                lines.append(f"{key} = {_toml_value(v)}")
    text = "\n".join(lines) + "\n"
    if kind == 2:  # a mutation: cut or a stray byte
        cut = draw(st.integers(0, len(text)))
        text = text[:cut] + draw(st.sampled_from(["", "\x00", "=", "[", "\ufffd", "é"])) + text[cut:]
    return text


_OFFSETS = "x_m,0,1,2\n0,0,0.5,1\n10,0.5,2,2.5\n20,0,0.5,1\n"


@given(hull_toml())
@_settings("toml_hull")
@example(b"\xff\xfe[hull]")  # not UTF-8 (UnicodeDecodeError)
@example("[hull]\ngeometry = 'wigley:I'\nx = " + "[" * 2000 + "]" * 2000 + "\n")  # RecursionError
@example("[hull]\ngeometry = 'offsets.csv'\nstations = nan\n")
@example("[hull]\ngeometry = 'offsets.csv'\nstations = [3]\n")
@example("[hull]\ngeometry = 'offsets.csv'\nstations = inf\n")
@example("[hull]\ngeometry = 'wigley:I'\n[loading]\nmass = 1e300\ncog = [1, 0, 1]\n"
         "radii_of_gyration = [1e300, 1, 1]\n")
def test_hull_toml(content):
    from striptheory.hull import load_hull

    _file("offsets.csv", _OFFSETS)
    path = _file("hull.toml", content)
    hull = _clean(lambda: load_hull(path), str(path))
    if hull is not None:
        _finite_hydrostatics(hull)
        if hull.default_loading is not None:
            from striptheory.loading import Loading

            _clean(lambda: Loading.from_dict(hull.default_loading, source=str(path)), str(path))


@st.composite
def loading_table(draw):
    data = {}
    for key in draw(st.lists(st.sampled_from(_LOADING_KEYS), max_size=6, unique=True)):
        if key in ("cog", "radii_of_gyration", "products_of_inertia") and draw(st.booleans()):
            data[key] = draw(st.lists(_NUMBER, min_size=2, max_size=4))
        elif key == "inertia" and draw(st.booleans()):
            data[key] = draw(st.lists(st.lists(_NUMBER, min_size=3, max_size=3), min_size=3, max_size=3))
        elif key == "mass" and draw(st.booleans()):
            data[key] = draw(st.sampled_from(["displacement", "Displacement", "x", 1e6, -1.0, 0.0]))
        else:
            data[key] = draw(_VALUE)
    return data


@given(st.one_of(loading_table(), st.binary(max_size=40)), st.booleans())
@_settings("toml_loading")
@example({"mass": 1e300, "cog": [1, 0, 1], "radii_of_gyration": [1e300, 1, 1]}, True)
@example(b"\xc3\x28 = 1", False)
def test_loading_toml(data, with_table):
    from striptheory.loading import read_loading_toml

    if isinstance(data, bytes):
        path = _file("loading.toml", data)
    else:
        body = "\n".join(f"{k} = {_toml_value(v)}" for k, v in data.items() if v is not None)
        path = _file("loading.toml", ("[loading]\n" if with_table else "") + body + "\n")
    out = _clean(lambda: read_loading_toml(path), str(path))
    if out is not None and out[0].inertia is not None:
        assert np.all(np.isfinite(out[0].inertia))


@given(loading_table())
@_settings("loading_dict")
def test_loading_dict(data):
    from striptheory.loading import Loading

    out = _clean(lambda: Loading.from_dict(data, source="fuzz-loading"), "fuzz-loading")
    if out is not None:
        assert np.all(np.isfinite(out.cog))
        if out.inertia is not None:
            assert np.all(np.isfinite(out.inertia))


# --------------------------------------------------------------------------- hull geometry files
_CELL = st.one_of(
    st.floats(-5, 30, allow_nan=False).map(lambda v: f"{v:.3g}"),
    st.sampled_from(["", "-", "nan", "inf", "1e300", "-1e300", "abc", "1,5", "0", "1e-9", "2"]),
)


@st.composite
def offsets_csv(draw):
    n_wl = draw(st.integers(1, 4))
    header = ["x_m"] + [draw(_CELL) if draw(st.integers(0, 9)) == 0 else f"{i * 0.7:g}"
                        for i in range(n_wl)]
    rows = []
    x = 0.0
    for _ in range(draw(st.integers(0, 6))):
        x += draw(st.sampled_from([0.0, 1e-6, 1e-3, 1.0, 5.0]))
        cells = [f"{x:g}"] + [draw(_CELL) for _ in range(n_wl + draw(st.sampled_from([0, 0, 0, 1, -1])))]
        rows.append(",".join(cells))
    return "\n".join([",".join(header), *rows]) + "\n"


@st.composite
def sections_csv(draw):
    rows = ["station,x_m,y_m,z_m"] if draw(st.integers(0, 9)) else ["station,x,y"]
    x = 0.0
    for s in range(draw(st.integers(0, 5))):
        x += draw(st.sampled_from([0.0, 1e-6, 1e-3, 2.0, 10.0]))
        pts = draw(st.lists(st.tuples(_CELL, _CELL), min_size=0, max_size=5))
        if draw(st.booleans()):
            pts = [("0", "0")] + pts
        rows += [f"{draw(st.sampled_from([str(s), str(s), 'a']))},{x:g},{y},{z}" for y, z in pts]
    return "\n".join(rows) + "\n"


def _check_geometry_file(path):
    from striptheory.hull import load_hull

    hull = _clean(lambda: load_hull(path), str(path), path.name)
    if hull is not None:
        _finite_hydrostatics(hull)


@given(offsets_csv())
@_settings("offsets")
@example("x_m,0,1\n0,,\n10,-,-\n")  # no wetted station ("max() arg is an empty sequence")
@example("x_m,0,1\n0,0,0\n10,0,0\n")  # zero-area waterplane
@example("x_m,0,1\n0,0,1\n1e-6,0,1\n10,0,1\n")
@example("x_m,0,1e300\n0,0,1\n10,0,1\n")
def test_offsets_csv(content):
    _check_geometry_file(_file("fuzz_offsets.csv", content))


@given(sections_csv())
@_settings("sections")
@example("station,x_m,y_m,z_m\n0,0,0,0\n0,0,1e300,1\n1,5,0,0\n1,5,1,1\n")
def test_sections_csv(content):
    _check_geometry_file(_file("fuzz_sections.csv", content))


@st.composite
def mesh_text(draw):
    n_v = draw(st.integers(0, 6))
    coord = st.one_of(st.floats(-5, 5, allow_nan=False), st.sampled_from([math.nan, math.inf, 1e300, 0.0]))
    verts = [[draw(coord) for _ in range(3)] for _ in range(n_v)]
    n_f = draw(st.integers(0, 6))
    faces = [[draw(st.integers(-1, n_v + 1)) for _ in range(3)] for _ in range(n_f)]
    lines = [f"v {a!r} {b!r} {c!r}" for a, b, c in verts] + [f"f {a} {b} {c}" for a, b, c in faces]
    return "\n".join(lines) + "\n"


_BOX = "\n".join(["v 0 -1 0", "v 10 -1 0", "v 10 1 0", "v 0 1 0", "v 0 -1 2", "v 10 -1 2", "v 10 1 2",
                  "v 0 1 2", "f 1 3 2", "f 1 4 3", "f 5 6 7", "f 5 7 8", "f 1 2 6", "f 1 6 5", "f 2 3 7",
                  "f 2 7 6", "f 3 4 8", "f 3 8 7", "f 4 1 5", "f 4 5 8"]) + "\n"


@given(mesh_text(), st.one_of(st.integers(-2, 8), st.sampled_from([math.nan, math.inf, 3.5, 10**12])))
@_settings("mesh")
@example("", 5)  # no faces
@example(_BOX, 5)
@example(_BOX, math.inf)
@example(_BOX.replace("v 10 -1 0", "v 1e300 -1 0"), 5)
def test_mesh(content, n_stations):
    from striptheory.hull import load_hull

    path = _file("fuzz.obj", content)
    hull = _clean(lambda: load_hull(path, n_stations=n_stations), str(path), "n_stations")
    if hull is not None:
        _finite_hydrostatics(hull)


# --------------------------------------------------------------------------- CLI values
_OPTION_TEXT = st.text(alphabet="0123456789.:,-e+ inaf", max_size=14)


@given(st.one_of(_OPTION_TEXT, st.lists(_OPTION_TEXT, max_size=2), _NUMBER))
@_settings("values")
@example("0:1e10:4e10")  # 300 GiB
@example(["1", "2"])  # a list arrived
@example("0:1:-1")
def test_option_values(text):
    from striptheory.commands._options import check_headings, parse_values

    values = _clean(lambda: parse_values(text, "omega"), "--omega")
    if values is not None:
        assert values.size >= 1 and np.all(np.isfinite(values))
        _clean(lambda: check_headings(values, "--headings", str(text)), "--headings")


@given(st.dictionaries(st.sampled_from(["irf_duration", "irf_dt", "length_scale", "ss_tol", "speed"]),
                       st.one_of(_NUMBER, st.lists(_NUMBER, max_size=2), st.text(max_size=3)), min_size=5))
@_settings("namespace")
@example({"irf_duration": [1.0, 2.0], "irf_dt": 0.1, "length_scale": 1.0, "ss_tol": 0.1, "speed": 0.0})
def test_option_namespace(values):
    from striptheory.commands._options import require_positive, require_scalars, require_speed

    args = argparse.Namespace(**values)

    def check():
        require_scalars(args)
        require_positive(args, ("irf_duration", "irf_dt", "length_scale", "ss_tol"))
        require_speed(args.speed)
        return True

    _clean(check, "--irf-duration", "--irf-dt", "--length-scale", "--ss-tol", "--speed")


# --------------------------------------------------------------------------- API arguments
_API_ARG = st.one_of(_NUMBER, st.text(max_size=4), st.lists(_NUMBER, max_size=4), st.none(),
                     st.dictionaries(st.text(max_size=2), _NUMBER, max_size=1), st.booleans())


@given(st.sampled_from(["omega", "beta", "speed", "count", "budget"]), _API_ARG)
@_settings("api")
@example("speed", "abc")
@example("speed", {"u": 1.0})
@example("count", 80.5)
@example("count", math.inf)
@example("omega", [1e200])
@example("budget", [1e6, 1e6, 1e6])
def test_api_arguments(which, value):
    from striptheory.api import check_frequencies, check_speeds, check_wave_directions
    from striptheory.validators import as_count, check_allocation

    if which == "omega":
        out = _clean(lambda: check_frequencies(value), "omega")
    elif which == "beta":
        out = _clean(lambda: check_wave_directions(value), "wave_direction")
    elif which == "speed":
        out = _clean(lambda: check_speeds(value), "forward_speed")
    elif which == "count":
        out = _clean(lambda: np.array([float(as_count(value, "n_section_frequencies"))]),
                     "n_section_frequencies")
    else:
        shape = value if isinstance(value, list) else [value]
        out = _clean(lambda: (check_allocation(shape, "request"), np.zeros(1))[1], "request")
    if out is not None:
        assert np.all(np.isfinite(out))


def test_compute_rao_refuses_bad_arguments_before_work():
    from striptheory.api import compute_rao

    for kwargs, field in [({"forward_speed": "fast"}, "forward_speed"),
                          ({"forward_speed": {"u": 1}}, "forward_speed"),
                          ({"n_section_frequencies": 10.5}, "n_section_frequencies"),
                          ({"n_section_frequencies": math.inf}, "n_section_frequencies"),
                          ({"omega": [1e10]}, "omega"), ({"omega_floor": math.nan}, "omega_floor"),
                          ({"draught": -1.0}, "draught")]:
        with pytest.raises(InputError, match=field):
            compute_rao("barge:L=20,B=5,T=2", {"mass": "displacement", "cog": [10, 0, 2],
                                               "radii_of_gyration": [2, 5, 5]}, **kwargs)


# --------------------------------------------------------------------------- section kernels
_COUNT = st.one_of(st.none(), st.sampled_from([math.nan, math.inf, -1, 0, 2.5, 8.0, "8", 10**6, [8]]),
                   st.integers(-3, 12))
_SCALE = st.sampled_from([1e-300, 1e-9, 1e-3, 1.0, 1e3, 1e6, 1e150])


@st.composite
def section_case(draw):
    """A contour (scaled box, wedge, a flat or a zero-size one), a method, its count options and omega."""
    shape = draw(st.sampled_from(["box", "wedge", "zero", "flat", "line", "sliver"]))
    y, z = {"box": ([0, 1, 1], [-1, -1, 0]), "wedge": ([0, 0.0, 1], [-1, -1, 0]),
            "zero": ([0, 0, 0], [0, 0, 0]), "flat": ([0, 0.5, 1], [0, 0, 0]),
            "line": ([0, 0, 0], [-1, -0.5, 0]), "sliver": ([0, 1e-13, 1e-13], [-1, -1, 0])}[shape]
    scale = draw(_SCALE)
    method = draw(st.sampled_from(["frank", "lewis"]))
    names = ("n_panels", "n_lid") if method == "frank" else ("n_terms", "n_points")
    options = {n: v for n in names if (v := draw(_COUNT)) is not None}
    omega = draw(st.sampled_from([[0.5, 1.0], [math.nan], [-1.0], [1e-300, 1.0], "1", [[0.5]]]))
    return np.asarray(y, float) * scale, np.asarray(z, float) * scale, method, options, omega


@given(section_case(), st.booleans())
@_settings("kernels")
@example((np.array([0.0, 0, 0]), np.array([0.0, 0, 0]), "frank", {}, [0.5]), False)  # zero-size section
@example((np.array([0.0, 1, 1]), np.array([-1.0, -1, 0]), "frank", {"n_panels": math.inf}, [0.5]), True)
@example((np.array([0.0, 1, 1]), np.array([-1.0, -1, 0]), "frank", {"n_lid": -1}, [0.5]), False)  # heap
@example((np.array([0.0, 1e150, 1e150]), np.array([-1e150, -1e150, 0]), "lewis", {}, [0.5]), True)
@example((np.array([0.0, 1, 1]), np.array([-1.0, -1, 0]), "lewis", {"n_points": 1e7}, [0.5]), False)
def test_section_kernels(case, many):
    """solve_section / solve_sections: a finite result or an InputError naming the argument."""
    from striptheory.sections.base import SectionContour
    from striptheory.sections.solve import solve_section, solve_sections

    y, z, method, options, omega = case

    def run():
        c = SectionContour(y, z, name="station 3")
        if many:
            return solve_sections([c, c], omega, method, **options)[0]
        return solve_section(c, omega, method, **options)

    hydro = _clean(run, "station 3", "omega", *options)
    if hydro is not None:
        assert np.all(np.isfinite(hydro.added_mass)) and np.all(np.isfinite(hydro.damping))


@pytest.mark.parametrize("g", [1e-300, 0.0, 1e300, math.nan])
def test_compute_rao_refuses_gravity_that_overflows_the_surge_damping(g):
    from striptheory.api import compute_rao

    with pytest.raises(InputError, match=r"^g: "):  # was ValueError / OverflowError in the surge kernels
        compute_rao("barge:L=20,B=5,T=2", {"mass": "displacement", "cog": [10, 0, 2],
                                           "radii_of_gyration": [2, 5, 5]}, omega=[0.5], g=g)


@pytest.mark.parametrize("argv, name", [(["hydrostatics", "barge:L=20,B=5,T=2", "--rho", "1e300"], "rho"),
                                        (["hydrostatics", "barge:L=20,B=5,T=2", "--lpp", "1e-300"], "lpp")])
def test_hull_particulars_that_overflow_are_refused(capsys, argv, name):
    """Found by benchmarks/fuzz_campaign.py: lpp 1e-300 (ZeroDivisionError in hydrostatics) and rho
    1e300 (a Kramers-Kronig error naming no option)."""
    from cli import main

    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert f"{name} must lie in" in err and "\n" not in err, err


@pytest.mark.parametrize("spec", ["", "  "])
def test_empty_hull_argument_is_named(capsys, spec):
    """Found by benchmarks/fuzz_campaign.py: an empty HULL was read as the current folder ('.')."""
    from cli import main

    assert main(["hydrostatics", spec]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: hull: empty hull argument") and "\n" not in err, err


# --------------------------------------------------------------------------- datasets
@pytest.fixture(scope="module")
def rao_dataset():
    import timedomain_analytic as ana

    return ana.rao_dataset(np.linspace(0.2, 2.0, 6), np.radians([180.0]))


@pytest.mark.parametrize("option", [["--seed", "-1"], ["--hs", "1e300"], ["--hs", "1e-300"],
                                    ["--tp", "1e-300"], ["--tp", "1e300"]])
def test_simulate_refuses_seed_and_hs_that_crashed(tmp_path, capsys, rao_dataset, option):
    """Found by benchmarks/fuzz_campaign.py: numpy's ValueError for a negative seed, OverflowError and
    ZeroDivisionError in the spectrum for extreme Hs, an OverflowError for --tp 1e-300 (seed 11)."""
    from cli import main
    from striptheory.dataset import write_netcdf

    write_netcdf(rao_dataset, tmp_path / "rao.nc")
    out = tmp_path / "ts.nc"
    rc = main(["simulate", str(tmp_path / "rao.nc"), "--wave", "jonswap", "--tp", "8", "--duration", "10",
               "--dt", "0.1", *option, "-o", str(out)])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and err.startswith(f"error: {option[0]} must") and "\n" not in err, err
    assert not out.exists()


_MUTATIONS = ["drop_var", "drop_coord", "strings", "duplicate", "dofs", "nan", "complex_dim", "none",
              "transpose", "negative_omega"]


def _mutate(ds, kind: str, name: str):
    import xarray as xr

    if kind == "drop_var" and name in ds:
        return ds.drop_vars(name)
    if kind == "drop_coord" and "omega" in ds.coords:
        return ds.drop_vars("omega")
    if kind == "strings" and name in ds:
        ds = ds.copy()
        ds[name] = xr.full_like(ds[name], 0, dtype=int).astype(str)
        return ds
    if kind == "duplicate":
        w = ds.omega.values.copy()
        w[1] = w[0]
        return ds.assign_coords(omega=w)
    if kind == "dofs" and ds.sizes.get("influenced_dof") == 6:
        return ds.isel(influenced_dof=[2, 4])
    if kind == "nan" and name in ds:
        ds = ds.copy(deep=True)
        ds[name].values.flat[0] = np.nan
        return ds
    if kind == "complex_dim":
        from striptheory.dataset import separate_complex_values

        return separate_complex_values(ds)
    if kind == "transpose" and name in ds:
        ds = ds.copy()
        ds[name] = ds[name].transpose(*reversed(ds[name].dims))
        return ds
    if kind == "negative_omega":
        return ds.assign_coords(omega=-ds.omega.values)
    return ds


@given(st.lists(st.tuples(st.sampled_from(_MUTATIONS),
                          st.sampled_from(["added_mass", "radiation_damping", "excitation_force",
                                           "inertia_matrix", "hydrostatic_stiffness", "added_mass_inf"])),
                max_size=2))
@settings(max_examples=N["dataset"], deadline=None, database=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
def test_dataset_consumers(rao_dataset, mutations):
    from striptheory.dataset import capytaine_layout
    from striptheory.timedomain.simulate import CumminsModel
    from striptheory.validators import check_dataset

    ds = rao_dataset
    for kind, name in mutations:
        ds = _mutate(ds, kind, name)
    where = "fuzz.nc"

    def consume():
        check_dataset(ds, where, required=("inertia_matrix", "hydrostatic_stiffness", "excitation_force",
                                           "added_mass", "radiation_damping", "added_mass_inf"),
                      consumer="simulate")
        model = CumminsModel.from_dataset(capytaine_layout(ds))
        assert np.all(np.isfinite(model.inertia)) and np.all(np.isfinite(model.excitation))
        return model

    _clean(consume, where, "dataset")


# --------------------------------------------------------------------------- the command line
_CLI_OPTIONS = ["--draught", "--trim", "--mass", "--lcg", "--vcg", "--rho", "--lpp", "--design-draught",
                "--stations"]
_CLI_VALUE = st.one_of(st.sampled_from(["nan", "inf", "-inf", "0", "-1", "1e300", "abc", "", "2", "10",
                                        "1e6", "4.5e5", "3.5"]),
                       st.floats(-100, 1e7, allow_nan=False).map(lambda v: f"{v:.4g}"))


@given(st.sampled_from(["barge:L=20,B=5,T=2,D=4", "wigley:I", "barge:L=20"]),
       st.lists(st.tuples(st.sampled_from(_CLI_OPTIONS), _CLI_VALUE), max_size=3))
@settings(max_examples=N["cli"], deadline=None, database=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@example("barge:L=20,B=5,T=2,D=4", [("--mass", "1e300"), ("--lcg", "10")])
@example("barge:L=20,B=5,T=2,D=4", [("--draught", "1e300")])
def test_cli_hydrostatics(capsys, hull, options):
    from cli import main

    argv = ["hydrostatics", hull] + [f"{o}={v}" for o, v in options]
    CASES["count"] += 1
    capsys.readouterr()
    try:
        rc = main(argv)
    except SystemExit as exc:  # argparse refuses a value: exit 2 after one error line
        rc = exc.code
    out, err = capsys.readouterr()
    assert rc in (0, 2), (argv, rc, err)
    if rc == 2:
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: "), (argv, err)
        assert "Traceback" not in err
    else:
        assert "nan" not in out.lower() and " inf" not in out.lower(), (argv, out)


def test_campaign_size():
    """Runs last (file order): the campaign above ran at least 10 000 cases."""
    if CASES["count"] < sum(N.values()) // 2:
        pytest.skip("only part of the campaign ran (selected tests)")
    assert CASES["count"] >= 10_000, CASES
