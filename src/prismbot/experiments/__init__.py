"""Experiments and reports: the thesis' tables, damage, morphologies, the session model, tuning."""
