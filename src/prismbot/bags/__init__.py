"""Bags and the files they become: reading recorded runs, model files, robot descriptions, a run's metrics."""
