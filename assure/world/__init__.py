"""The Grid-World: layouts, sampling, geometry, GridBatch, gymnasium and SB3 adapters."""
