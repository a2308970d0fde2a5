"""Sections of benchmarks/gait_validation.py, one module each."""
