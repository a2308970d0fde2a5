"""Reading a 1-hour 200 Hz GaitWatch microSD image (720,000 samples x 23 channels).

Includes header scan, de-interleaving, magnetometer demultiplexing and cubic resampling,
spike detection and the quality checks. Target (issue 2): under 0.5 s on the 2-core machine.

    .venv/bin/python benchmarks/bench_read.py
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

import gaitscope
from _synthetic_card import write_card

N = 720_000


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        path = write_card(Path(tmp) / "card.img", N)
        gaitscope.read(path)  # warm-up: numba kernels compiled / loaded from cache
        times = []
        for _ in range(5):
            t0 = time.perf_counter()
            rec = gaitscope.read(path)
            times.append(time.perf_counter() - t0)
        assert rec.n_samples == N
        best, median = min(times), sorted(times)[len(times) // 2]
        print(
            f"read 1-hour 200 Hz GaitWatch SD image ({N} samples x 23 channels, "
            f"{path.stat().st_size / 1e6:.1f} MB)"
        )
        print(
            f"  best {best:.3f} s, median {median:.3f} s  (target < 0.5 s: "
            f"{'met' if median < 0.5 else 'NOT met'})"
        )


if __name__ == "__main__":
    main()
