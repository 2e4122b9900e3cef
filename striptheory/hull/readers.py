"""Readers of hull input files: section-contour CSV, offsets-table CSV, hull.toml; and :func:`load_hull`.

Formats (see docs/hull.md for examples)

Section contours (``station,x_m,y_m,z_m``)
    One row per contour point; the rows of one station are contiguous and run from the centre line
    (y = 0) round the port side up to the deck. x from the AP, y >= 0 (port half), z from the baseline.

Offsets table (``x_m,<z_1>,<z_2>,...``)
    The header's first cell is ``x_m``; the other cells are waterline heights z [m above the
    baseline], ascending. Each row is one station: x, then the half-breadth at each waterline. An
    empty cell (or ``-``) means no hull at that waterline (below the counter/keel line, for example);
    the given cells must be contiguous. Each station contour starts at its lowest given waterline;
    if the half-breadth there is positive the section is closed by a flat bottom to the centre line.

Lines starting with ``#`` and blank lines are ignored in both formats.
"""

from __future__ import annotations

import csv
import math
import os
import tomllib
import warnings
from pathlib import Path

import numpy as np

from striptheory.errors import InputError, shown
from striptheory.hull.contour import StationContour, validate_contour
from striptheory.hull.hull import PLAUSIBLE_RHO, Hull
from striptheory.hull.loading import check_loading

MESH_SUFFIXES = (".stl", ".obj", ".ply", ".off", ".glb", ".gltf")


def _rows(path: Path):
    """(line number, fields) of the non-comment, non-blank lines of a CSV file."""
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a text (UTF-8) CSV file") from None
    for lineno, line in enumerate(text.splitlines(), start=1):
        s = line.strip()
        if not s or s.startswith("#"):
            continue
        if '"' in s or "\0" in s:
            fields = next(csv.reader([s]))
        else:  # no quoting: the csv module's split of one line is the split at the commas
            fields = s.split(",")
        yield lineno, [f.strip() for f in fields]


def _open_table(path: Path):
    """``(remaining rows, header line number, header fields)`` of a CSV table; InputError if empty."""
    rows = _rows(path)
    header = next(rows, None)
    if header is None:
        raise InputError(f"{path}: empty file")
    lineno, fields = header
    return rows, lineno, fields


def _number(text: str, path: Path, lineno: int, column: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise InputError(f"{path}:{lineno}: column {column}: '{text}' is not a number") from None
    if not math.isfinite(value):
        raise InputError(f"{path}:{lineno}: column {column}: value is {text} (NaN or infinite)")
    return value


def csv_kind(path: Path) -> str:
    """``"sections"`` or ``"offsets"`` from the header line of a hull CSV file."""
    for lineno, fields in _rows(path):
        head = [f.lower() for f in fields]
        if head[:4] == ["station", "x_m", "y_m", "z_m"]:
            return "sections"
        if head and head[0] in ("x_m", "x"):
            return "offsets"
        raise InputError(
            f"{path}:{lineno}: unknown CSV header {','.join(fields)!r} (expected 'station,x_m,y_m,z_m' "
            "for section contours or 'x_m,<waterline z>,...' for an offsets table)"
        )
    raise InputError(f"{path}: empty file")


def read_sections_csv(path: str | os.PathLike) -> list[StationContour]:
    """Station contours from a section-contours CSV (``station,x_m,y_m,z_m``)."""
    path = Path(path)
    rows, lineno, fields = _open_table(path)
    if [f.lower() for f in fields] != ["station", "x_m", "y_m", "z_m"]:
        raise InputError(f"{path}:{lineno}: header must be 'station,x_m,y_m,z_m', got {','.join(fields)!r}")
    order: list[str] = []
    data: dict[str, dict] = {}
    last = None
    for lineno, fields in rows:
        if len(fields) != 4:
            raise InputError(f"{path}:{lineno}: expected 4 columns (station,x_m,y_m,z_m), got {len(fields)}")
        label = fields[0]
        try:
            x, y, z = float(fields[1]), float(fields[2]), float(fields[3])
            ok = math.isfinite(x) and math.isfinite(y) and math.isfinite(z)
        except ValueError:
            ok = False
        if not ok:  # the first bad column named, by the checking parser
            x, y, z = (_number(f, path, lineno, c)
                       for f, c in zip(fields[1:], ("x_m", "y_m", "z_m"), strict=True))
        if label != last:
            if label in data:
                raise InputError(f"{path}:{lineno}: station {label} appears again after other stations "
                                 "(the rows of a station must be contiguous)")
            data[label] = {"x": x, "y": [], "z": [], "line": lineno}
            order.append(label)
            last = label
        st = data[label]
        if abs(x - st["x"]) > 1e-9 * max(1.0, abs(x)):
            raise InputError(f"{path}:{lineno}: station {label}: x_m = {x:g} differs from {st['x']:g} "
                             f"given on line {st['line']}")
        st["y"].append(y)
        st["z"].append(z)
    if not order:
        raise InputError(f"{path}: no data rows")
    return [
        validate_contour(data[k]["x"], data[k]["y"], data[k]["z"],
                         f"station {k} ({path.name} line {data[k]['line']})", str(path))
        for k in order
    ]


def read_offsets_csv(path: str | os.PathLike) -> list[StationContour]:
    """Station contours from an offsets-table CSV (see the module docstring for the format)."""
    path = Path(path)
    rows, lineno, fields = _open_table(path)
    if not fields or fields[0].lower() not in ("x_m", "x"):
        raise InputError(f"{path}:{lineno}: offsets header must start with 'x_m'")
    if len(fields) < 3:
        raise InputError(f"{path}:{lineno}: an offsets table needs at least 2 waterlines")
    wl = np.array([_number(f, path, lineno, f"header {i + 2}") for i, f in enumerate(fields[1:])])
    if np.any(np.diff(wl) <= 0):
        raise InputError(f"{path}:{lineno}: waterline heights in the header must be strictly ascending")
    stations = []
    for lineno, fields in rows:
        if len(fields) != len(wl) + 1:
            raise InputError(f"{path}:{lineno}: expected {len(wl) + 1} columns "
                             f"(x_m and {len(wl)} waterlines), got {len(fields)}")
        x = _number(fields[0], path, lineno, "x_m")
        present = np.array([f not in ("", "-") for f in fields[1:]])
        label = f"station x={x:g} ({path.name} line {lineno})"
        if not present.any():
            stations.append(StationContour(x, np.zeros(0), np.zeros(0), label))
            continue
        idx = np.flatnonzero(present)
        if np.any(np.diff(idx) != 1):
            raise InputError(f"{path}:{lineno}: half-breadths must be given on contiguous waterlines "
                             "(an empty cell between two given ones)")
        y = np.array([_number(fields[1 + i], path, lineno, f"z={wl[i]:g}") for i in idx])
        z = wl[idx]
        if np.any(y < 0):
            raise InputError(f"{path}:{lineno}: negative half-breadth {y[y < 0][0]:g} (give y >= 0)")
        if y[0] > 0:
            y = np.concatenate([[0.0], y])
            z = np.concatenate([[z[0]], z])
        stations.append(validate_contour(x, y, z, label, str(path)))
    if not stations:
        raise InputError(f"{path}: no data rows")
    return stations


def write_offsets_csv(hull: Hull, path: str | os.PathLike, waterlines, comment: str = "") -> None:
    """Write ``hull`` as an offsets table: half-breadths of every station at the given waterlines.

    The half-breadth at a waterline is the outermost crossing of the station contour with it; cells
    below the lowest contour point are left empty. Written atomically.
    """
    from striptheory.io.atomic import atomic_path

    wl = np.asarray(waterlines, dtype=float)
    lines = [f"# {c}" for c in comment.splitlines()] if comment else []
    lines.append("x_m," + ",".join(f"{z:.6g}" for z in wl))
    for st in hull.station_contours:
        cells = []
        for zw in wl:
            if st.is_empty or zw < st.z_min - 1e-12 or zw > st.z_max + 1e-12:
                cells.append("")
                continue
            y, z = st.y, st.z
            seg = np.flatnonzero((np.minimum(z[:-1], z[1:]) <= zw) & (np.maximum(z[:-1], z[1:]) >= zw))
            ys = []
            for k in seg:
                dz = z[k + 1] - z[k]
                ys.append(y[k] if dz == 0 else y[k] + (zw - z[k]) / dz * (y[k + 1] - y[k]))
            cells.append(f"{max(ys):.6f}")
        lines.append(f"{st.x:.6f}," + ",".join(cells))
    with atomic_path(path) as tmp:
        tmp.write_text("\n".join(lines) + "\n", encoding="utf-8")


# --------------------------------------------------------------------------- hull.toml
#: deepest nesting of tables/arrays accepted in a TOML input (tomllib recurses on nesting)
MAX_TOML_DEPTH = 32


def _depth(value, level: int = 0) -> int:
    if level > MAX_TOML_DEPTH:
        return level
    if isinstance(value, dict):
        return max([_depth(v, level + 1) for v in value.values()], default=level + 1)
    if isinstance(value, list):
        return max([_depth(v, level + 1) for v in value], default=level + 1)
    return level


def read_toml(path: str | os.PathLike, what: str = "file") -> dict:
    """The table of a TOML file; InputError (naming ``path``) if missing, not UTF-8, not TOML or nested
    deeper than ``MAX_TOML_DEPTH``."""
    path = Path(path)
    try:
        text = path.read_bytes().decode("utf-8")
    except FileNotFoundError:
        raise InputError(f"{path}: {what} not found") from None
    except IsADirectoryError:
        raise InputError(f"{path}: is a folder, not a TOML {what}") from None
    except UnicodeDecodeError as exc:
        raise InputError(f"{path}: not a UTF-8 text file (byte {exc.start})") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{path}: invalid TOML ({exc})") from None
    except RecursionError:
        raise InputError(f"{path}: TOML nested deeper than {MAX_TOML_DEPTH} levels") from None
    if _depth(data) > MAX_TOML_DEPTH:
        raise InputError(f"{path}: TOML nested deeper than {MAX_TOML_DEPTH} levels")
    return data


_HULL_KEYS = {"name", "geometry", "lpp", "draught", "rho", "source", "licence", "stations"}


def read_hull_toml(path: str | os.PathLike, *, rho: float | None = None,
                   n_stations: int | None = None) -> Hull:
    """Hull from a hull.toml (``[hull]`` metadata and geometry, optional ``[loading]``)."""
    from striptheory.validators import MAX_STATIONS, as_count

    path = Path(path)
    meta = read_toml(path, what="hull file")
    table = meta.get("hull")
    if not isinstance(table, dict):
        raise InputError(f"{path}: missing [hull] table")
    unknown = set(table) - _HULL_KEYS
    if unknown:
        raise InputError(f"{path}: [hull] has unknown key(s) {', '.join(sorted(unknown))}")
    if "geometry" not in table:
        raise InputError(f"{path}: [hull] misses the key 'geometry'")
    extra = set(meta) - {"hull", "loading"}
    if extra:
        raise InputError(f"{path}: unknown table(s) {', '.join(sorted(extra))}")

    def number(key, required=True):
        if key not in table:
            if required:
                raise InputError(f"{path}: [hull] misses the key '{key}'")
            return None
        v = table[key]
        if isinstance(v, bool) or not isinstance(v, int | float) or not (math.isfinite(v) and v > 0):
            raise InputError(f"{path}: [hull] {key} must be a positive number, got {v!r}")
        return float(v)

    loading = meta.get("loading")
    if loading is not None:
        check_loading(loading, str(path))
    if not isinstance(table["geometry"], str):
        raise InputError(f"{path}: [hull] geometry must be a file name or a generator string, got "
                         f"{table['geometry']!r:.60}")
    for key in ("name", "source", "licence"):
        if key in table and not isinstance(table[key], str):
            raise InputError(f"{path}: [hull] {key} must be a string, got {table[key]!r:.60}")
    geometry = str(table["geometry"])
    hull_rho = rho if rho is not None else number("rho", required=False)
    if n_stations is not None:
        stations_opt = as_count(n_stations, "n_stations", minimum=3, maximum=MAX_STATIONS)
    elif "stations" in table:
        stations_opt = as_count(table["stations"], f"{path}: [hull] stations", minimum=3,
                                maximum=MAX_STATIONS)
    else:
        stations_opt = None
    base = _geometry(geometry, path.parent, rho=hull_rho, n_stations=stations_opt, where=str(path))
    lpp = number("lpp", required=False) or base.lpp
    draught = number("draught", required=False) or base.design_draught
    return Hull(
        name=str(table.get("name", base.name)), lpp=lpp, design_draught=draught,
        stations=base.station_contours, rho=hull_rho if hull_rho is not None else base.rho,
        source=str(table.get("source", base.source)), default_loading=loading,
        licence=str(table.get("licence", base.licence)), origin=str(path),
    )


def _is_generator(spec: str) -> bool:
    return spec.split(":", 1)[0].strip().lower() in ("wigley", "barge") and ":" in spec


def _geometry(spec: str, folder: Path, *, rho, n_stations, where: str) -> Hull:
    from striptheory.hull.generators import parse_generator

    if _is_generator(spec):
        try:
            return parse_generator(spec, rho=rho)
        except InputError as exc:
            raise InputError(f"{where}: geometry {exc}") from None
    if not spec.strip():
        raise InputError(f"{where}: [hull] geometry is empty")
    path = folder / spec
    if not path.exists():
        raise InputError(f"{where}: geometry file '{spec}' not found in {folder}")
    return _load_file(path, rho=rho, n_stations=n_stations)


def _load_file(path: Path, *, rho=None, n_stations=None, lpp=None, draught=None) -> Hull:
    suffix = path.suffix.lower()
    if suffix == ".toml":
        return read_hull_toml(path, rho=rho, n_stations=n_stations)
    if suffix in MESH_SUFFIXES:
        from striptheory.hull.mesh import read_mesh_stations

        stations = read_mesh_stations(path, n_stations=n_stations or 41)
    elif suffix in (".csv", ".txt"):
        stations = read_sections_csv(path) if csv_kind(path) == "sections" else read_offsets_csv(path)
    else:
        raise InputError(f"{path}: unknown hull file type '{suffix}' (use a hull folder, .toml, .csv, "
                         f"{', '.join(MESH_SUFFIXES)} or a generator wigley:.. / barge:..)")
    if all(s.is_empty for s in stations):
        raise InputError(f"{path}: no station cuts the hull (every station is empty)")
    depth = max(s.z_max for s in stations if not s.is_empty)
    x_max = max(float(np.max(s.x)) for s in stations if not s.is_empty)
    note = []
    if lpp is None:
        lpp = x_max
        note.append(f"Lpp not given: taken as the foremost x = {lpp:g} m")
    if draught is None:
        draught = 0.5 * depth
        note.append(f"design draught not given: taken as half the depth = {draught:g} m")
    kwargs = {} if rho is None else {"rho": rho}
    return Hull(name=path.stem, lpp=lpp, design_draught=draught, stations=stations,
                source=f"{path}" + (f" ({'; '.join(note)})" if note else ""), origin=str(path), **kwargs)


def _embedded_or_path(spec) -> Path:
    """``spec`` as a path; when no such file or folder exists and ``spec`` names an embedded hull
    (``series60_cb060`` or ``hulls/series60_cb060``, see :mod:`striptheory.embedded`), its folder."""
    path = Path(spec)
    if not path.exists() and isinstance(spec, str | Path):
        from striptheory.embedded import embedded_hull

        folder = embedded_hull(str(spec))
        if folder is not None:
            return folder
    return path


def load_hull(spec, *, lpp: float | None = None, draught: float | None = None, rho: float | None = None,
              n_stations: int | None = None) -> Hull:
    """Load a hull from a folder with hull.toml, a .toml, a section or offsets CSV, a mesh or a generator.

    Parameters
    ----------
    spec
        A :class:`Hull` (returned as is); a folder containing ``hull.toml``; a ``.toml`` file; a
        ``.csv`` (section contours or offsets table, recognised by the header); the name of an
        embedded hull (``series60_cb060``, used when no such path exists; ``striptheory hulls`` lists
        them); a mesh
        (``.stl/.obj/.ply/...``, cut into ``n_stations`` sections); or a generator string
        ``wigley:I``..``wigley:IV`` or ``barge:L=..,B=..,T=..[,D=..]``.
    lpp, draught, rho
        Override the length between perpendiculars [m], the design draught [m] and the water density
        [kg/m^3]. For a bare CSV or mesh without hull.toml, Lpp defaults to the foremost x of the hull
        (the AP being x = 0) and the design draught to half the depth.
    n_stations
        Number of stations when cutting a mesh (default 41, or ``stations`` in hull.toml).

    A water density outside :data:`striptheory.hull.hull.PLAUSIBLE_RHO` is warned (t/m^3 for kg/m^3?).
    """
    if isinstance(spec, str) and not spec.strip():  # Path("") would be the current folder
        raise InputError(f"hull: empty hull argument {spec!r} (give a hull folder, file or generator string)")
    hull = _load_hull(spec, lpp=lpp, draught=draught, rho=rho, n_stations=n_stations)
    if not PLAUSIBLE_RHO[0] <= hull.rho <= PLAUSIBLE_RHO[1]:
        warnings.warn(f"{hull.origin}: rho = {hull.rho:g} kg/m^3 is not a water density (1000-1030 "
                      "kg/m^3); is it in t/m^3?", stacklevel=2)
    return hull


def _load_hull(spec, *, lpp, draught, rho, n_stations) -> Hull:
    if isinstance(spec, Hull):
        hull = spec
    elif isinstance(spec, str) and _is_generator(spec):
        from striptheory.hull.generators import parse_generator

        hull = parse_generator(spec, rho=rho)
    else:
        path = _embedded_or_path(spec)
        if path.is_dir():
            toml = path / "hull.toml"
            if not toml.exists():
                raise InputError(f"{path}: folder has no hull.toml")
            path = toml
        elif not path.exists():
            raise InputError(f"{shown(spec)}: no such hull file or folder (nor an embedded hull, see "
                             "`striptheory hulls`, nor a generator wigley:.. / barge:..)")
        hull = _load_file(path, rho=rho, n_stations=n_stations, lpp=lpp, draught=draught)
    if ((lpp is None or lpp == hull.lpp) and (draught is None or draught == hull.design_draught)
            and (rho is None or rho == hull.rho)):  # nothing left to override (a CSV or mesh took them)
        return hull
    return Hull(name=hull.name, lpp=hull.lpp if lpp is None else lpp,
                design_draught=hull.design_draught if draught is None else draught,
                stations=hull.station_contours, rho=hull.rho if rho is None else rho, source=hull.source,
                default_loading=hull.default_loading, licence=hull.licence, origin=hull.origin)


def hull_input_files(spec) -> list[Path]:
    """The files that :func:`load_hull` reads for ``spec`` (hull.toml and its geometry file, a CSV or a
    mesh); empty for a generator or a :class:`Hull`. Used to refuse an output written over its input.
    Unreadable or missing files are left to :func:`load_hull` to report."""
    if isinstance(spec, Hull) or (isinstance(spec, str) and _is_generator(spec)):
        return []
    path = _embedded_or_path(spec)
    if path.is_dir():
        path = path / "hull.toml"
    files = [path]
    if path.suffix.lower() == ".toml" and path.is_file():
        try:
            table = read_toml(path).get("hull", {})
            geometry = table.get("geometry") if isinstance(table, dict) else None
        except (OSError, InputError):
            geometry = None
        if isinstance(geometry, str):
            files.append(path.parent / geometry)
    return [f for f in files if f.is_file()]

