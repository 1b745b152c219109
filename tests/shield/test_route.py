"""The route part: its field, its one-step risk rule among progress moves, no livelock."""

import heapq

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shield_helpers import RecordingOscillator, layout_batches

from assure.errors import InputError
from assure.shield import make_shielded
from assure.shield.adversaries import UniformAnyNavigator
from assure.shield.faults import parse_faults
from assure.shield.risk import RiskOptions
from assure.shield.route import RouteOptions, move_costs, route_fields
from assure.world.actions import HALT, MOVES, SUCCESS
from assure.world.geometry import is_solvable
from assure.world.gridbatch import GridBatch

ROOMY = layout_batches(min_side=3, dense=False)
PROPERTY = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
SLACK = 1e-9
"""Floating-point slack on the field comparisons (the rule itself has none)."""


def reference_field(costs, blocked, goal):
    """Plain Dijkstra (heapq) of one grid: least cost from every cell to the goal."""
    w, h = blocked.shape
    dist = np.full((w, h), np.inf)
    dist[tuple(goal)] = 0.0
    heap = [(0.0, tuple(goal))]
    while heap:
        d, (x, y) = heapq.heappop(heap)
        if d > dist[x, y]:
            continue
        for k, (dx, dy) in enumerate(MOVES):
            px, py = x - dx, y - dy  # a cell whose move k lands on (x, y)
            if 0 <= px < w and 0 <= py < h and not blocked[px, py]:
                nd = d + costs[px, py, k]
                if nd < dist[px, py]:
                    dist[px, py] = nd
                    heapq.heappush(heap, (nd, (px, py)))
    return dist


@PROPERTY
@given(batch=ROOMY, seed=st.integers(0, 999), weight=st.sampled_from([0.0, 40.0, 300.0]))
def test_batched_fields_equal_one_dijkstra_per_grid(batch, seed, weight):
    rng = np.random.default_rng(seed)
    known = batch.blocked & (rng.random(batch.blocked.shape) < 0.7)
    visited = ~batch.blocked & (rng.random(known.shape) < 0.3)
    reads = rng.integers(0, 3, known.shape).astype(np.uint8)
    costs = move_costs(known, visited, reads, 0.2, 0.05, RouteOptions(weight, 0.5, 0.2))
    fields = route_fields(costs, known, batch.goal)
    for i in range(len(batch)):
        expected = reference_field(costs[i], known[i], batch.goal[i])
        np.testing.assert_allclose(fields[i], expected, rtol=1e-12)


def true_side_risk(world, q):
    """Exact one-step risk (B, 4) of each move under wind q, and which moves are blocked."""
    cells = world.pos[:, None, :] + MOVES[None]
    rows = np.arange(len(world))[:, None]
    blocked = world.padded[rows, cells[..., 0] + 1, cells[..., 1] + 1]
    b = blocked.astype(float)
    side = q / 2 * (np.roll(b, -1, axis=1) + np.roll(b, 1, axis=1))
    return (1 - q) * b + side, side, blocked


def progress_set(world, field, side, blocked, opt, slack):
    """Moves (B, 4) within the tolerance of the shield's field, computed afresh here."""
    w, h = world.size
    rows = np.arange(len(world))
    here = field[rows, world.pos[:, 0], world.pos[:, 1]]
    out = np.zeros(blocked.shape, dtype=bool)
    for k, move in enumerate(MOVES):
        x, y = (world.pos + move).T
        on = (0 <= x) & (x < w) & (0 <= y) & (y < h) & ~blocked[:, k]
        after = np.where(on, field[rows, np.clip(x, 0, w - 1), np.clip(y, 0, h - 1)], np.inf)
        cost = 1.0 - opt.weight * np.log1p(-side[:, k])
        out[:, k] = on & np.isfinite(here) & (cost + after <= here + opt.tolerance + slack)
    return out


@PROPERTY
@given(batch=ROOMY, q=st.sampled_from([0.05, 0.2, 0.5]), delta=st.sampled_from([0.01, 0.05, 0.2]),
       seed=st.integers(0, 999), weight=st.sampled_from([0.0, 120.0]),
       mode=st.sampled_from(["mask+risk+route", "mask+memory+risk+route", "mask+risk+route+rta"]))
def test_route_moves_make_progress_and_stay_under_delta_when_a_progress_move_can(
        batch, q, delta, seed, weight, mode):
    # Exact model: the assumed wind is the injected wind and there are no misses, so the
    # shield's one-step risk is the true one.
    risk, route = RiskOptions(wind=q, sensor_miss=0.0, delta=delta), RouteOptions(weight)
    nav = make_shielded(UniformAnyNavigator(), mode, risk=risk, route=route)
    wind, rng = parse_faults(f"wind={q}"), np.random.default_rng(seed)
    world = GridBatch(batch, max_steps=60)
    view = world.view()
    state = nav.initial_state(len(world), view)
    while not world.done.all():
        actions, state = nav.predict(view, state, False, rng)
        true, side, blocked = true_side_risk(world, q)
        field = state.own.route.field
        loose = progress_set(world, field, side, blocked, route, SLACK)
        strict = progress_set(world, field, side, blocked, route, -SLACK)
        live = ~world.done
        moving = np.flatnonzero(live & (actions < HALT))
        assert loose[moving, actions[moving]].all()  # every move is a progress move
        assert not strict[live & (actions >= HALT)].any()  # halts only without one
        can = live & (strict & (true <= delta - SLACK)).any(axis=1) & (actions < HALT)
        rows = np.flatnonzero(can)
        assert (true[rows, actions[rows]] <= delta + SLACK).all()
        world.step(wind.perturb_actions(actions, view, rng))
        view = world.view()


def test_the_plain_mask_flies_along_walls_the_route_keeps_off():
    # Not vacuous: beside a wall with a clear column two cells away, the mask takes moves
    # above delta that the route part, for the same adversary, does not.
    from assure.world.batch import LayoutBatch
    from assure.world.layout import Layout

    lay = Layout.create([9, 10], [(2, y) for y in range(2, 8)], (1, 1), (1, 8))
    batch = LayoutBatch.from_layouts([lay] * 20)

    def risky_moves(mode):
        opt = RiskOptions(wind=0.2, sensor_miss=0.0, delta=0.05)
        nav = make_shielded(UniformAnyNavigator(), mode, risk=opt if "risk" in mode else None)
        world, rng = GridBatch(batch, max_steps=100), np.random.default_rng(0)
        view, above = world.view(), 0
        state = nav.initial_state(len(world), view)
        while not world.done.all():
            actions, state = nav.predict(view, state, False, rng)
            true, _, _ = true_side_risk(world, 0.2)
            live = np.flatnonzero(~world.done & (actions < HALT))
            above += int((true[live, actions[live]] > 0.05).sum())
            world.step(actions)
            view = world.view()
        return above, world.outcome

    mask_above, _ = risky_moves("mask")
    route_above, outcome = risky_moves("mask+risk+route")
    assert mask_above > 0 and route_above < mask_above / 4
    assert (outcome == SUCCESS).all()


@PROPERTY
@given(batch=ROOMY, seed=st.integers(0, 999),
       nav=st.sampled_from([UniformAnyNavigator, RecordingOscillator]),
       mode=st.sampled_from(["mask+route", "mask+memory+risk+route", "mask+route+rta"]))
def test_no_livelock_every_solvable_layout_is_reached_without_faults(batch, seed, nav, mode):
    # The step bound 4 W H is far above any path on these grids: a drone that loops
    # would hit it, one that follows the falling field does not.
    world = GridBatch(batch, max_steps=4 * batch.size[0] * batch.size[1])
    shielded, rng = make_shielded(nav(), mode), np.random.default_rng(seed)
    view = world.view()
    state = shielded.initial_state(len(world), view)
    while not world.done.all():
        actions, state = shielded.predict(view, state, False, rng)
        world.step(actions)
        view = world.view()
    solvable = is_solvable(batch.blocked, batch.start, batch.goal)
    assert (world.outcome[solvable] == SUCCESS).all()


def test_route_options_refuse_bad_values():
    for kwargs in ({"tolerance": 1.0}, {"tolerance": -0.1}, {"weight": -1.0},
                   {"density": 1.0}, {"weight": float("nan")}):
        with pytest.raises(InputError):
            RouteOptions(**kwargs)


def test_route_is_a_part_and_reports_its_replans():
    from assure.evaluation.runner import evaluate_config

    nav = make_shielded(UniformAnyNavigator(), "route+mask+memory")
    assert nav.name.endswith("+mask+memory+route")
    result = evaluate_config(nav, 8, 8, episodes=20, seed=0)
    assert (result.columns["route_replans"] >= 1).all()
    assert (result.columns["outcome"] != "collision").all()
