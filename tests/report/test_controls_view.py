"""The report shows the null-policy controls beside the candidate, per paper configuration."""

from assure.report.tables import control_rows


def _run(navigator: str, successes: int, fallback: int, takeovers: int) -> dict:
    return {"kind": "paper", "navigator": navigator, "shield": "mask+rta", "fault": "none",
            "suite": "paper-32-256", "size": 32, "n_obstacles": 256, "episodes": 500,
            "successes": successes, "moves": 10_000, "fallback_steps": fallback,
            "takeover_episodes": takeovers}


def test_controls_sit_beside_the_candidate_with_their_fallback_share():
    results = {"candidates": [{"name": "policies/p@mask+rta", "policy": "policies/p",
                               "shield": "mask+rta"}],
               "runs": [_run("policies/p", 490, 1500, 160), _run("uniform", 478, 4300, 488),
                        _run("north", 478, 5000, 487),
                        {**_run("uniform", 1, 1, 1), "shield": "mask"}]}
    rows = control_rows(results)
    assert [(r["navigator"], r["control"]) for r in rows] == [
        ("policies/p", False), ("north", True), ("uniform", True)]
    assert rows[0]["cells"] == [("32/256", "490/500; 15.0% of moves; 32.0% of episodes")]
    assert rows[2]["cells"] == [("32/256", "478/500; 43.0% of moves; 97.6% of episodes")]
