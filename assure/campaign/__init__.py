"""The campaign behind ``assure run-campaign``: config, work units, store, phases, outputs."""
