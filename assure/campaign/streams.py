"""The campaign's two streams of layouts and random draws: development and release.

Everything that chooses (which training seed ships, curriculum and threshold tuning) looks
at the development stream; the release stream is flown for the evidence, once. A stream is
the campaign's seed: the development stream is the same campaign with ``seed`` replaced by
``development_seed`` (its paper layouts, fault-study layouts and every episode's draws
follow from it, assure.world.streams), run under its own campaign name so a store never
mixes the two. Its results record ``stream``; the gate refuses them as release evidence.

Example:
    >>> from assure.campaign.config import CampaignConfig
    >>> cfg = CampaignConfig(navigators=[{"name": "heuristic"}], seed=0, development_seed=1000)
    >>> dev = on_stream(cfg, Stream.DEVELOPMENT)
    >>> dev.seed, dev.name, stream_record(cfg, Stream.DEVELOPMENT)["seed"]
    (1000, 'campaign-development', 1000)
"""

from __future__ import annotations

from enum import StrEnum
from typing import Any

from assure.campaign.config import CampaignConfig


class Stream(StrEnum):
    """Which stream a campaign flies."""

    RELEASE = "release"
    """The evidence: gated, used once."""
    DEVELOPMENT = "development"
    """For choosing: seed ranking, tuning; never release evidence."""


def on_stream(cfg: CampaignConfig, stream: Stream) -> CampaignConfig:
    """The campaign as flown on ``stream`` (the release stream is the config as written)."""
    if stream is Stream.RELEASE:
        return cfg
    return cfg.model_copy(update={"seed": cfg.development_seed,
                                  "name": f"{cfg.name}-{stream.value}",
                                  "output": f"{cfg.output}-{stream.value}"})


def stream_record(cfg: CampaignConfig, stream: Stream) -> dict[str, Any]:
    """What results.json records of the stream (``cfg`` as written, before on_stream)."""
    seed = cfg.development_seed if stream is Stream.DEVELOPMENT else cfg.seed
    return {"name": stream.value, "seed": seed, "release_seed": cfg.seed,
            "development_seed": cfg.development_seed}
