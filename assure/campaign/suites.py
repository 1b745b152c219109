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
from assure.errors import InputError
from assure.fileio import sha256_file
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
        path = ctx.out_dir / "suites" / f"{entry.name}.json"
        key = ctx.meta_key("suite", _suite_inputs(ctx, entry.name, entry.generate, entry.file))
        layouts = _written_before(ctx, key, path)
        if layouts is None:
            layouts = distinct_layouts(entry.name, _suite_layouts(entry.generate, entry.file,
                                                                    ctx.root))
            if ctx.quick:
                layouts = spread(layouts, ctx.cfg.quick.suite_limit)
            save_suite(path, layouts)
            ctx.store.put_meta(key, sha256_file(path))
        prepared.append(prepared_from_file(entry.name, path, len(layouts)))
        tags[entry.name] = {lay.label: lay.tags for lay in layouts}
    return Suites(prepared, tags)


def _suite_inputs(ctx: CampaignContext, name: str, generate: str | None, file: str | None
                  ) -> list[object]:
    """What fixes a suite's evaluated copy: its source's content and the quick mode's cut
    (the code is in the key besides)."""
    source = ctx.root / str(generate if generate is not None else file)
    digest = sha256_file(source) if source.is_file() else None
    return [name, "generate" if generate is not None else "file", digest, ctx.quick,
            ctx.cfg.quick.suite_limit if ctx.quick else None]


def _written_before(ctx: CampaignContext, key: str, path: Path) -> list[Layout] | None:
    """The suite this campaign wrote at ``path`` from the same inputs and code, if the file
    is still the one it wrote (a resumed campaign need not generate it again), else None."""
    written = ctx.store.get_meta(key)
    if written is None or not path.is_file() or sha256_file(path) != written:
        return None
    return load_suite(path)


def distinct_layouts(name: str, layouts: list[Layout]) -> list[Layout]:
    """The suite, once no layout repeats another (same grid, obstacles, start and goal): a
    repeated layout is one trial counted twice, so a suite holding one is refused."""
    seen: dict[tuple, str] = {}
    for i, lay in enumerate(layouts):
        key = (lay.size, lay.obstacles, lay.start, lay.goal)
        label = lay.label or f"#{i}"
        if key in seen:
            raise InputError(f"suite {name}: layout {label} repeats layout {seen[key]} (same "
                             "grid, obstacles, start and goal); a repeated layout is not an "
                             "independent trial: list each layout once")
        seen[key] = label
    return layouts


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


def evaluated_layouts(ctx: CampaignContext, suites: list[PreparedSuite]
                      ) -> list[LayoutBatch | Layout]:
    """Every layout the campaign tests on: the paper's configurations and the fault study's
    random ones (as batches: arrays, no Layout objects), then the suites'."""
    return ([batch for _, batch in random_batches(ctx.cfg, ctx.quick)]
            + [lay for s in suites for lay in load_suite(s.path)])


def random_batches(cfg: CampaignConfig, quick: bool) -> list[tuple[str, LayoutBatch]]:
    """The random layouts of the campaign's stream (its ``seed``): the paper's
    configurations and the fault study's random ones, one batch per configuration, named
    by its suite."""
    configs, episodes = paper_configs(cfg, quick)
    out = [(f"paper-{size}-{k}", sample_layouts((size, size), k, episodes,
                                                paper_seed(cfg.seed, size, k)))
           for size, k in configs]
    return out + [(part.suite, part.source.batch())
                  for part in fault_layouts(cfg, quick)]  # random ones only: no suites given
