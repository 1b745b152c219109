"""Per-episode random streams: an episode's draws are its own, and they look uniform."""

import numpy as np
import pytest

from assure.world.streams import EpisodeStreams, episode_keys


def test_a_row_draws_the_same_whatever_shares_its_batch():
    whole = EpisodeStreams.of_run(11, np.arange(100))
    part = EpisodeStreams.of_run(11, np.arange(40, 60))
    for step in (0, 1, 999):
        a, b = whole.at(step, "move"), part.at(step, "move")
        assert np.array_equal(b.random(20), a.random(100)[40:60])
        assert np.array_equal(b.random((20, 4)), a.random((100, 4))[40:60])
    kept = whole.take(np.arange(0, 100, 3))  # rows leaving the batch shift nobody
    assert np.array_equal(kept.at(5, "act").random(34), whole.at(5, "act").random(100)[::3])


def test_draws_differ_by_step_purpose_call_and_run():
    streams = EpisodeStreams.of_run(3, np.arange(1000))
    move = streams.at(0, "move")
    first, second = move.random(1000), move.random(1000)
    others = [second, streams.at(1, "move").random(1000), streams.at(0, "act").random(1000),
              EpisodeStreams.of_run(4, np.arange(1000)).at(0, "move").random(1000)]
    for other in others:
        assert np.corrcoef(first, other)[0, 1] ** 2 < 0.01
        assert not np.any(first == other)


def test_the_uniforms_and_normals_have_their_moments():
    streams = EpisodeStreams.of_run(5, np.arange(4000))
    u = np.concatenate([streams.at(t, "move").random((4000, 2)).ravel() for t in range(25)])
    assert u.min() >= 0.0 and u.max() < 1.0
    counts = np.histogram(u, bins=20, range=(0, 1))[0]
    expected = u.size / 20
    assert ((counts - expected) ** 2 / expected).sum() < 50  # chi2(19): 99.99% below 50
    z = streams.at(0, "sense").normal(0.0, 2.0, (4000, 2))
    assert abs(z.mean()) < 0.1 and abs(z.std() - 2.0) < 0.1


def test_neighbouring_episodes_are_not_correlated():
    keys = episode_keys(0, np.arange(20000))
    assert len(np.unique(keys)) == 20000
    u = EpisodeStreams(keys).at(0, "move").random(20000)
    assert np.corrcoef(u[:-1], u[1:])[0, 1] ** 2 < 0.001


def test_a_draw_that_is_not_one_row_per_episode_is_refused():
    rng = EpisodeStreams.of_run(0, np.arange(8)).at(0, "move")
    with pytest.raises(ValueError, match="one stream per row"):
        rng.random(7)
