"""`spectrum`, `realise`, `rao` and vessels against `liftsim spectrum`,
`realise` and `rao`: the same numbers, and every bad-input case of
cli_waves.rs raising `liftsim.InputError` naming the Python keyword."""

import csv
import io
import math

import numpy as np
import pytest

import liftsim


def cli_csv(cli, *args):
    p = cli(*args)
    assert p.returncode == 0, p.stderr
    rows = list(csv.reader(io.StringIO(p.stdout)))
    return rows[0], rows[1:]


def test_spectrum_equals_the_cli(cli):
    header, rows = cli_csv(cli, "spectrum", "--kind", "jonswap", "--hs", "2.5", "--tp", "8", "--n", "50")
    s = liftsim.spectrum("jonswap", hs_m=2.5, tp_s=8.0, n=50)
    assert list(s.columns) == header
    for j, name in enumerate(header):
        assert np.array_equal(np.asarray(s[name]), [float(r[j]) for r in rows]), name


def test_realise_equals_the_cli(cli):
    p = cli("realise", "--kind", "pierson-moskowitz", "--hs", "2", "--tp", "8", "--components", "50",
            "--duration-s", "10", "--dt-s", "0.1", "--seed", "3", "--depth", "30")
    assert p.returncode == 0, p.stderr
    rows = list(csv.reader(io.StringIO(p.stdout)))[1:]
    r = liftsim.realise("pierson-moskowitz", hs_m=2.0, tp_s=8.0, components=50, duration_s=10.0,
                        dt_s=0.1, seed=3, depth_m=30.0)
    assert np.array_equal(r.t_s, [float(x[0]) for x in rows])
    assert np.array_equal(r.elevation_up_m, [float(x[1]) for x in rows])
    assert f"{r.hm0_m:.4f} m over {len(rows)} samples" in p.stderr
    assert r.hs_m == 2.0


SPECTRUM_BAD = [
    (dict(hs_m=-1, tp_s=8), "hs_m"), (dict(hs_m=0, tp_s=8), "hs_m"),
    (dict(hs_m=float("nan"), tp_s=8), "hs_m"), (dict(hs_m=float("inf"), tp_s=8), "hs_m"),
    (dict(hs_m=2, tp_s=-8), "tp_s"), (dict(hs_m=2, tp_s=0), "tp_s"),
    (dict(hs_m=2, tp_s=float("nan")), "tp_s"), (dict(hs_m=2, wp_rad_s=-0.5), "wp_rad_s"),
    (dict(hs_m=2, tp_s=8, gamma=0), "gamma"), (dict(hs_m=2, tp_s=8, gamma=-3), "gamma"),
    (dict(hs_m=2, tp_s=8, gamma=float("inf")), "gamma"), (dict(hs_m=2, tp_s=8, n=0), "n"),
    (dict(hs_m=2, tp_s=8, n=-4), "n"),
    (dict(hs_m=2, tp_s=8, omega_min_rad_s=1, omega_max_rad_s=1), "omega_max_rad_s"),
    (dict(hs_m=2, tp_s=8, omega_min_rad_s=2, omega_max_rad_s=1), "omega_max_rad_s"),
    (dict(hs_m=2, tp_s=8, omega_min_rad_s=-1), "omega_min_rad_s"),
    (dict(hs_m=2), "tp_s"), (dict(hs_m=2, tp_s=8, wp_rad_s=0.7), "wp_rad_s"),
]


@pytest.mark.parametrize("kw, name", SPECTRUM_BAD)
def test_bad_spectrum_arguments_name_the_keyword(kw, name):
    with pytest.raises(liftsim.InputError) as info:
        liftsim.spectrum("jonswap", **kw)
    msg = str(info.value)
    assert name in msg and "panicked" not in msg, msg
    assert "\n" not in msg


def test_bad_kind_and_gamma_without_jonswap():
    with pytest.raises(liftsim.InputError, match="gamma"):
        liftsim.spectrum("pierson-moskowitz", hs_m=2, tp_s=8, gamma=3)
    with pytest.raises(liftsim.InputError, match="kind"):
        liftsim.spectrum("bretschneider", hs_m=2, tp_s=8)


OK = dict(components=50, duration_s=10.0, dt_s=0.1)
REALISE_BAD = [
    ("components", 0), ("components", -3), ("duration_s", 0), ("duration_s", -5),
    ("duration_s", float("nan")), ("dt_s", 0), ("dt_s", float("inf")), ("dt_s", 1e-12),
    ("depth_m", 0), ("depth_m", -20), ("omega_max_rad_s", 0.1), ("omega_max_rad_s", 1e300),
]


@pytest.mark.parametrize("key, value", REALISE_BAD)
def test_bad_realise_arguments_name_the_keyword(key, value):
    kw = dict(OK)
    kw[key] = value
    with pytest.raises(liftsim.InputError) as info:
        liftsim.realise("pierson-moskowitz", hs_m=2.0, tp_s=8.0, **kw)
    assert key in str(info.value), str(info.value)


def test_rao_equals_the_cli(cli, root):
    f = root / "data" / "vessels" / "construction_vessel.json"
    header, rows = cli_csv(cli, "rao", f, "--heading", "135", "--point=-5,20,-25")
    r = liftsim.rao(f, heading_deg=135.0, point_m=(-5, 20, -25))
    assert np.array_equal(r["omega_rad_s"], [float(x[0]) for x in rows])
    for dof in ["surge", "sway", "heave", "roll", "pitch", "yaw", "point_up"]:
        re = [float(x[header.index(f"{dof}_re")]) for x in rows]
        im = [float(x[header.index(f"{dof}_im")]) for x in rows]
        assert np.array_equal(r[dof].real, re) and np.array_equal(r[dof].imag, im), dof
    assert r["units"]["roll"] == "rad/m" and r["units"]["heave"] == "m/m"
    # At given frequencies: `liftsim rao --omega W` for each.
    header, rows = cli_csv(cli, "rao", f, "--omega", "0.7", "--heading", "135")
    one = liftsim.rao(f, omega_rad_s=[0.7, 0.9], heading_deg=135.0)
    heave = next(x for x in rows if x[0] == "heave")
    assert one["heave"][0] == complex(float(heave[4]), float(heave[5]))
    assert one["heave"].shape == (2,)


def test_rao_errors(root):
    with pytest.raises(liftsim.InputError, match="omega_rad_s"):
        liftsim.rao(root / "data" / "vessels" / "construction_vessel.json", omega_rad_s=-1.0)
    with pytest.raises(liftsim.InputError, match="missing.json"):
        liftsim.rao(root / "missing.json")
    with pytest.raises(liftsim.InputError, match="ulen"):
        liftsim.Vessel.from_file(root / "data" / "vessels" / "construction_vessel.4", ulen_m=-2)


CAPYTAINE = "crates/vessel-rao/tests/data/capytaine/small_barge_rao_classic.nc"


def test_a_vessel_from_a_capytaine_dataset_in_memory(root):
    xr = pytest.importorskip("xarray")
    pytest.importorskip("scipy")
    path = root / CAPYTAINE
    from_file = liftsim.rao(path, heading_deg=180.0)
    ds = xr.open_dataset(path, engine="scipy")
    # As saved (complex split along `complex`) and as Capytaine holds it
    # in memory (complex values).
    v = liftsim.Vessel.from_capytaine(ds)
    assert "in memory" in v.format
    split = liftsim.rao(v, heading_deg=180.0)
    cplx = ds.copy()
    for name in list(cplx.data_vars):
        if "complex" in cplx[name].dims:
            cplx[name] = cplx[name].sel(complex="re") + 1j * cplx[name].sel(complex="im")
    cplx = cplx.drop_vars("complex")
    joined = liftsim.rao(liftsim.Vessel.from_capytaine(cplx), heading_deg=180.0)
    for dof in ["surge", "heave", "pitch"]:
        assert np.array_equal(split[dof], from_file[dof]), dof
        assert np.array_equal(joined[dof], from_file[dof]), dof
    with pytest.raises(liftsim.InputError, match="RAO|excitation"):
        liftsim.Vessel.from_capytaine(ds[["omega"]] if "omega" in ds else ds.drop_vars(list(ds.data_vars)))
