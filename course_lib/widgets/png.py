"""The PNG encoder of the explorers' frames: unfiltered rows, deflated by ISA-L when it is
installed."""

from __future__ import annotations

import numpy as np


def deflate_function():
    """The function that compresses a frame's rows into a zlib stream (RFC 1950): ISA-L's
    (package ``isal``, a course dependency) when it imports, else the standard library's. At level
    1 ISA-L takes about a sixth of zlib's time on an explorer's frame (0.5 against 3.2 ms for
    760 x 360 pixels) for a stream a tenth smaller; any zlib decoder reads either."""
    global _DEFLATE
    if _DEFLATE is None:
        try:
            from isal.isal_zlib import compress
        except (
            ImportError
        ):  # pragma: no cover - isal is a dependency; a platform without it still works
            from zlib import compress
        _DEFLATE = compress
    return _DEFLATE


_DEFLATE = None


def encode_png(pixels, level=1):
    """PNG bytes of an 8-bit RGB or RGBA image, every row unfiltered, deflated at ``level``.

    PNG layout (ISO/IEC 15948): the signature, an IHDR chunk (width, height, bit depth 8, colour
    type 2 for RGB or 6 for RGBA, no interlace), one IDAT chunk holding the zlib stream of the
    rows, each preceded by its filter type 0, and IEND; each chunk is its length, type, data and
    the CRC-32 of type and data. The stream comes from :func:`deflate_function`.

    Parameters
    ----------
    pixels : ndarray of uint8, shape (height, width, 3) or (height, width, 4)
    level : int, compression level 0..3 (the levels that both ISA-L and zlib have)

    >>> data = encode_png(np.zeros((1, 2, 3), dtype=np.uint8))
    >>> data[:8], data[12:16], data[-8:-4]
    (b'\\x89PNG\\r\\n\\x1a\\n', b'IHDR', b'IEND')
    """
    import struct
    import zlib

    pixels = np.asarray(pixels)
    if (
        pixels.dtype != np.uint8
        or pixels.ndim != 3
        or pixels.shape[2] not in (3, 4)
        or 0 in pixels.shape[:2]
    ):
        raise ValueError(
            "A PNG frame must be a non-empty uint8 array of shape (height, width, 3 or 4); "
            f"got dtype {pixels.dtype} and shape {pixels.shape}."
        )
    if isinstance(level, bool) or not isinstance(level, (int, np.integer)) or not 0 <= level <= 3:
        raise ValueError(f"The compression level must be an integer from 0 to 3; got {level!r}.")
    height, width, channels = pixels.shape
    rows = np.zeros((height, 1 + width * channels), dtype=np.uint8)
    rows[:, 1:] = pixels.reshape(height, width * channels)

    def chunk(kind, data):
        return (
            struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
        )

    header = struct.pack(">IIBBBBB", width, height, 8, 2 if channels == 3 else 6, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"IDAT", deflate_function()(rows, int(level)))
        + chunk(b"IEND", b"")
    )
