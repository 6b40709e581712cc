"""Seeded, standard-library-only generators for the three evaluation maps (docs/maps.md)."""
