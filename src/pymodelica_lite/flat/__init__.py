"""Flat IR and its printer (the output of the front end)."""
