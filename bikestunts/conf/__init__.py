"""Hydra config tree (a package so that Hydra can find it)."""
