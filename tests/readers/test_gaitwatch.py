"""GaitWatch .mat (v5, v7.3) and microSD image reading, checked against the format spec."""

from __future__ import annotations

from datetime import datetime
from pathlib import Path

import h5py
import numpy as np
import pytest

import gaitscope
from gaitscope.exceptions import ReadError
from gaitscope.readers import list_sd_recordings
from tests.readers.gaitwatch_files import card_image, header_block, smooth_data, write_mat_v5

N = 1000


def _check_channel_map(rec: gaitscope.Recording, data: np.ndarray) -> None:
    """Channel map of the lab's manual (1-based): see the device description."""
    col = lambda k: data[:, k - 1]  # noqa: E731
    np.testing.assert_array_equal(rec.raw("right_shank", "gyr")["y"], col(1))
    np.testing.assert_array_equal(rec.raw("right_shank", "acc")["z"], col(2))
    np.testing.assert_array_equal(rec.raw("right_shank", "acc")["x"], col(3))
    np.testing.assert_array_equal(rec.raw("right_thigh", "acc")["x"], col(6))
    np.testing.assert_array_equal(rec.raw("left_shank", "gyr")["y"], col(7))
    np.testing.assert_array_equal(rec.raw("left_thigh", "acc")["z"], col(11))
    np.testing.assert_array_equal(rec.raw("left_arm", "gyr")["y"], col(13))
    np.testing.assert_array_equal(rec.raw("left_arm", "gyr")["x"], col(14))
    np.testing.assert_array_equal(rec.raw("right_arm", "gyr")["x"], col(16))
    np.testing.assert_array_equal(rec.raw("trunk", "gyr")["z"], col(17))
    np.testing.assert_array_equal(rec.raw("trunk", "gyr")["x"], col(19))
    np.testing.assert_array_equal(rec.raw("trunk", "acc")["z"], col(20))
    np.testing.assert_array_equal(rec.raw("trunk", "acc")["x"], col(22))
    assert rec.raw("right_shank", "acc").axes == ("x", "z")
    assert rec.raw("left_arm", "gyr").axes == ("x", "y")


def _check_mag_demux(rec: gaitscope.Recording, data: np.ndarray) -> None:
    v = data[:, 22].astype(float)
    mag = rec.raw("trunk", "mag")
    x_at = v < -10000
    y_at = (v >= -10000) & (v < 10000)
    z_at = (v >= 10000) & (v < 32764)
    # The resampled axes pass through their own samples, at their true times.
    np.testing.assert_allclose(mag["x"][x_at], v[x_at] + 20000)
    np.testing.assert_allclose(mag["y"][y_at], v[y_at])
    np.testing.assert_allclose(mag["z"][z_at], v[z_at] - 20000)
    native = rec.native("trunk", "mag", "z")
    assert native is not None
    np.testing.assert_allclose(native.time, np.flatnonzero(z_at) / 200.0)


def test_mat_v5_fields_channels_and_time(tmp_path: Path) -> None:
    data = smooth_data(N)
    rec = gaitscope.read(write_mat_v5(tmp_path / "GaitWatch_1301_030214_1110.mat", data))
    assert rec.device.id == "gaitwatch"
    assert rec.metadata.format == "gaitwatch-mat"
    assert rec.fs == 200.0 and rec.n_samples == N
    assert rec.duration == pytest.approx(N / 200.0)
    np.testing.assert_allclose(rec.time, np.arange(N) / 200.0)
    assert rec.start_time == datetime(2014, 2, 3, 11, 10, 5)
    assert rec.metadata.prefix == "GaitWatch" and rec.metadata.file_id == 1301
    assert rec.metadata.header["trig_int_s"] == pytest.approx(1.0, rel=1e-4)
    assert rec.metadata.header["channel_names"][0] == "ch01"
    assert len(rec.metadata.sha256) == 64
    assert rec.units == (
        "right_shank", "right_thigh", "left_shank", "left_thigh", "left_arm", "right_arm", "trunk",
    )  # fmt: skip
    _check_channel_map(rec, data)
    _check_mag_demux(rec, data)


def _write_mat_v73(path: Path, data: np.ndarray) -> Path:
    """A v7.3 file as MATLAB writes it: HDF5 with a 512-byte text userblock, arrays transposed."""
    with h5py.File(path, "w", userblock_size=512) as f:
        f.create_dataset("data", data=data.T)
        g = f.create_group("FileHeader")
        scalars = {"NChannels": 23, "NSamples": data.size, "SampFreq": 100, "FileNumber": 7,
                   "firstBlock": 0, "lastBlock": 90, "length": 291, "version": 3}  # fmt: skip
        for name, value in scalars.items():
            g.create_dataset(name, data=np.array([[value]], dtype=float))
        g.create_dataset("time_begin", data=np.array([[0, 30, 9, 0, 14, 12, 26]], dtype=float).T)
        g.create_dataset("Fileprefix", data=np.array([[ord(c)] for c in "GW"], dtype=np.uint16))
        names = np.array([[ord(c) for c in f"ch{k + 1:02d}".ljust(10)] for k in range(23)])
        g.create_dataset("ChannelNames", data=names.T.astype(np.uint16))
    with open(path, "r+b") as f:
        f.write(b"MATLAB 7.3 MAT-file, Platform: GLNXA64, HDF5 schema 1.00 .")
    return path


def test_mat_v73(tmp_path: Path) -> None:
    data = smooth_data(N)
    rec = gaitscope.read(_write_mat_v73(tmp_path / "gw73.mat", data))
    assert rec.fs == 100.0 and rec.n_samples == N
    assert rec.start_time == datetime(2026, 12, 14, 9, 30, 0)
    assert rec.metadata.prefix == "GW" and rec.metadata.file_id == 7
    assert rec.metadata.header["channel_names"][:2] == ["ch01", "ch02"]
    _check_channel_map(rec, data)


def test_sd_image_single_recording(tmp_path: Path) -> None:
    data = smooth_data(N)
    path = tmp_path / "card.img"
    path.write_bytes(card_image([data]))
    rec = gaitscope.read(path)
    assert rec.metadata.format == "gaitwatch-sd"
    assert rec.n_samples == N and rec.fs == 200.0
    assert rec.start_time == datetime(2014, 2, 3, 11, 10, 5)
    assert rec.metadata.header["n_values"] == N * 23
    assert not rec.flags("truncated")
    _check_channel_map(rec, data)
    _check_mag_demux(rec, data)


def test_sd_image_with_several_recordings(tmp_path: Path) -> None:
    first, second = smooth_data(600, seed=1), smooth_data(900, seed=2)
    path = tmp_path / "card.img"
    path.write_bytes(card_image([first, second]))
    headers = list_sd_recordings(path)
    assert [h.n_samples for h in headers] == [600, 900]
    assert headers[1].first_block == headers[0].last_block + 3
    rec = gaitscope.read(path, recording=1)
    assert rec.n_samples == 900
    _check_channel_map(rec, second)
    with pytest.raises(ReadError, match=r"recording 2 requested but the card holds 2, "
                       r"numbered from 0 \(0 to 1\)"):  # fmt: skip
        gaitscope.read(path, recording=2)


def test_truncated_image_returns_complete_samples_and_warns(tmp_path: Path) -> None:
    data = smooth_data(N)
    image = card_image([data], gap_blocks=0)
    cut = 512 * 40 + 300  # inside data block 40
    path = tmp_path / "cut.img"
    path.write_bytes(image[:cut])
    rec = gaitscope.read(path)
    complete = (cut - 512) // 2 // 23
    assert rec.n_samples == complete
    (flag,) = rec.flags("truncated")
    assert "last block incomplete" in flag.message and flag.count == N - complete
    np.testing.assert_array_equal(rec.raw("right_shank", "gyr")["y"], data[:complete, 0])


def test_inconsistent_headers_are_refused(tmp_path: Path) -> None:
    data = smooth_data(300)
    odd = tmp_path / "odd.img"
    body = np.zeros(27 * 256, "<i2").tobytes()
    odd.write_bytes(header_block(300 * 23 + 1, 0, 27) + body)
    with pytest.raises(ReadError, match=r"NSamples 6901 is not a multiple of NChannels 23"):
        gaitscope.read(odd, "gaitwatch")
    beyond = tmp_path / "beyond.img"
    beyond.write_bytes(card_image([data], gap_blocks=0)[: 512 * 10])
    with pytest.raises(ReadError, match=r"lastBlock 27 is beyond the end of the image \(10 blocks"):
        gaitscope.read(beyond, "gaitwatch")
    rate = tmp_path / "rate.mat"
    write_mat_v5(rate, data, SampFreq=123)
    with pytest.raises(ReadError, match="SampFreq is 123; expected one of 50, 100, 200, 400 Hz"):
        gaitscope.read(rate)


def test_wrong_channel_count_for_device(tmp_path: Path) -> None:
    path = write_mat_v5(tmp_path / "short.mat", smooth_data(100)[:, :20])
    with pytest.raises(ReadError, match="has 20 channels but device 'gaitwatch' expects 23"):
        gaitscope.read(path)


def test_mat_without_variables(tmp_path: Path) -> None:
    import scipy.io

    path = tmp_path / "other.mat"
    scipy.io.savemat(path, {"x": np.zeros(3)})
    with pytest.raises(ReadError, match="must hold the variables 'data' and 'FileHeader'") as e:
        gaitscope.read(path)
    assert "(this one holds 'x'); if it is another device's .mat file, pass --device" in str(
        e.value
    )


def test_empty_and_unknown_files(tmp_path: Path) -> None:
    empty = tmp_path / "empty.mat"
    empty.write_bytes(b"")
    with pytest.raises(ReadError, match="empty"):
        gaitscope.read(empty)
    junk = tmp_path / "junk.bin"
    junk.write_bytes(bytes(range(256)) * 8)
    with pytest.raises(ReadError, match="not a recording GaitScope recognises"):
        gaitscope.read(junk)
    with pytest.raises(ReadError, match="no GaitWatch header block found"):
        gaitscope.read(junk, "gaitwatch")


def test_mag_spikes_and_dropped_mux_values(tmp_path: Path) -> None:
    data = smooth_data(N)
    y_positions = np.flatnonzero(np.arange(N) % 3 == 1)
    spike_at = y_positions[100]  # one Y sample far off its neighbours
    data[spike_at, 22] += 3000
    data[[30, 31], 22] = 32767  # values in no axis range
    rec = gaitscope.read(write_mat_v5(tmp_path / "spiky.mat", data))
    mask = rec.spike_mask("trunk", "mag")
    assert mask is not None and mask.shape == (N, 3)
    # Flagged: the grid samples the cubic spline through the spike touches (two Y samples on
    # each side, exclusive), on the Y axis only.
    lo, hi = y_positions[98] + 1, y_positions[102]
    np.testing.assert_array_equal(np.flatnonzero(mask[:, 1]), np.arange(lo, hi))
    assert not mask[:, [0, 2]].any()
    (flag,) = rec.flags("mag_spikes")
    assert flag.axes == ("y",) and flag.count == hi - lo
    (dropped,) = rec.flags("dropped_values")
    assert dropped.count == 2
    raw = rec.raw("trunk", "mag")
    assert (
        raw["y"][spike_at] == data[spike_at, 22]
    )  # raw keeps the spike; derived signals replace it
