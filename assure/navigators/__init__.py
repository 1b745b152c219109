"""Navigators: one protocol (base.Navigator), baselines, and the registry of names."""
