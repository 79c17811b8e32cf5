"""Benchmarks and failure drills of the radio and the planner."""
