"""Minimal GaitWatch file builders for reader tests, written from the format description
(independent of the simulator's writers, so the readers are checked against the spec)."""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import scipy.io

N_CHANNELS = 23


def header_block(
    n_values: int,
    first_block: int,
    last_block: int,
    *,
    n_channels: int = N_CHANNELS,
    samp_freq: int = 200,
    file_number: int = 1301,
    prefix: bytes = b"GW",
    begin: tuple[int, ...] = (5, 10, 11, 0, 3, 2, 14),
) -> bytes:
    """A 512-byte header packed field by field at the documented offsets."""
    b = bytearray(512)
    struct.pack_into("<H", b, 0, 61 + 10 * n_channels)
    b[2] = 3
    b[3] = n_channels
    b[4:11] = bytes(begin)
    b[11:18] = bytes((6, 20, 11, 0, 3, 2, 14))
    struct.pack_into("<I", b, 18, n_values)
    struct.pack_into("<I", b, 22, first_block)
    struct.pack_into("<I", b, 26, last_block)
    struct.pack_into("<H", b, 30, file_number)
    b[32 : 32 + len(prefix)] = prefix
    struct.pack_into("<HHH", b, 42, 512, 256, samp_freq)
    b[48] = 1
    for c in range(n_channels):
        name = f"ch{c + 1:02d}".encode()
        b[61 + 10 * c : 61 + 10 * c + len(name)] = name
    return bytes(b)


def smooth_data(n: int, seed: int = 0) -> np.ndarray:
    """(n, 23) int16 samples: smooth waves per channel, channel 23 a valid mag mux stream."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) / 200.0
    data = np.empty((n, N_CHANNELS), dtype=np.int16)
    for c in range(N_CHANNELS - 1):
        data[:, c] = (11000 + 1500 * np.sin(2 * np.pi * (0.7 + 0.05 * c) * t)).astype(np.int16)
        data[:, c] += rng.integers(-3, 4, n).astype(np.int16)
    field = 500 * np.sin(2 * np.pi * 0.1 * t)
    axis = np.arange(n) % 3
    data[:, 22] = np.where(axis == 0, field - 20000, np.where(axis == 1, field, field + 20000))
    return data


def card_image(recordings: list[np.ndarray], *, gap_blocks: int = 2, **header_kw) -> bytes:
    """A card image holding several recordings one after the other."""
    out = bytearray()
    block = 0
    for data in recordings:
        n_values = data.size
        n_data_blocks = -(-n_values // 256)
        first, last = block, block + n_data_blocks
        out += header_block(n_values, first, last, n_channels=data.shape[1], **header_kw)
        payload = np.zeros(n_data_blocks * 256, dtype="<i2")
        payload[:n_values] = data.reshape(-1)
        out += payload.tobytes()
        out += bytes(512 * gap_blocks)
        block = last + 1 + gap_blocks
    return bytes(out)


def write_mat_v5(path: Path, data: np.ndarray, *, samp_freq: int = 200, **overrides) -> Path:
    """A downloaded-file ``.mat`` (v5) with ``data`` and the ``FileHeader`` struct."""
    header = {
        "length": 291,
        "version": 3,
        "NChannels": data.shape[1],
        "time_begin": np.array([5, 10, 11, 0, 3, 2, 14], dtype=np.uint8),
        "time_end": np.array([6, 20, 11, 0, 3, 2, 14], dtype=np.uint8),
        "NSamples": data.size,
        "firstBlock": 0,
        "lastBlock": -(-data.size // 256),
        "FileNumber": 1301,
        "Fileprefix": "GaitWatch",
        "TrigInt": 512,
        "TrigDur": 256,
        "SampFreq": samp_freq,
        "RecMode": 1,
        "Mag_set": np.array([1, 2, 3, 4], dtype=np.uint8),
        "ACC_set": np.array([0, 0, 0, 0], dtype=np.uint8),
        "IMU_set": np.array([0, 0, 0, 0], dtype=np.uint8),
        "ChannelNames": np.array([f"ch{c + 1:02d}".ljust(10) for c in range(data.shape[1])]),
    }
    header.update(overrides)
    scipy.io.savemat(path, {"data": data, "FileHeader": header})
    return path
