"""Controllers written in Python: the `heave` law in Python reproduces the
Rust `heave` run's summary; the measurements and the context a
controller sees; exceptions and malformed commands stop the run with the
Python error."""

import math
import traceback

import pytest

import liftsim

HEAVE = {"control.mode": "heave"}


class Heave:
    """The `heave` law of crate control (law.rs, `Mode::Heave`) with the
    stock winch reference passed through (no limits): pay out the tip's
    motion relative to its height with the vessel at rest; the acceleration
    feed-forward is the backward difference of the rate."""

    def __init__(self):
        self.tip_ref_m = None
        self.v_prev = None
        self.dt_s = None
        self.calls = 0

    def start(self, context):
        self.context = context
        self.dt_s = context["dt_s"]
        self.tip_ref_m = context["tip_rest_up_m"]

    def step(self, t_s, m):
        self.calls += 1
        p = m["operator_payout_m"] + (m["tip_up_m"] - self.tip_ref_m)
        v = m["operator_payout_rate_m_s"] + m["tip_rate_up_m_s"]
        a = 0.0 if self.v_prev is None else (v - self.v_prev) / self.dt_s
        self.v_prev = v
        return {"payout_ref_m": p, "payout_rate_ref_m_s": v, "payout_accel_ref_m_s2": a}


def numbers(d, prefix=""):
    """The numeric leaves of a JSON object, by dotted path."""
    out = {}
    for k, v in d.items():
        if isinstance(v, dict):
            out.update(numbers(v, f"{prefix}{k}."))
        elif isinstance(v, (int, float)) and not isinstance(v, bool):
            out[prefix + k] = float(v)
    return out


def max_relative_difference(a, b, skip=("wall_seconds", "realtime_factor")):
    worst = (0.0, "")
    for k in a:
        if k in skip:
            continue
        x, y = a[k], b[k]
        if math.isnan(x) and math.isnan(y):
            continue
        d = abs(x - y) / max(abs(x), abs(y), 1e-300) if x != y else 0.0
        worst = max(worst, (d, k))
    return worst


def test_a_python_heave_law_reproduces_the_rust_heave_run():
    rust = liftsim.run("thesis-ss5", set=HEAVE, progress=False)
    ctl = Heave()
    py = liftsim.run("thesis-ss5", set=HEAVE, controller=ctl, progress=False)
    steps = ctl.context["steps"]
    assert ctl.calls == steps + 1 or ctl.calls == steps
    assert ctl.context["mode"] == "heave"
    a, b = numbers(rust.summary), numbers(py.summary)
    assert a.keys() == b.keys()
    worst, key = max_relative_difference(a, b)
    print(f"heave parity: max relative difference {worst:.3e} ({key})")
    assert worst <= 1e-9, key


def test_measurements_hold_every_documented_field():
    seen = {}

    class Record:
        def step(self, t_s, m):
            if not seen:
                seen.update(m)
            return {"payout_ref_m": m["operator_payout_m"], "payout_rate_ref_m_s": m["operator_payout_rate_m_s"]}

    liftsim.run("thesis-ss5", set={"simulation.duration_s": 1.0}, controller=Record(), progress=False)
    for name in [
        "tip_up_m", "tip_rate_up_m_s", "tip_accel_up_m_s2", "vessel_heave_up_m",
        "vessel_heave_rate_up_m_s", "wave_up_m", "wave_rate_up_m_s", "payload_depth_m",
        "payload_clearance_m", "payload_above_deck_m", "tension_n", "payout_m",
        "payout_rate_m_s", "deck_up_m", "deck_rate_up_m_s", "wire_angle_x_rad",
        "wire_angle_y_rad", "wire_angle_rate_x_rad_s", "wire_angle_rate_y_rad_s",
        "hanging_length_m", "operator_payout_m", "operator_payout_rate_m_s",
        "operator_clearance_m",
    ]:
        assert name in seen, name
    assert seen["tension_n"] > 1e5  # the 21 t sphere hangs on the wire


def test_an_exception_in_step_stops_the_run_with_its_traceback():
    class Failing:
        def step(self, t_s, m):
            if t_s > 0.5:
                return self.broken_law(t_s)
            return {"payout_ref_m": m["operator_payout_m"], "payout_rate_ref_m_s": 0.0}

        def broken_law(self, t_s):
            raise ZeroDivisionError(f"law failed at {t_s}")

    with pytest.raises(ZeroDivisionError, match="law failed") as info:
        liftsim.run("thesis-ss5", controller=Failing(), progress=False)
    tb = "".join(traceback.format_tb(info.value.__traceback__))
    assert "broken_law" in tb


@pytest.mark.parametrize(
    "ret, error, needle",
    [
        (None, TypeError, "not a dict"),
        ({"payout_ref_m": 0.0}, KeyError, "payout_rate_ref_m_s"),
        ({"payout_ref_m": 0.0, "payout_rate_ref_m_s": 0.0, "speed": 1.0}, KeyError, "unknown command"),
        ({"payout_ref_m": "up", "payout_rate_ref_m_s": 0.0}, TypeError, "not a number"),
        ({"payout_ref_m": float("nan"), "payout_rate_ref_m_s": 0.0}, ValueError, "not finite"),
    ],
)
def test_malformed_commands_stop_the_run(ret, error, needle):
    class Bad:
        def step(self, t_s, m):
            return ret

    with pytest.raises(error, match=needle):
        liftsim.run("thesis-ss5", controller=Bad(), progress=False)


def test_an_object_without_step_is_refused():
    with pytest.raises(TypeError, match="step"):
        liftsim.run("thesis-ss5", controller=object(), progress=False)
