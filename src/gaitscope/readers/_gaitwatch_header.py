"""The GaitWatch file header, shared by the microSD image and the downloaded ``.mat`` file.

On the card the header is one little-endian 512-byte block::

    @0  u16 length          @2  u8 version        @3  u8 NChannels
    @4  7 x u8 time_begin   @11 7 x u8 time_end   (sec, min, hour, unused, day, month, year-2000)
    @18 u32 NSamples        (int16 values in all, samples x channels)
    @22 u32 firstBlock      (this header's block; data are firstBlock+1 ... lastBlock)
    @26 u32 lastBlock       @30 u16 FileNumber    @32 10-char Fileprefix (zero bytes stripped)
    @42 u16 TrigInt         @44 u16 TrigDur       (both in 1.9531 ms units)
    @46 u16 SampFreq        @48 u8 RecMode
    @49 4 x u8 Mag_set      @53 4 x u8 ACC_set    @57 4 x u8 IMU_set
    @61 ChannelNames        (10 characters per channel)
"""

from __future__ import annotations

import struct
from dataclasses import asdict, dataclass, field
from datetime import datetime
from typing import Any

from gaitscope.exceptions import ReadError

BLOCK_SIZE = 512
VALUES_PER_BLOCK = BLOCK_SIZE // 2
SAMPLING_RATES_HZ = (50, 100, 200, 400)
#: Units of TrigInt and TrigDur, in seconds (1.9531 ms).
TRIGGER_TICK_S = 1.9531e-3
CHANNEL_NAME_LENGTH = 10
_FIXED = struct.Struct("<HBB7B7BIIIH10sHHHB4B4B4B")
assert _FIXED.size == 61


def _clock(raw: tuple[int, ...]) -> datetime | None:
    sec, minute, hour, _unused, day, month, year = raw
    try:
        return datetime(2000 + year, month, day, hour, minute, sec)
    except ValueError:
        return None


@dataclass(frozen=True)
class GaitWatchHeader:
    """Fields of a GaitWatch header, as written by the logger."""

    length: int
    version: int
    n_channels: int
    time_begin: tuple[int, ...]
    time_end: tuple[int, ...]
    n_values: int
    first_block: int
    last_block: int
    file_number: int
    prefix: str
    trig_int: int
    trig_dur: int
    samp_freq: int
    rec_mode: int
    mag_set: tuple[int, ...] = (0, 0, 0, 0)
    acc_set: tuple[int, ...] = (0, 0, 0, 0)
    imu_set: tuple[int, ...] = (0, 0, 0, 0)
    channel_names: tuple[str, ...] = field(default=())

    @property
    def start_time(self) -> datetime | None:
        """Wall-clock time of the first sample, when the clock bytes form a valid date."""
        return _clock(self.time_begin)

    @property
    def end_time(self) -> datetime | None:
        """Wall-clock time at the end of the recording, when valid."""
        return _clock(self.time_end)

    @property
    def n_samples(self) -> int:
        """Samples per channel (NSamples counts int16 values over all channels)."""
        return self.n_values // self.n_channels

    def validate(self, path: Any, where: str) -> None:
        """Raise :class:`ReadError` when the fields contradict each other."""
        if not 1 <= self.n_channels <= 64:
            raise ReadError(path, f"NChannels is {self.n_channels}; expected 1 to 64", where)
        if self.samp_freq not in SAMPLING_RATES_HZ:
            rates = ", ".join(map(str, SAMPLING_RATES_HZ))
            raise ReadError(
                path, f"SampFreq is {self.samp_freq}; expected one of {rates} Hz", where
            )
        if self.n_values % self.n_channels:
            raise ReadError(
                path,
                f"header inconsistent with the data: NSamples {self.n_values} is not a multiple "
                f"of NChannels {self.n_channels}",
                where,
            )

    def to_dict(self) -> dict[str, Any]:
        """JSON-friendly fields plus derived times and trigger settings in seconds."""
        d = asdict(self)
        for key in ("time_begin", "time_end", "mag_set", "acc_set", "imu_set", "channel_names"):
            d[key] = list(d[key])
        d["start_time"] = self.start_time.isoformat() if self.start_time else None
        d["end_time"] = self.end_time.isoformat() if self.end_time else None
        d["trig_int_s"] = self.trig_int * TRIGGER_TICK_S
        d["trig_dur_s"] = self.trig_dur * TRIGGER_TICK_S
        return d

    def pack(self) -> bytes:
        """The 512-byte header block (used by the simulator's card writer)."""
        fixed = _FIXED.pack(
            self.length,
            self.version,
            self.n_channels,
            *self.time_begin,
            *self.time_end,
            self.n_values,
            self.first_block,
            self.last_block,
            self.file_number,
            self.prefix.encode("ascii")[:10].ljust(10, b"\0"),
            self.trig_int,
            self.trig_dur,
            self.samp_freq,
            self.rec_mode,
            *self.mag_set,
            *self.acc_set,
            *self.imu_set,
        )
        names = b"".join(
            n.encode("ascii")[:CHANNEL_NAME_LENGTH].ljust(CHANNEL_NAME_LENGTH, b"\0")
            for n in self.channel_names
        )
        block = fixed + names
        if len(block) > BLOCK_SIZE:
            raise ValueError("too many channel names for one header block")
        return block.ljust(BLOCK_SIZE, b"\0")

    @classmethod
    def unpack(cls, block: bytes) -> GaitWatchHeader:
        """Parse a 512-byte header block (no validation)."""
        f = _FIXED.unpack_from(block, 0)
        n_channels = f[2]
        names = []
        for c in range(n_channels):
            start = 61 + CHANNEL_NAME_LENGTH * c
            raw = block[start : start + CHANNEL_NAME_LENGTH]
            if len(raw) < CHANNEL_NAME_LENGTH:
                break
            names.append(raw.split(b"\0")[0].decode("latin-1").strip())
        return cls(
            length=f[0],
            version=f[1],
            n_channels=n_channels,
            time_begin=tuple(f[3:10]),
            time_end=tuple(f[10:17]),
            n_values=f[17],
            first_block=f[18],
            last_block=f[19],
            file_number=f[20],
            prefix=f[21].split(b"\0")[0].decode("latin-1").strip(),
            trig_int=f[22],
            trig_dur=f[23],
            samp_freq=f[24],
            rec_mode=f[25],
            mag_set=tuple(f[26:30]),
            acc_set=tuple(f[30:34]),
            imu_set=tuple(f[34:38]),
            channel_names=tuple(names),
        )
