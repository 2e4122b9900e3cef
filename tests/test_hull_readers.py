"""Hull readers: formats, hull.toml, generators, and InputError messages naming file/line/station/field."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import trimesh

from striptheory.errors import InputError
from striptheory.hull import load_hull, read_sections_csv, wigley_hull, write_offsets_csv

HULLS = Path(__file__).resolve().parents[1] / "hulls"

GOOD = """station,x_m,y_m,z_m
0,0.0,0.0,0.0
0,0.0,1.0,0.0
0,0.0,1.0,2.0
1,10.0,0.0,0.0
1,10.0,1.0,0.0
1,10.0,1.0,2.0
"""


def write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_sections_csv_box_is_exact(tmp_path):
    hull = load_hull(write(tmp_path, "box.csv", GOOD), lpp=10.0, draught=1.0)
    hs = hull.hydrostatics()
    assert hs.volume == pytest.approx(20.0) and hs.kb == pytest.approx(0.5)
    assert hull.hydrostatics(0.5).volume == pytest.approx(10.0)


@pytest.mark.parametrize("line, bad, expect", [
    (3, "0,0.0,abc,0.0", r"box\.csv:3: column y_m: 'abc' is not a number"),
    (4, "0,0.0,1.0", r"box\.csv:4: expected 4 columns"),
    (5, "1,10.0,nan,0.0", r"box\.csv:5: column y_m: value is nan"),
    (6, "1,11.0,1.0,0.0", r"box\.csv:6: station 1: x_m = 11"),
])
def test_malformed_csv_lines_name_the_line(tmp_path, line, bad, expect):
    lines = GOOD.splitlines()
    lines[line - 1] = bad
    with pytest.raises(InputError, match=expect):
        read_sections_csv(write(tmp_path, "box.csv", "\n".join(lines) + "\n"))


def test_bad_header_and_empty_file(tmp_path):
    with pytest.raises(InputError, match=r"h\.csv:1: unknown CSV header"):
        load_hull(write(tmp_path, "h.csv", "a,b,c\n1,2,3\n"))
    with pytest.raises(InputError, match="empty file"):
        load_hull(write(tmp_path, "e.csv", "# nothing\n"))


def test_contour_off_the_centreline_is_rejected(tmp_path):
    text = GOOD.replace("1,10.0,0.0,0.0", "1,10.0,0.2,0.0")
    with pytest.raises(InputError, match=r"station 1 .*does not start on the centre line"):
        read_sections_csv(write(tmp_path, "c.csv", text))


def test_self_intersecting_contour_is_rejected(tmp_path):
    text = """station,x_m,y_m,z_m
0,0.0,0.0,0.0
0,0.0,1.0,0.0
0,0.0,1.0,1.0
0,0.0,0.5,-0.2
0,0.0,1.5,2.0
1,1.0,0.0,0.0
1,1.0,1.0,0.0
1,1.0,1.0,2.0
"""
    with pytest.raises(InputError, match=r"station 0 \(\S+\.csv line 2\).*self-intersecting"):
        read_sections_csv(write(tmp_path, "s.csv", text))


def test_negative_half_breadth_is_rejected(tmp_path):
    text = GOOD.replace("0,0.0,1.0,2.0", "0,0.0,-1.0,2.0")
    with pytest.raises(InputError, match=r"station 0 .*negative half-breadth"):
        read_sections_csv(write(tmp_path, "n.csv", text))


def test_all_points_above_the_waterline(tmp_path):
    text = GOOD.replace(",0.0\n", ",1.0\n")  # keel and bilge moved up to z = 1
    hull = load_hull(write(tmp_path, "high.csv", text), lpp=10.0, draught=1.5)
    with pytest.raises(InputError, match="all points are above the waterline"):
        hull.hydrostatics(0.5)


@pytest.mark.parametrize("draught", [0.0, -1.0, float("nan")])
def test_non_positive_draught(draught):
    hull = load_hull("barge:L=10,B=2,T=1")
    with pytest.raises(InputError, match="draught must be positive"):
        hull.hydrostatics(draught)
    with pytest.raises(InputError, match="draught must be positive"):
        hull.underwater_sections(draught)


def test_draught_above_the_deck():
    with pytest.raises(InputError, match="below the waterline"):
        load_hull("barge:L=10,B=2,T=1,D=1.5").hydrostatics(2.0)


def test_mesh_not_watertight_and_unreadable(tmp_path):
    box = trimesh.creation.box(extents=[10, 2, 2])
    box.apply_translation([5, 0, 1])
    open_box = trimesh.Trimesh(box.vertices, box.faces[:-1], process=False)
    p = tmp_path / "open.stl"
    open_box.export(p)
    with pytest.raises(InputError, match=r"open\.stl: mesh is not watertight"):
        load_hull(p)
    bad = tmp_path / "garbage.stl"
    bad.write_bytes(b"\x00\x01 definitely not a mesh")
    with pytest.raises(InputError, match=r"garbage\.stl: cannot read mesh"):
        load_hull(bad)


def test_mesh_box_sections_are_exact(tmp_path):
    box = trimesh.creation.box(extents=[10, 2, 2])
    box.apply_translation([5, 0, 1])
    p = tmp_path / "box.stl"
    box.export(p)
    hull = load_hull(p, lpp=10.0, draught=1.0, n_stations=11)
    hs = hull.hydrostatics()
    # Exact box values (10 x 2 m, draught 1 m): the flat ends are kept as transoms (end stations cut
    # just inside the mesh), so volume and wetted surface are those of the box.
    assert hs.volume == pytest.approx(20.0, rel=1e-3)
    assert hs.wetted_surface == pytest.approx(10 * 2 + 2 * 10 * 1 + 2 * 2 * 1, rel=1e-3)
    assert hs.bmt == pytest.approx(4 / 12, rel=2e-3)
    assert hull.has_transom()
    secs = hull.underwater_sections()
    x, sec = secs[len(secs) // 2]
    assert sec.area == pytest.approx(2.0) and sec.half_breadth == pytest.approx(1.0)


def test_unknown_inputs():
    with pytest.raises(InputError, match="no such hull file"):
        load_hull("does/not/exist.csv")
    with pytest.raises(InputError, match="unknown Wigley model"):
        load_hull("wigley:V")
    with pytest.raises(InputError, match="barge needs L=, B= and T="):
        load_hull("barge:L=10,B=2")
    with pytest.raises(InputError, match="parameter B = 'x' is not a number"):
        load_hull("barge:L=10,B=x,T=1")
    # dimensions out of all proportion (found by benchmarks/fuzz_campaign.py: B = 1e-300 m was refused
    # only later, as a zero-area station, naming nothing of the generator)
    with pytest.raises(InputError, match=r"barge:L=20,B=1e-300.*B = 1e-300 m is out of proportion"):
        load_hull("barge:L=20,B=1e-300,T=2,D=4")
    with pytest.raises(InputError, match=r"T = 1e\+09 m is out of proportion"):
        load_hull("barge:L=1e-3,B=1e-3,T=1e9,D=2e9")
    with pytest.raises(InputError, match=r"D \(default 2 T\) = 1\.4e\+06 m is out of proportion"):
        load_hull("barge:L=1,B=1,T=7e5")  # the default depth is named as such
    assert load_hull("barge:L=300,B=0.01,T=0.005").lpp == 300.0  # a long thin barge is fine


def test_hull_toml_reading_and_errors(tmp_path):
    hull = load_hull(HULLS / "series60_cb060")
    assert hull.lpp == 25.5 and hull.design_draught == 1.356822 and hull.rho == 1025.0
    assert hull.default_loading["mass"] == "displacement"
    loading = hull.resolved_loading()
    assert loading["mass"] == pytest.approx(hull.hydrostatics().displacement)
    s175 = load_hull(HULLS / "s175")
    assert s175.default_loading["radii_of_gyration"] == [8.331, 42.0, 42.0]
    for m in ("I", "II", "III", "IV"):
        w = load_hull(HULLS / f"wigley_{m}")
        assert w.rho == 1000.0 and w.default_loading["cog"][0] == 1.5
        assert w.default_loading["radii_of_gyration"][1] == pytest.approx(0.25 * w.lpp)
        assert w.hydrostatics().kmt > w.default_loading["cog"][2]  # the chosen KG is stable

    (tmp_path / "hull.toml").write_text('[hull]\nname = "x"\nlpp = 10\n')
    with pytest.raises(InputError, match=r"hull\.toml: \[hull\] misses the key 'geometry'"):
        load_hull(tmp_path)
    (tmp_path / "hull.toml").write_text('[hull]\ngeometry = "barge:L=10,B=2,T=1"\n[loading]\nmass = -3\n'
                                        'cog = [5, 0, 1]\nradii_of_gyration = [1, 2, 2]\n')
    with pytest.raises(InputError, match=r"\[loading\] mass must be a positive number"):
        load_hull(tmp_path)
    # a default [loading] the hull cannot carry: the error names the hull's file, not only its name
    # (found by benchmarks/fuzz_campaign.py with a mutated name)
    (tmp_path / "hull.toml").write_text('[hull]\nname = "Series -1"\ngeometry = "barge:L=10,B=2,T=1"\n'
                                        '[loading]\nmass = "displacement"\ncog = [5, 1e5, 1]\n'
                                        'radii_of_gyration = [1, 2, 2]\n')
    from striptheory.api import compute_rao

    with pytest.raises(InputError, match=r"hull\.toml: \[loading\]: cog y = 100000 m is outside the hull"):
        compute_rao(load_hull(tmp_path), None, omega=[1.0], wave_direction=[np.pi], forward_speed=[0.0])
    (tmp_path / "hull.toml").write_text('[hull]\ngeometry = "missing.csv"\n')
    with pytest.raises(InputError, match="geometry file 'missing.csv' not found"):
        load_hull(tmp_path)
    (tmp_path / "hull.toml").write_text('[hull\n')
    with pytest.raises(InputError, match="invalid TOML"):
        load_hull(tmp_path)


def test_offsets_table_round_trip_and_example(tmp_path):
    # The shipped example: Wigley III offsets (17 waterlines to d): volume close to the formula's.
    ex = load_hull(HULLS / "wigley_III" / "offsets.csv", lpp=3.0, draught=0.1875)
    ref = wigley_hull("III").hydrostatics()
    hs = ex.hydrostatics()
    assert abs(hs.volume / ref.volume - 1) < 3e-3
    assert abs(hs.bmt / ref.bmt - 1) < 3e-3
    # Barge offsets: flat bottom closed to the centre line; exact.
    p = write(tmp_path, "o.csv", "x_m,0,1,3\n0,2,2,2\n5,2,2,2\n10,2,2,2\n")
    b = load_hull(p, lpp=10.0, draught=1.5).hydrostatics()
    assert b.volume == pytest.approx(10 * 4 * 1.5) and b.bmt == pytest.approx(16 / (12 * 1.5))
    # Writer -> reader round trip keeps the half-breadths at the waterlines.
    out = tmp_path / "w.csv"
    write_offsets_csv(load_hull("barge:L=10,B=4,T=1"), out, [0.0, 1.0, 2.0])
    assert load_hull(out, lpp=10, draught=1).hydrostatics().volume == pytest.approx(40.0)


def test_offsets_errors(tmp_path):
    with pytest.raises(InputError, match=r"o\.csv:3: expected 4 columns"):
        load_hull(write(tmp_path, "o.csv", "x_m,0,1,3\n0,2,2,2\n5,2,2\n"))
    with pytest.raises(InputError, match=r"o\.csv:2: column z=1: 'q' is not a number"):
        load_hull(write(tmp_path, "o.csv", "x_m,0,1,3\n0,2,q,2\n"))
    with pytest.raises(InputError, match=r"o\.csv:2: half-breadths must be given on contiguous"):
        load_hull(write(tmp_path, "o.csv", "x_m,0,1,3\n0,2,,2\n5,2,2,2\n"))
    with pytest.raises(InputError, match=r"o\.csv:1: waterline heights .* ascending"):
        load_hull(write(tmp_path, "o.csv", "x_m,0,3,1\n0,2,2,2\n"))


def test_wigley_contour_points_lie_on_the_formula():
    hull = wigley_hull("I", n_stations=11)
    L, B, d = 3.0, 0.3, 0.1875
    for st in hull.station_contours:
        xi = 2 * st.x / L - 1
        below = st.z <= d
        zeta = st.z[below] / d - 1
        eta = (1 - zeta**2) * (1 - xi**2) * (1 + 0.2 * xi**2) + zeta**2 * (1 - zeta**8) * (1 - xi**2) ** 4
        np.testing.assert_allclose(st.y[below], 0.5 * B * eta, atol=1e-12)


def test_an_override_given_to_a_csv_is_warned_once(recwarn):
    """lpp/draught given for a bare CSV are applied by the reader itself; the hull is not rebuilt,
    so each unit-slip warning appears once (it used to appear twice)."""
    csv = HULLS / "s175" / "sections.csv"
    hull = load_hull(csv, lpp=3000.0, draught=9.5)
    assert hull.lpp == 3000.0 and hull.design_draught == 9.5
    messages = [str(w.message) for w in recwarn.list]
    assert any("3000" in m for m in messages)
    assert len(messages) == len(set(messages))
