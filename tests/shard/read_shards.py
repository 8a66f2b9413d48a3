#!/usr/bin/env python3
"""Reads ov9d shards the way a PyTorch loader's stack does, with Python's standard library only.

usage: read_shards.py SHARD_DIR OUT_DIR

Opens every shard-*.tar with tarfile, checks that each sample's members are adjacent, extracts
every member to OUT_DIR (names are flat: <key>.<suffix>), decodes each mask.json and
mask_visib.json (COCO uncompressed RLE, column-major) with its own decoder into binary PGM
files OUT_DIR/<key>.<mask|mask_visib>.<gt>.pgm, and prints a JSON summary on stdout.
"""
import json
import pathlib
import sys
import tarfile


def decode_rle(rle):
    height, width = rle["size"]
    flat = bytearray(height * width)  # column-major
    at, value = 0, 0
    for run in rle["counts"]:
        if value:
            flat[at:at + run] = b"\xff" * run
        at += run
        value ^= 1
    if at != height * width:
        raise ValueError("RLE counts add up to %d, size %dx%d" % (at, height, width))
    rows = bytearray(height * width)
    for x in range(width):
        column = flat[x * height:(x + 1) * height]
        rows[x::width] = column
    return width, height, bytes(rows)


def main():
    shard_dir, out_dir = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    out_dir.mkdir(parents=True, exist_ok=True)
    keys, shards, members = [], 0, 0
    for shard in sorted(shard_dir.glob("shard-*.tar")):
        shards += 1
        with tarfile.open(shard, "r:") as tar:
            for info in tar:
                if not info.isfile():
                    raise ValueError("%s: %s is not a regular file" % (shard, info.name))
                key, suffix = info.name.split(".", 1)
                if not keys or keys[-1] != key:
                    if key in keys:
                        raise ValueError("%s: members of %s are not adjacent" % (shard, key))
                    keys.append(key)
                data = tar.extractfile(info).read()
                (out_dir / info.name).write_bytes(data)
                members += 1
                if suffix in ("mask.json", "mask_visib.json"):
                    for gt, rle in json.loads(data).items():
                        w, h, pixels = decode_rle(rle)
                        pgm = b"P5\n%d %d\n255\n" % (w, h) + pixels
                        name = "%s.%s.%s.pgm" % (key, suffix[:-5], gt)
                        (out_dir / name).write_bytes(pgm)
    print(json.dumps({"shards": shards, "samples": len(keys), "members": members, "keys": keys}))


if __name__ == "__main__":
    main()
