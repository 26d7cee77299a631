"""`liftsim.modes` against `liftsim modes --json`: the same report for the
bundled deep-water scenario (every number equal), and for its crown-mounted
passive compensator (its stroke and stiffness per row); the elastic rod with an
end mass (crates/cli/tests/it/cli_modes.rs): its first vertical period
grows with the length and matches the exact rod; and every bad-input case
of cli_modes.rs, with more bad lengths, scenarios, overrides and a lift
the modes refuse, raising
`liftsim.ScenarioError` with the CLI's message (`--lengths-m` named as
the keyword `lengths_m`)."""

import json
import math

import numpy as np
import pytest

import liftsim

DEEP = "deep-template"


def cli_modes(cli, *args):
    p = cli("modes", *args, "--json")
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)


def set_args(sets):
    return [a for s in sets for a in ("--set", s)]


def test_modes_equals_the_cli_json_for_the_deep_scenario(cli):
    want = cli_modes(cli, DEEP)
    got = liftsim.modes(DEEP)
    assert got == want
    assert [m["length_m"] for m in got["modes"]] == [100.0, 500.0, 1000.0, 2000.0, 3000.0]
    for key in ["ea_n", "mass_per_length_kg_m", "payload_mass_kg", "payload_added_mass_kg",
                "peak_period_s", "modes", "resonant_length_m", "resonant_depth_m"]:
        assert key in got, key
    row = got["modes"][0]
    assert isinstance(row["vertical_periods_s"], list)
    assert isinstance(row["pendulum_periods_s"], list)


def test_modes_with_a_compensator_equals_the_cli_json(cli):
    """deep-template-passive: the crown-mounted compensator in series with
    the wire, its stroke and stiffness in each row."""
    name = "deep-template-passive"
    want = cli_modes(cli, name, "--lengths-m", "100,1500")
    got = liftsim.modes(name, lengths_m=[100, 1500])
    assert got == want
    shallow, deep = got["modes"]
    for row in (shallow, deep):
        assert "compensator_stroke_m" in row and "compensator_stiffness_n_m" in row
    # On its lower stop at 100 m (the wire's period), off it at 1500 m: the
    # gas in series with the wire, longer than Tp; no resonant depth.
    assert shallow["compensator_stroke_m"] < 0.0
    assert shallow["vertical_periods_s"][0] < got["peak_period_s"]
    assert deep["vertical_periods_s"][0] > 2.0 * got["peak_period_s"]
    assert got["resonant_length_m"] is None
    assert "compensator_stroke_m" not in liftsim.modes(DEEP, lengths_m=1500)["modes"][0]


def test_lengths_and_set_as_the_cli_takes_them(cli):
    sets = ["wire.segments=40", "sea.tp_s=9.5"]
    want = cli_modes(cli, DEEP, "--lengths-m", "250,1250.5", *set_args(sets))
    assert liftsim.modes(DEEP, set=sets, lengths_m=[250, 1250.5]) == want
    assert liftsim.modes(DEEP, set={"wire.segments": 40, "sea.tp_s": 9.5},
                         lengths_m=np.array([250.0, 1250.5])) == want
    one = cli_modes(cli, DEEP, "--lengths-m", "750")
    assert liftsim.modes(DEEP, lengths_m=750.0) == one
    # A path and a dict give the bundled name's report.
    path = liftsim.data_dir() / "scenarios" / f"{DEEP}.toml"
    assert liftsim.modes(path, lengths_m=(750,)) == one
    import tomllib

    d = tomllib.loads(path.read_text())
    d["vessel"]["rao_file"] = str((path.parent / d["vessel"]["rao_file"]).resolve())
    assert liftsim.modes(d, lengths_m=[750]) == one


def rod_sets():
    """The rod of cli_modes.rs: E A = 3e8 N on the deep lift's 96 mm wire,
    25 kg/m, a 100 t payload without added mass, a 5000 m deep sea."""
    area = math.pi / 4.0 * 0.096 * 0.096
    return {
        "wire.e_pa": 3.0e8 / area,
        "wire.mass_per_length_kg_m": 25.0,
        "wire.length_at_surface_m": 22.0,
        "payload.mass_kg": 1e5,
        "payload.heave_added_mass_kg": 0.0,
        "sea.depth_m": 5000.0,
    }


def first_root(r):
    """The first root of x tan x = r on (0, pi/2), by bisection."""
    a, b = 1e-12, math.pi / 2 - 1e-12
    for _ in range(200):
        m = 0.5 * (a + b)
        if m * math.tan(m) > r:
            b = m
        else:
            a = m
    return 0.5 * (a + b)


def test_the_rod_first_vertical_period_grows_with_length():
    lengths = [250.0, 500.0, 1000.0, 2000.0, 3000.0, 4000.0]
    r = liftsim.modes(DEEP, set=rod_sets(), lengths_m=lengths)
    assert abs(r["ea_n"] - 3.0e8) < 1.0
    assert r["payload_added_mass_kg"] == 0.0
    t1 = [m["vertical_periods_s"][0] for m in r["modes"]]
    assert all(b > a for a, b in zip(t1, t1[1:])), t1
    # Against the exact rod with an end mass, kL tan kL = m L / M, at the
    # default segment count (cli.modes.rod_first_period: 5e-3).
    ea, mu, mass = 3.0e8, 25.0, 1.0e5
    c = math.sqrt(ea / mu)
    for m in r["modes"]:
        length = m["length_m"]
        exact = 2 * math.pi * length / (first_root(mu * length / mass) * c)
        assert abs(m["vertical_periods_s"][0] - exact) / exact < 5e-3, (length, exact)
        assert m["pendulum_periods_s"][0] > m["vertical_periods_s"][0]
    # Tp = 8 s is crossed between 3000 and 4000 m.
    assert 3000.0 < r["resonant_length_m"] < 4000.0
    assert r["resonant_depth_m"] > r["resonant_length_m"] - 25.0


def lengths_keyword(message):
    """The CLI's message of a bad `--lengths-m`, as Python names it."""
    return message.replace("argument --lengths-m:", "argument lengths_m:")


# (case, --lengths-m, lengths_m, needles); `bad_input_exits_2_with_one_line`
# of cli_modes.rs is the first.
BAD_LENGTHS = [
    ("negative", "500,-5", [500.0, -5.0], ["lengths_m", "-5", "(0, 10000]"]),
    ("zero", "0", [0.0], ["lengths_m = 0", "(0, 10000]"]),
    ("nan", "500,nan", [500.0, float("nan")], ["lengths_m = nan", "finite"]),
    ("infinite", "inf", [float("inf")], ["lengths_m = inf", "finite"]),
    ("longer_than_allowed", "10000.5", [10000.5], ["lengths_m = 10000.5", "(0, 10000]"]),
]


@pytest.mark.parametrize("name, flag, lengths, needles", BAD_LENGTHS, ids=[c[0] for c in BAD_LENGTHS])
def test_bad_lengths_are_refused_as_the_cli_does(same_error, name, flag, lengths, needles):
    same_error(["modes", DEEP, "--lengths-m", flag], lambda: liftsim.modes(DEEP, lengths_m=lengths),
               needles, python_names=lengths_keyword)
    # Checked before the scenario is read, as the CLI does.
    same_error(["modes", "no-such-scenario", "--lengths-m", flag],
               lambda: liftsim.modes("no-such-scenario", lengths_m=lengths), needles,
               python_names=lengths_keyword)


def test_lengths_the_cli_cannot_be_given():
    # The CLI's empty --lengths-m is its default; an empty list is refused.
    with pytest.raises(liftsim.ScenarioError) as info:
        liftsim.modes(DEEP, lengths_m=[])
    assert str(info.value) == "argument lengths_m: invalid lengths_m = []: at least one length, m"
    for bad in ["500", ["500", "x"], [[500.0]], {"a": 1}]:
        with pytest.raises(liftsim.ScenarioError, match="argument lengths_m: expected a number or a sequence"):
            liftsim.modes(DEEP, lengths_m=bad)


def test_a_bad_segment_count_in_the_file_is_refused(tmp_path, root, same_error):
    # The second case of cli_modes.rs's bad_input_exits_2_with_one_line.
    data = root / "data"
    text = ((data / "scenarios" / f"{DEEP}.toml").read_text()
            .replace("../vessels/construction_vessel.json", str(data / "vessels" / "construction_vessel.json"))
            .replace("mass_per_length_kg_m = 40.0", "mass_per_length_kg_m = 40.0\nsegments = 0"))
    p = tmp_path / "bad.toml"
    p.write_text(text)
    same_error(["modes", p], lambda: liftsim.modes(p),
               ["bad.toml", "wire.segments", "0", "[1, 1000]"])


# (case, --set list, needles)
BAD_SETS = [
    ("set_segments_zero", ["wire.segments=0"], ["(--set)", "wire.segments = 0", "[1, 1000]"]),
    ("set_out_of_range", ["sea.hs_m=-1"], ["(--set)", "sea.hs_m = -1", "(0, 30]"]),
    ("set_unknown_field", ["nope=1"], ["(--set)", "nope = 1", "unknown field"]),
    ("set_without_value", ["wire.segments"], ["--set wire.segments", "key.path=value"]),
]


@pytest.mark.parametrize("name, sets, needles", BAD_SETS, ids=[c[0] for c in BAD_SETS])
def test_bad_overrides_are_refused_as_the_cli_does(same_error, name, sets, needles):
    same_error(["modes", DEEP, *set_args(sets)],
               lambda: liftsim.modes(DEEP, set=sets), needles)


def test_bad_scenarios_are_refused_as_the_cli_does(tmp_path, same_error):
    same_error(["modes", "no-such-scenario"], lambda: liftsim.modes("no-such-scenario"),
               ["no-such-scenario", "deep-template"])
    nope = tmp_path / "nope.toml"
    same_error(["modes", nope], lambda: liftsim.modes(nope), ["nope.toml", "cannot read"])
    bad = tmp_path / "bad.toml"
    bad.write_text("[sea]\nhs_m = = 3\n")
    same_error(["modes", bad], lambda: liftsim.modes(bad), ["bad.toml:2:8:", "not valid TOML"])
    with pytest.raises(liftsim.ScenarioError, match="bundled name, a path or a dict"):
        liftsim.modes(42)


def test_a_lift_without_modes_is_refused_as_the_cli_does(same_error):
    # A valid scenario whose payload would float submerged: the modes
    # refuse it, naming the payload's mass and the water it displaces.
    same_error(["modes", "v2v-ss4", "--lengths-m", "50"],
               lambda: liftsim.modes("v2v-ss4", lengths_m=[50.0]),
               ["payload.mass_kg = 10000", "24600 kg", "would float"])
