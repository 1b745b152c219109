"""The campaign's suites: generated or read, written as evaluated under out/suites/."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from assure.campaign.aggregate import Tags
from assure.campaign.config import CampaignConfig
from assure.campaign.context import CampaignContext
from assure.campaign.plan import (
    PreparedSuite,
    fault_layouts,
    paper_configs,
    paper_seed,
    prepared_from_file,
)
from assure.world.batch import LayoutBatch
from assure.world.layout import Layout
from assure.world.sampling import sample_layouts
from assure.world.suite import load_suite, save_suite


@dataclass(frozen=True)
class Suites:
    """The prepared suites and each layout's scenario tags."""

    prepared: list[PreparedSuite]
    tags: Tags


def prepare_suites(ctx: CampaignContext) -> Suites:
    """Generate or read each suite, write the evaluated copy under out/suites/."""
    prepared, tags = [], {}
    for entry in ctx.cfg.suites:
        layouts = _suite_layouts(entry.generate, entry.file, ctx.root)
        if ctx.quick:
            layouts = spread(layouts, ctx.cfg.quick.suite_limit)
        path = ctx.out_dir / "suites" / f"{entry.name}.json"
        save_suite(path, layouts)
        prepared.append(prepared_from_file(entry.name, path, len(layouts)))
        tags[entry.name] = {lay.label: lay.tags for lay in layouts}
    return Suites(prepared, tags)


def spread(layouts: list[Layout], limit: int) -> list[Layout]:
    """At most ``limit`` layouts taken evenly across the suite (so every family stays in)."""
    if len(layouts) <= limit:
        return layouts
    step = len(layouts) / limit
    return [layouts[int(i * step)] for i in range(limit)]


def _suite_layouts(generate: str | None, file: str | None, root: Path) -> list[Layout]:
    if generate is not None:
        from assure.scenarios import generate_suite

        return generate_suite(root / generate)
    return load_suite(root / str(file))


def evaluated_layouts(ctx: CampaignContext, suites: list[PreparedSuite]) -> list[Layout]:
    """Every layout the campaign tests on: the paper's configurations, the suites and the
    fault study's."""
    return random_layouts(ctx.cfg, ctx.quick) + [lay for s in suites for lay in load_suite(s.path)]


def random_layouts(cfg: CampaignConfig, quick: bool) -> list[Layout]:
    """The random layouts of the campaign's stream (its ``seed``): the paper's
    configurations and the fault study's random configurations."""
    return [lay for _, batch in random_batches(cfg, quick) for lay in batch.layouts()]


def random_batches(cfg: CampaignConfig, quick: bool) -> list[tuple[str, LayoutBatch]]:
    """:func:`random_layouts` as one batch per configuration, named by its suite."""
    configs, episodes = paper_configs(cfg, quick)
    out = [(f"paper-{size}-{k}", sample_layouts((size, size), k, episodes,
                                                paper_seed(cfg.seed, size, k)))
           for size, k in configs]
    return out + [(part.suite, part.source.batch())
                  for part in fault_layouts(cfg, quick)]  # random ones only: no suites given
