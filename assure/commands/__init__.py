"""Subcommands of the assure CLI, one module per area, each with register(sub)."""

import assure.training  # noqa: F401  (registers the policy-folder loader with the navigators)
