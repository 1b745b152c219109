"""The default campaign's comparisons are sized to pass when nothing changed.

With Holm across every compared run, the first run is judged at alpha / m. A run passes an
unchanged candidate only if its size supports its margin at that level, whatever its
success rate: this checks it for the shipped config at the worst rates a run can have.
"""

from pathlib import Path

import pytest

from assure.campaign.config import load_campaign
from assure.gate.noninferiority import supported_margin

CONFIG = Path(__file__).parents[2] / "scenarios" / "campaign.yaml"


def _compared_runs(cfg) -> list[tuple[str, int, float]]:
    """(suite, episodes, margin) of every comparison the default config bounds (one per run
    and metric)."""
    from assure.scenarios import generate_suite

    suites = {s.name: s for s in cfg.suites}
    out = []
    for rule in cfg.comparisons.runs:
        if rule.per_layout:
            continue
        if rule.suite == "paper-*":
            out += [(f"paper-{s}-{k}", cfg.paper.episodes, rule.margin)
                    for s, k in cfg.paper.configurations for _ in rule.metrics]
        elif rule.suite in suites:
            n = len(generate_suite(CONFIG.parents[1] / suites[rule.suite].generate))
            assert n >= rule.min_episodes
            out += [(rule.suite, n, rule.margin) for _ in rule.metrics]
    return out


def test_every_default_compared_run_can_pass_unchanged():
    cfg = load_campaign(CONFIG)
    runs = _compared_runs(cfg)
    # eight paper configurations and the edge-case suite, each on three metrics
    assert len(runs) == 27
    level = cfg.comparisons.alpha / len(runs)  # the strictest Holm level
    for suite, episodes, margin in runs:
        worst = max(supported_margin(int(episodes * p), episodes, level, paired=True)
                    for p in (0.0, 0.5, 0.9, 0.99, 1.0))
        assert worst < margin, f"{suite}: {episodes} episodes support only {worst:.4f}"


@pytest.mark.parametrize("episodes", [20, 100])
def test_a_small_run_cannot_show_a_one_point_margin(episodes):
    assert supported_margin(episodes, episodes, 0.05 / 9, paired=True) > 0.01
