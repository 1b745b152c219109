"""Subcommands of the assure CLI, one module per area, each with register(sub)."""
