"""Finding a GaitWatch card's header blocks (``find_header_blocks``) against a block-by-block
reading of the same fields with :mod:`struct`, on cards with planted headers and noise."""

from __future__ import annotations

import struct

import numpy as np

from gaitscope.readers._gaitwatch_sd import find_header_blocks

RATES = (50, 100, 200, 400)


def _headers_by_struct(card: bytes) -> list[int]:
    """The header rule written out per block: NChannels (byte 3) in 1…64, NSamples (u32 at
    18) > 0, firstBlock (u32 at 22) = the block's own number, lastBlock (u32 at 26) after it,
    SampFreq (u16 at 46) a GaitWatch rate; a header inside an earlier one's data is data."""
    found: list[int] = []
    covered_until = -1
    for b in range(len(card) // 512):
        block = card[b * 512 : (b + 1) * 512]
        n_values, first, last = struct.unpack_from("<III", block, 18)
        (rate,) = struct.unpack_from("<H", block, 46)
        is_header = (
            1 <= block[3] <= 64 and n_values > 0 and first == b and last > first and rate in RATES
        )
        if is_header and b > covered_until:
            found.append(b)
            covered_until = last
    return found


def _plant(card: bytearray, b: int, last: int, *, n_ch: int = 15, rate: int = 200,
           n_values: int = 1000) -> None:  # fmt: skip
    at = b * 512
    card[at + 3] = n_ch
    struct.pack_into("<III", card, at + 18, n_values, b, last)
    struct.pack_into("<H", card, at + 46, rate)


def test_header_blocks_are_those_a_block_by_block_reading_finds() -> None:
    rng = np.random.default_rng(7)
    n = 3000
    card = bytearray(rng.integers(0, 256, n * 512, dtype=np.uint8).tobytes())
    _plant(card, 1, 400)
    _plant(card, 200, 300)  # inside the first recording's data: not a header
    _plant(card, 401, 0xFFFFFFFF)  # lastBlock at the u32's top: covers the rest
    _plant(card, 10, 5)  # lastBlock before firstBlock
    _plant(card, 450, 460)  # covered by block 401's recording
    card2 = bytearray(card)
    _plant(card2, 401, 900)
    _plant(card2, 901, 950, n_ch=64, rate=400)
    _plant(card2, 951, 999, n_ch=0)  # no channels
    _plant(card2, 1001, 1100, n_ch=65)  # too many channels
    _plant(card2, 1200, 1300, rate=150)  # not a GaitWatch rate
    _plant(card2, 1400, 1500, n_values=0)  # empty
    _plant(card2, 1600, 1700, n_values=0xFFFFFFFF)
    for image in (card, card2):
        blocks = np.frombuffer(bytes(image), dtype=np.uint8).reshape(n, 512)
        expected = _headers_by_struct(bytes(image))
        assert find_header_blocks(blocks) == expected
        wide = np.zeros((n, 1024), dtype=np.uint8)
        wide[:, :512] = blocks
        assert find_header_blocks(wide[:, :512]) == expected  # blocks that are a strided view
    assert _headers_by_struct(bytes(card)) == [1, 401]
    assert _headers_by_struct(bytes(card2)) == [1, 401, 901, 1600]


def test_no_blocks_no_headers() -> None:
    assert find_header_blocks(np.zeros((0, 512), dtype=np.uint8)) == []
