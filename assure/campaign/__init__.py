"""The campaign behind ``assure run-campaign``: config, work units, store, phases, outputs.

See docs/architecture.md for how the phases fit together."""

import assure.training  # noqa: F401  (registers the policy-folder loader, in workers too)
from assure.campaign.replan import register as _register

_register()  # the gate re-executes units with the campaign's own planner and execute
