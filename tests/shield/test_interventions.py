import numpy as np
from shield_helpers import FixedNavigator

from assure.evaluation.metrics import summarize
from assure.evaluation.runner import EvalResult, evaluate_config, run_batch
from assure.navigators.registry import make_navigator
from assure.shield import ShieldedNavigator, make_shielded
from assure.shield.interventions import InterventionLog
from assure.world.batch import LayoutBatch
from assure.world.layout import Layout

_WALL = [[x, 1] for x in range(5)]


def _corridor_run():
    # A corridor one cell high (a grid side of 1 is refused, so the row above is walled):
    # "always north" is always blocked; the shield flies east instead.
    short = Layout.create([5, 2], _WALL, (0, 0), (1, 0))
    long = Layout.create([5, 2], _WALL, (0, 0), (4, 0))
    nav = ShieldedNavigator(FixedNavigator([1.0, 0, 0, 0]), log_events=True)
    return run_batch(nav, LayoutBatch.from_layouts([short, long]), deterministic=True)


def test_log_counts_overrides_per_episode_and_stops_when_the_episode_ends():
    cols = _corridor_run()
    assert cols["outcome"].tolist() == ["success", "success"]
    # Without the running-episode mask the short episode would count 4 overrides.
    assert cols["interventions"].tolist() == [1, 4]
    events = cols["intervention_log"][1]
    assert [e["cell"] for e in events] == [[0, 0], [1, 0], [2, 0], [3, 0]]
    assert {e["proposed"] for e in events} == {"N"} and {e["chosen"] for e in events} == {"E"}
    assert [e["step"] for e in events] == [0, 1, 2, 3]


def test_summary_aggregates_interventions_and_fallback():
    out = summarize(EvalResult("x", True, _corridor_run()))
    assert out["interventions"] == 5 and out["intervention_rate"] == 1.0
    assert out["episodes_with_interventions"] == 2 and out["intervention_episode_rate"] == 1.0
    rta = evaluate_config(make_shielded(make_navigator("heuristic"), "mask+rta"), 16, 64, 40, 2)
    s = summarize(rta)
    assert s["fallback_steps"] == int(rta.columns["fallback_steps"].sum()) > 0
    assert s["fallback_share"] == s["fallback_steps"] / rta.columns["steps"].sum()
    plain = summarize(evaluate_config(make_navigator("heuristic"), 16, 64, 10, 2))
    assert "interventions" not in plain and "fallback_share" not in plain


def test_log_caps_events_but_not_counts_and_resets():
    log = InterventionLog(2, max_events=2)
    pos = np.array([[1, 1], [2, 2]])
    for _ in range(3):
        log.record(np.array([0, 1]), pos, np.array([0, 1]), np.array([2, 3]))
        log.tick(np.ones(2, dtype=bool))
    assert log.counts.tolist() == [3, 3] and len(log.events()) == 4
    log.reset(np.array([0]))
    assert log.counts.tolist() == [0, 3] and set(log.events()[:, 0]) == {1}
    assert [len(x) for x in log.per_episode()] == [0, 2]


def test_event_column_is_opt_in():
    lay = Layout.create([5, 2], _WALL, (0, 0), (4, 0))
    cols = run_batch(ShieldedNavigator(FixedNavigator([1.0, 0, 0, 0])),
                     LayoutBatch.from_layouts([lay]), deterministic=True)
    assert "intervention_log" not in cols and cols["interventions"].tolist() == [4]
