#!/usr/bin/env python3
"""Writes the picture of docs/python.md ("Render"): UavEnv("ENV-IV", render_mode="rgb_array")
flown by the apf baseline, rendered after --steps steps, saved as a PNG (numpy and zlib only).

    PYTHONPATH=build/tools/python python3 tests/python/render_picture.py docs/img/python-render.png
"""
import argparse
import struct
import zlib

import numpy as np

import sdnav


def write_png(path, rgb):
    """An 8-bit RGB PNG of an (H, W, 3) uint8 array."""
    height, width, _ = rgb.shape
    raw = b"".join(b"\x00" + rgb[y].tobytes() for y in range(height))  # filter type 0 per row

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def flight_frame(preset="ENV-IV", seed=5, steps=70):
    env = sdnav.UavEnv(preset, render_mode="rgb_array")
    policy = sdnav.baseline_policy("apf", env)
    obs, _ = env.reset(seed=seed)
    for _ in range(steps):
        obs, _, terminated, truncated, _ = env.step(policy(obs))
        if terminated or truncated:
            break
    return env.render()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out")
    parser.add_argument("--preset", default="ENV-IV")
    parser.add_argument("--seed", type=int, default=5)
    parser.add_argument("--steps", type=int, default=70)
    args = parser.parse_args()
    write_png(args.out, flight_frame(args.preset, args.seed, args.steps))


if __name__ == "__main__":
    main()
