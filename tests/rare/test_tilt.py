"""Fault events drawn at a proposal: exact at the nominal rate, weights that average 1."""

from __future__ import annotations

import numpy as np
import pytest

from assure.errors import InputError
from assure.evaluation.build import build_navigator
from assure.evaluation.runner import evaluate_config
from assure.rare.events import FailureEvent
from assure.rare.proposal import Mixture
from assure.rare.sampler import Setting, WeightedSampler
from assure.rare.tilt import check_proposal, event_models
from assure.shield.faults import parse_faults
from assure.world.gridbatch import GridBatch
from assure.world.sampling import sample_layouts

SPEC = ("sensor-miss=0.1,wind=0.1,phantom=0.1,sensor-burst=0.05,anomaly-dropout=0.1,"
        "anomaly-stuck=0.2")


def _setting(spec: str = SPEC, shield: str = "mask") -> Setting:
    return Setting(build_navigator("heuristic", shield), 8, 8, parse_faults(spec),
                   FailureEvent.COLLISION, max_steps=60)


def test_at_the_nominal_rates_the_episodes_are_evaluate_configs_and_weigh_one():
    s = _setting()
    batch = WeightedSampler(s, seed=3).run(Mixture.single(s.nominal(), s.nominal()), 300)
    plain = evaluate_config(s.navigator, 8, 8, 300, 3, max_steps=60,
                            disturbance=parse_faults(SPEC))
    assert (batch.failed == (plain.columns["outcome"] == "collision")).all()
    assert batch.failed.any() and (batch.log_weight == 0).all()
    assert (batch.sites.sum(axis=0) > 0).all()  # every model drew somewhere


@pytest.mark.parametrize("name", SPEC.split(","))
def test_an_event_outside_its_sites_changes_nothing(name):
    # The weights count draws at sites only: that is exact only if elsewhere an event is a
    # no-op. Apply every event, then only those at sites: the steps must agree.
    (model,) = parse_faults(name).models
    world = GridBatch(sample_layouts((6, 6), 10, 64, seed=1))
    view = world.view()
    actions = np.random.default_rng(0).integers(0, 6, len(world))
    for every in (True, False):
        outs = []
        for mask in ("all", "sites"):
            if hasattr(model, "start"):
                model.start(len(world))
            sites = model.sites(view, actions)
            events = np.full(sites.shape, every) & (sites if mask == "sites" else True)
            outs.append(model.apply(view, actions, events, np.random.default_rng(5)))
        a, b = (o.obs if hasattr(o, "obs") else o for o in outs)
        assert (a == b).all()


def test_weights_average_one_under_a_tilted_proposal():
    # E_q[w] = 1 holds only if every counted draw carries its ratio; dropping the
    # (1-p)/(1-q) of draws without an event would push the mean far above 1.
    s = _setting("sensor-miss=0.02,wind=0.02", "mask+memory")
    one = Mixture.single(s.nominal(), {"sensor-miss": 0.08, "wind": 0.06})
    for proposal in (one, Mixture.ladder(s.nominal())):
        batch = WeightedSampler(s, seed=0).run(proposal, 1500)
        w = batch.weight
        se = w.std(ddof=1) / np.sqrt(len(w))
        assert abs(w.mean() - 1.0) < 4 * se and se < 0.1
        assert batch.events.sum() > 3 * batch.sites.sum() * 0.02  # the events were tilted up


@pytest.mark.parametrize("proposal", [{"sensor-miss": 0.15}, None])
def test_the_weighted_failure_rate_matches_plain_monte_carlo(proposal):
    s = _setting("sensor-miss=0.03", "mask+memory")
    mix = Mixture.single(s.nominal(), proposal) if proposal else Mixture.ladder(s.nominal())
    tilted = WeightedSampler(s, seed=1).run(mix, 1500)
    plain = WeightedSampler(s, seed=2).run(Mixture.single(s.nominal(), s.nominal()), 3000)
    terms = np.where(tilted.failed, tilted.weight, 0.0)
    p_is, p_mc = terms.mean(), plain.failed.mean()
    se = np.hypot(terms.std(ddof=1) / np.sqrt(len(terms)),
                  np.sqrt(p_mc * (1 - p_mc) / len(plain.failed)))
    assert p_mc > 0.01 and abs(p_is - p_mc) < 4 * se


@pytest.mark.parametrize(("spec", "needle"), [
    ("gps-noise=1", "gps-noise is Gaussian noise"),
    ("sensor-miss=0.1,anomaly-noise=0.3", "anomaly-noise is Gaussian noise"),
    ("sensor-miss=0", "strictly between 0 and 1"),
    ("wind=1", "strictly between 0 and 1"),
])
def test_what_cannot_be_weighted_is_refused(spec, needle):
    with pytest.raises(InputError, match=needle):
        event_models(parse_faults(spec))


def test_no_fault_and_bad_proposals_are_refused():
    with pytest.raises(InputError, match="give the fault model"):
        event_models(None)
    models = event_models(parse_faults("sensor-miss=0.01"))
    with pytest.raises(InputError, match="'wind' is not in the fault spec"):
        check_proposal({"wind": 0.1}, models)
    with pytest.raises(InputError, match="strictly between 0 and 1"):
        check_proposal({"sensor-miss": 1.0}, models)
    assert check_proposal({}, models) == {"sensor-miss": 0.01}
