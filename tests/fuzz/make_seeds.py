#!/usr/bin/env python3
"""Writes seeds/extract/*: inputs for fuzz_extract in its byte layout (see fuzz_extract.cpp):
settings byte, frames_per_cluster, min_cluster_frames, method byte (even: the paper's pipeline,
odd: registry method (byte / 2) % count), key count + 16, joint count, per joint (parent byte for
non-roots) and layout byte, scale index, frame-time index, then int16 big-endian values, then (optional) one reading byte:
bit 0 the Euler filter, bit 1 the glitch bridge, bit 2 Eq. 1's rotation reading."""
import math
import os
import struct

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "seeds", "extract")


def seed(settings, joints, scale, frame_time, frames, motion, method=0, keys=16, reading=None):
    out = bytearray([settings, 24, 24, method, keys, joints - 1])
    columns = 3
    for j in range(joints):
        if j:
            out.append(j - 1)
        out.append(3 + 4 * (j % 6))  # three rotations, order by joint
        columns += 3
    out += bytes([scale, frame_time])
    for f in range(frames):
        for c in range(columns):
            out += struct.pack(">h", max(-32768, min(32767, int(motion(f, c)))))
    if reading is not None:
        out.append(reading)
    return bytes(out)


os.makedirs(HERE, exist_ok=True)
seeds = {
    "walk_like.bin": seed(0, 4, 3, 0, 250, lambda f, c: 40 * math.sin(f / 20 + c)),
    "steps.bin": seed(0, 3, 3, 0, 200, lambda f, c: 30 * (f // 50) + c),
    "constant.bin": seed(0, 2, 3, 0, 100, lambda f, c: 7 * c),
    "wrap.bin": seed(2, 2, 5, 1, 150, lambda f, c: (f * 7) % 360 - 180),
    "pose_space.bin": seed(16, 3, 3, 2, 180, lambda f, c: 50 * math.sin(f / 9) * (c % 3)),
    "three_frames.bin": seed(0, 2, 3, 0, 3, lambda f, c: f * 10 + c),
    "huge.bin": seed(0, 2, 7, 0, 60, lambda f, c: 32000 * math.cos(f + c)),
    "empty.bin": seed(0, 1, 3, 0, 0, lambda f, c: 0),
    "uniform_10.bin": seed(0, 3, 3, 0, 200, lambda f, c: 40 * math.sin(f / 15 + c), 1, 26),
    "saliency_8.bin": seed(0, 3, 3, 0, 200, lambda f, c: 40 * math.sin(f / 15 + c), 3, 24),
    "method_own_count.bin": seed(0, 3, 3, 0, 150, lambda f, c: 20 * math.cos(f / 7 + c), 5, 0),
    # As the commands read real clips: continuous angles, glitches bridged, rotation distance.
    "walk_like_real_data.bin": seed(0, 4, 3, 0, 250, lambda f, c: 40 * math.sin(f / 20 + c), reading=7),
    "wrap_real_data.bin": seed(2, 2, 5, 1, 150, lambda f, c: (f * 7) % 360 - 180, reading=7),
    "huge_real_data.bin": seed(0, 2, 7, 0, 60, lambda f, c: 32000 * math.cos(f + c), reading=7),
    "pose_space_real_data.bin": seed(16, 3, 3, 2, 180, lambda f, c: 50 * math.sin(f / 9) * (c % 3), reading=7),
}
for name, data in seeds.items():
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)
print(f"{len(seeds)} seeds in {HERE}")
