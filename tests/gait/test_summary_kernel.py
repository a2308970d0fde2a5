"""The summary's one-pass statistics (``side_stats``) are NumPy's: ``np.mean``, ``np.std``
(ddof 1) and ``np.median`` of each selection's finite values, bit for bit."""

from __future__ import annotations

import numpy as np

from gaitscope.gait._summary import summarise
from gaitscope.gait._summary_kernel import side_stats


def _numpy(x: np.ndarray) -> tuple[int, float, float, float, float]:
    f = x[np.isfinite(x)]
    if not f.shape[0]:
        return 0, np.nan, np.nan, np.nan, np.nan
    mean = float(np.mean(f))
    sd = float(np.std(f, ddof=1)) if f.shape[0] > 1 else np.nan
    cv = 100.0 * sd / abs(mean) if mean != 0 and np.isfinite(sd) else np.nan
    return f.shape[0], mean, sd, cv, float(np.median(f))


def _same(a: float, b: float) -> bool:
    return a == b or (np.isnan(a) and np.isnan(b))


def test_side_stats_are_numpys_on_random_columns() -> None:
    rng = np.random.default_rng(11)
    for n in (0, 1, 2, 3, 7, 8, 9, 15, 16, 17, 127, 128, 129, 130, 255, 300, 1000, 8192):
        columns = rng.normal(rng.normal(0, 50, (4, 1)), rng.uniform(1e-3, 20, (4, 1)), (4, n))
        columns *= 10.0 ** rng.integers(-5, 5, (4, 1))
        columns[0, rng.random(n) < 0.3] = np.nan
        columns[1, rng.random(n) < 0.05] = np.inf
        columns[1, rng.random(n) < 0.05] = -np.inf
        columns[2] = np.round(columns[2], 0)  # ties
        columns[3, : n // 2] = 0.0
        columns[3, n // 2 : n // 2 + 3] = -0.0  # a tie of both zeros
        rows = np.stack([rng.random(n) < 0.5, rng.random(n) < 0.95, np.ones(n, dtype=bool)])
        found = side_stats(np.ascontiguousarray(columns), rows)
        assert found.shape == (4, 3, 5)
        for p in range(4):
            for s in range(3):
                expected = _numpy(columns[p][rows[s]])
                assert all(
                    _same(float(got), want) for got, want in zip(found[p, s], expected, strict=True)
                ), (n, p, s, found[p, s], expected)


def test_a_summary_of_more_strides_than_the_kernel_takes_is_numpys_too() -> None:
    """Over 8,192 strides (a long recording) the summary's statistics are NumPy's own."""
    rng = np.random.default_rng(3)
    n = 9000
    x = rng.normal(1.1, 0.1, n)
    x[rng.random(n) < 0.1] = np.nan
    side = np.where(rng.random(n) < 0.5, "left", "right").astype(object)
    use = rng.random(n) < 0.97
    table = summarise({"stride_time": x}, {}, {"stride_time": "s"}, side, use, ["stride_time"])
    for k, rows in enumerate((use & (side == "left"), use & (side == "right"), use)):
        n_k, mean, sd, cv, median = _numpy(x[rows])
        assert table["n"][k] == n_k and table["mean"][k] == mean and table["sd"][k] == sd
        assert table["cv_pct"][k] == cv and table["median"][k] == median
