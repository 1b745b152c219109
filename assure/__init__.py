"""assure: safety assurance for a learned drone navigator."""
