"""Rare failure probabilities: importance sampling over fault events (docs/rare.md)."""
