"""Front end: library loading now; lookup and instantiation come next (L2xx, I3xx)."""
