"""A synthetic GaitWatch card image for reader benchmarks (smooth signals, realistic mux)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gaitscope.readers._gaitwatch_header import BLOCK_SIZE, VALUES_PER_BLOCK, GaitWatchHeader


def write_card(
    path: Path, n_samples: int, fs: int = 200, n_channels: int = 23, seed: int = 0
) -> Path:
    """Write a one-recording card image with ``n_samples`` samples of smooth int16 data."""
    rng = np.random.default_rng(seed)
    t = np.arange(n_samples) / fs
    data = np.empty((n_samples, n_channels), dtype=np.int16)
    for c in range(n_channels - 1):
        phase = rng.uniform(0, 2 * np.pi)
        wave = 2000 * np.sin(2 * np.pi * 0.9 * t + phase) + rng.normal(0, 8, n_samples)
        data[:, c] = np.clip(11000 + wave, -32768, 32767).astype(np.int16)
    axis = np.arange(n_samples) % 3
    field = 800 * np.sin(2 * np.pi * 0.05 * t) + rng.normal(0, 3, n_samples)
    mux = np.where(axis == 0, field - 20000, np.where(axis == 1, field, field + 20000))
    data[:, -1] = np.clip(mux, -32768, 32763).astype(np.int16)
    n_values = n_samples * n_channels
    n_blocks = -(-n_values // VALUES_PER_BLOCK)
    header = GaitWatchHeader(
        length=61 + 10 * n_channels,
        version=1,
        n_channels=n_channels,
        time_begin=(0, 10, 11, 0, 3, 2, 14),
        time_end=(0, 10, 12, 0, 3, 2, 14),
        n_values=n_values,
        first_block=0,
        last_block=n_blocks,
        file_number=1301,
        prefix="GaitWatch",
        trig_int=0,
        trig_dur=0,
        samp_freq=fs,
        rec_mode=0,
        channel_names=tuple(f"CH{c + 1}" for c in range(n_channels)),
    )
    payload = np.zeros(n_blocks * VALUES_PER_BLOCK, dtype="<i2")
    payload[:n_values] = data.reshape(-1)
    with open(path, "wb") as f:
        f.write(header.pack())
        f.write(payload.tobytes())
    assert path.stat().st_size == (n_blocks + 1) * BLOCK_SIZE
    return path
