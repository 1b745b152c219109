"""How much of the route part's gap to the wind target is missing information?

    python benchmarks/route_oracle.py [--navigator policies/ppo-lstm-16] [--episodes 2000]
        [--weights 60,120,300] [--faults none,wind=0.05]

Flies ``mask+memory+route`` twice on the same 32/128 layouts and seeds: as shipped (the
field is planned on what the drone has sensed), and with an oracle field planned on the
true map (every obstacle known, every free cell known free). The moves are still chosen
from this step's sensing and the navigator; only the field differs. The oracle is a
diagnostic, not a shield: no drone has the true map.
"""

from __future__ import annotations

import argparse

import numpy as np

from assure.navigators.registry import make_navigator
from assure.shield import make_shielded
from assure.shield.faults import parse_faults
from assure.shield.route import RouteMap, RouteOptions, move_costs, route_fields
from assure.world.actions import COLLISION, SUCCESS
from assure.world.gridbatch import GridBatch
from assure.world.sampling import sample_layouts


class OracleRouteMap(RouteMap):
    """A route map whose every replan uses the true obstacles of its layouts."""

    truth: np.ndarray

    def replan(self, idx, known, visited, reads, goal, model, opt) -> None:
        true = self.truth[idx]
        costs = move_costs(true, ~true, reads[idx], *model, opt)
        self.field[idx] = route_fields(costs, true, goal[idx])
        self.planned[idx] = True
        self.n_known[idx] = known[idx].sum(axis=(1, 2))
        self.replans[idx] += 1


def fly(nav, batch, fault, oracle: bool, seed: int) -> tuple[float, float]:
    """(collision share, mean steps of a successful episode) of one run."""
    rng = np.random.default_rng([seed, 1])
    world = GridBatch(batch)
    view = world.view()
    state = nav.initial_state(len(world), view)
    if oracle:
        state.own.route.__class__ = OracleRouteMap
        state.own.route.truth = batch.blocked
    while not world.done.all():
        seen = fault.perturb_view(view, rng) if fault else view
        actions, state = nav.predict(seen, state, False, rng)
        world.step(fault.perturb_actions(actions, view, rng) if fault else actions)
        view = world.view()
    ok = world.outcome == SUCCESS
    return float((world.outcome == COLLISION).mean()), float(world.steps[ok].mean())


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--navigator", default="policies/ppo-lstm-16")
    parser.add_argument("--episodes", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--weights", default="60,120,300")
    parser.add_argument("--faults", default="none,wind=0.05")
    args = parser.parse_args()
    batch = sample_layouts((32, 32), 128, args.episodes, args.seed)
    inner = make_navigator(args.navigator)
    print(f"{args.navigator} on 32/128, {args.episodes} sampled episodes, seed {args.seed}")
    print(f"{'weight':>6} {'field':>7} {'fault':>10} {'collide':>7} {'steps|ok':>8}")
    for weight in (float(w) for w in args.weights.split(",")):
        for oracle in (False, True):
            for spec in args.faults.split(","):
                nav = make_shielded(inner, "mask+memory+route", route=RouteOptions(weight))
                fault = None if spec == "none" else parse_faults(spec)
                rate, steps = fly(nav, batch, fault, oracle, args.seed)
                print(f"{weight:>6g} {'oracle' if oracle else 'sensed':>7} {spec:>10} "
                      f"{rate:>7.4f} {steps:>8.1f}", flush=True)


if __name__ == "__main__":
    main()
