#!/usr/bin/env python3
"""Writes the malformed snapshots of this folder from one good snapshot (README.md lists them).

Usage: tests/data/snapshot/make_malformed.py GOOD_SNAPSHOT   (a snapshot.bin of
`erl2d run tests/fuzz/tiny.toml --trials 0`). The files are committed; rerun this only to
make them again, e.g. after a format change.
"""
import os
import struct
import sys

MAGIC = b"ERL2DSNP"


def fnv1a64(data):
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def header_layout(data):
    """Offsets of the header fields: (version_at, config_hash_at, header_checksum_at, payload_at)."""
    pos = len(MAGIC)
    version_at = pos
    pos += 4
    for _ in range(2):  # erl2d version, build fingerprint
        (n,) = struct.unpack_from("<I", data, pos)
        pos += 4 + n
    config_hash_at = pos
    pos += 8 * 3  # config hash, payload length, payload checksum
    return version_at, config_hash_at, pos, pos + 8


def reseal(data, header_checksum_at):
    """The header checksum recomputed, so only the intended damage remains."""
    return data[:header_checksum_at] + struct.pack("<Q", fnv1a64(data[:header_checksum_at])) + data[header_checksum_at + 8:]


def main():
    good = open(sys.argv[1], "rb").read()
    here = os.path.dirname(os.path.abspath(__file__))
    version_at, config_hash_at, checksum_at, payload_at = header_layout(good)
    out = {}
    out["zero_length.bin"] = b""
    out["magic_only_part.bin"] = MAGIC[:5]
    out["wrong_magic.bin"] = b"ERL2DSNQ" + good[8:]
    out["text_file.bin"] = b"[experiment]\nmethod = \"erl\"\n"
    out["future_version.bin"] = good[:version_at] + struct.pack("<I", 0xFFFF) + good[version_at + 4:]
    out["version_zero.bin"] = good[:version_at] + struct.pack("<I", 0) + good[version_at + 4:]
    out["truncated_header.bin"] = good[: checksum_at - 3]
    out["truncated_payload.bin"] = good[: payload_at + (len(good) - payload_at) // 2]
    out["trailing_bytes.bin"] = good + b"\0\0\0\0"
    flip = bytearray(good)
    flip[config_hash_at + 1] ^= 0x10
    out["bit_flipped_header.bin"] = bytes(flip)
    flip = bytearray(good)
    flip[payload_at + (len(good) - payload_at) // 3] ^= 0x01
    out["bit_flipped_payload.bin"] = bytes(flip)
    # The header's config hash changed and the header resealed: every checksum holds, but the
    # header and the payload disagree.
    other = bytearray(good)
    other[config_hash_at] ^= 0xFF
    out["config_hash_mismatch.bin"] = reseal(bytes(other), checksum_at)
    # A huge erl2d-version length: refused by its cap before any allocation.
    out["huge_header_string.bin"] = good[:version_at + 4] + struct.pack("<I", 0xFFFFFFF0) + good[version_at + 8:]
    # Damage inside the payload with both checksums recomputed: the payload reader must catch it.
    def payload_edit(offset, value):
        payload = bytearray(good[payload_at:])
        payload[offset:offset + len(value)] = value
        head = good[:config_hash_at + 16] + struct.pack("<Q", fnv1a64(bytes(payload)))
        return reseal(head + b"\0" * 8, checksum_at) + bytes(payload)
    out["payload_big_endian.bin"] = payload_edit(0, b"\0")  # cereal's endianness flag: erl2d writes 1
    out["payload_newer_class.bin"] = payload_edit(1, struct.pack("<I", 7))  # TrialSnapshot's class version
    for name, data in out.items():
        with open(os.path.join(here, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
