"""Leolani's voice: speech synthesisers chosen by name, and the sinks that say `Say` actions with them."""
