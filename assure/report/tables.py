"""Report data for tables: the paper's Tables 1-2 beside ours, shield, faults, generic dicts."""

from __future__ import annotations

from pathlib import PurePath
from typing import Any

from assure.data import paper_tables
from assure.results.training import TrainingSection
from assure.safety.criteria import run_key


def paper_config(run: dict[str, Any]) -> str | None:
    """``"32/128"`` for a run on a paper configuration (kind ``paper``), else None."""
    if run.get("kind") != "paper":
        return None
    return f"{run['size']}/{run['n_obstacles']}"


def paper_name(navigator: str) -> str | None:
    """The paper's row a navigator stands for: a baseline or a policy folder, by its name."""
    name = PurePath(navigator).name
    return name if name in paper_tables()["successes"] else None


def nav_label(run: dict[str, Any]) -> str:
    """``ppo-lstm-8 (mask)``: navigator's short name with its shield and any fault."""
    name = run_key(run, "navigator").rstrip("/").split("/")[-1]
    extra = [run_key(run, "shield")] + ([run_key(run, "fault")] if run_key(run, "fault") != "none"
                                        else [])
    return f"{name} ({', '.join(extra)})"


def seed_names(results: dict[str, Any]) -> set[str]:
    """Navigators that are other training seeds of a shipped policy (the training section's
    seed spread shows them; Tables 1 and 2 show the shipped policies)."""
    return TrainingSection.of(results).seed_names()


def paper_comparison(results: dict[str, Any]) -> dict[str, Any]:
    """Tables 1 and 2: the paper's rows, then ours, one column per configuration."""
    paper = paper_tables()
    seeds = seed_names(results)  # other training seeds: the training section's spread
    ours = [r for r in results.get("runs") or [] if paper_config(r) is not None
            and run_key(r, "navigator") not in seeds]
    configs = list(paper["configurations"])
    configs += sorted({paper_config(r) for r in ours} - set(configs), key=_config_key)
    return {
        "configs": configs,
        "episodes": paper["episodes"],
        "reward": _rows(paper["mean_reward"], ours, configs, "mean_reward", _fmt_reward),
        "success": _rows(paper["successes"], ours, configs, "successes", _fmt_success),
        "has_ours": bool(ours),
    }


def _config_key(config: str) -> tuple[int, int]:
    size, k = config.split("/")
    return int(size), int(k)


def _rows(paper: dict[str, list], ours: list[dict], configs: list[str], key: str,
          fmt: Any) -> list[dict[str, Any]]:
    n_paper = len(paper_tables()["configurations"])
    best = [max(v[i] for v in paper.values()) for i in range(n_paper)]
    rows = [{"label": f"paper: {name}", "source": "paper",
             "cells": [{"text": f"{v:g}", "bold": v == best[i]} for i, v in enumerate(vals)]
             + [{"text": "", "bold": False}] * (len(configs) - n_paper)}
            for name, vals in paper.items()]
    by_label: dict[str, dict[str, dict]] = {}
    for run in ours:
        if (config := paper_config(run)) is not None:
            by_label.setdefault(nav_label(run), {})[config] = run
    for label, runs in sorted(by_label.items()):
        cells = [{"text": fmt(runs[c], key) if c in runs else "–", "bold": False} for c in configs]
        rows.append({"label": f"assure: {label}", "source": "assure", "cells": cells})
    return rows


def _fmt_reward(run: dict[str, Any], key: str) -> str:
    v = run.get(key)
    return f"{v:.2f}" if isinstance(v, int | float) else "–"


def _fmt_success(run: dict[str, Any], key: str) -> str:
    v, n = run.get(key), run.get("episodes")
    if not isinstance(v, int | float):
        return "–"
    return f"{int(v)}" if n == 2000 else f"{int(v)}/{n}"


SHIELD_KEYS = ("episodes", "collisions", "interventions", "intervention_rate",
               "fallback_steps", "fallback_share", "halted", "success_rate_solvable")


def shield_rows(results: dict[str, Any]) -> list[dict[str, Any]]:
    """Shielded runs with their interventions and fallback share."""
    out = []
    for run in results.get("runs") or []:
        if run_key(run, "shield") == "off":
            continue
        out.append({"navigator": run_key(run, "navigator"), "suite": run_key(run, "suite"),
                    "shield": run_key(run, "shield"),
                    "cells": [fmt_value(run.get(k)) for k in SHIELD_KEYS]})
    return out


def control_rows(results: dict[str, Any]) -> list[dict[str, Any]]:
    """Each candidate beside the null-policy controls behind its shield, per paper
    configuration: successes, the fallback's share of the moves and of the episodes
    (assure.safety.controls; what REQ-017 bounds)."""
    runs = [r for r in results.get("runs") or [] if paper_config(r) is not None]
    controls = {"uniform", "north"}
    out = []
    for cand in results.get("candidates") or []:
        shield = cand.get("shield")
        for nav in [cand.get("policy"), *sorted(controls)]:
            mine = [r for r in runs if run_key(r, "navigator") == nav
                    and run_key(r, "shield") == shield]
            if not mine:
                continue
            out.append({"navigator": nav, "shield": shield, "control": nav in controls,
                        "cells": [(paper_config(r), _control_cell(r))
                                  for r in sorted(mine, key=lambda r: _config_key(
                                      paper_config(r) or "0/0"))]})
    return out


def _control_cell(run: dict[str, Any]) -> str:
    n, moves = run.get("episodes") or 0, run.get("moves") or 0
    fallback, takeovers = run.get("fallback_steps"), run.get("takeover_episodes")
    if not n or not isinstance(fallback, int) or not isinstance(takeovers, int):
        return f"{run.get('successes', '–')}/{n}"
    share = fallback / moves if moves else 0.0
    return f"{run.get('successes')}/{n}; {share:.1%} of moves; {takeovers / n:.1%} of episodes"


def fmt_value(v: Any) -> str:
    """A figure for a table cell."""
    if v is None:
        return "–"
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, float):
        return f"{v:.4g}"
    if isinstance(v, int):
        return f"{v:,}"
    return str(v)


def parse_fault(spec: str) -> dict[str, float]:
    """``"sensor-miss=0.05,wind=0.1"`` -> ``{"sensor-miss": 0.05, ...}``; bad parts skipped."""
    out = {}
    for part in str(spec).split(","):
        name, _, value = part.partition("=")
        try:
            out[name.strip()] = float(value)
        except ValueError:
            continue
    return out


def generic_table(data: dict[str, Any]) -> dict[str, Any]:
    """Any results section as scalar rows, sub-tables (dicts) and list tables (lists of dicts)."""
    scalars = [(k, fmt_value(v)) for k, v in data.items() if not isinstance(v, dict | list)]
    subs = [(k, [(sk, fmt_value(sv)) for sk, sv in v.items() if not isinstance(sv, dict | list)])
            for k, v in data.items() if isinstance(v, dict)]
    lists = [_dict_table(k, v) for k, v in data.items() if isinstance(v, dict) and v
             and all(isinstance(x, dict) for x in v.values())]
    for k, v in data.items():
        if isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
            cols = list(dict.fromkeys(c for x in v[:10] for c in x))[:8]
            lists.append((k, cols, [[_short(x.get(c)) for c in cols] for x in v[:10]], len(v)))
        elif isinstance(v, list):
            scalars.append((k, _short(v)))
    return {"scalars": scalars, "subs": [s for s in subs if s[1]], "lists": lists}


def _dict_table(name: str, rows: dict[str, dict]) -> tuple[str, list[str], list[list[str]], int]:
    """``{row: {col: value}}`` (e.g. counts per duplicate kind) as a list table."""
    cols = list(dict.fromkeys(c for x in rows.values() for c in x))[:8]
    body = [[str(k)] + [_short(x.get(c)) for c in cols] for k, x in list(rows.items())[:10]]
    return name, ["", *cols], body, len(rows)


def _short(v: Any) -> str:
    text = fmt_value(v) if not isinstance(v, dict | list) else repr(v)
    return text if len(text) <= 80 else text[:77] + "..."
