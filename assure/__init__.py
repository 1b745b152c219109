"""assure: safety assurance for a learned drone navigator."""

__version__ = "0.1.0"
