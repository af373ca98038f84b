#!/usr/bin/env python3
"""Writes fallback.bvh: KeyScope's own small clip, shipped for scripts/run.sh when Debian's CMU
clips are not installed, and a clip with a known answer for the tests.

A 15-joint figure (centimetres, ZXY rotation order, 120 Hz, 240 frames) takes four steps. Every
channel is piecewise linear in time with its breakpoints at the frames of BREAKS, so linear
interpolation between those frames reproduces the clip exactly: the exact optimum at
len(BREAKS) keys (`keyscope extract fallback.bvh --method optimal --keys 7`) is BREAKS itself,
with Eq. 7 -infinity (JSON null). Deterministic: run it again and the file is the same.

    python3 assets/clips/make_fallback.py     (writes assets/clips/fallback.bvh beside itself)
"""
import os

BREAKS = [0, 30, 75, 110, 160, 200, 239]
FRAME_TIME = 1.0 / 120.0

# name, parent, offset (cm), channels ("root": 6, else 3 rotations)
JOINTS = [
    ("Hips", None, (0, 0, 0)),  # the root stands where its position channels put it
    ("Spine", "Hips", (0, 12, 0)),
    ("Chest", "Spine", (0, 18, 0)),
    ("Neck", "Chest", (0, 20, 0)),
    ("Head", "Neck", (0, 10, 0)),
    ("LeftArm", "Chest", (18, 16, 0)),
    ("LeftForeArm", "LeftArm", (28, 0, 0)),
    ("RightArm", "Chest", (-18, 16, 0)),
    ("RightForeArm", "RightArm", (-28, 0, 0)),
    ("LeftUpLeg", "Hips", (9, -6, 0)),
    ("LeftLeg", "LeftUpLeg", (0, -42, 0)),
    ("LeftFoot", "LeftLeg", (0, -42, 0)),
    ("RightUpLeg", "Hips", (-9, -6, 0)),
    ("RightLeg", "RightUpLeg", (0, -42, 0)),
    ("RightFoot", "RightLeg", (0, -42, 0)),
]
END_SITES = {"Head": (0, 12, 0), "LeftForeArm": (25, 0, 0), "RightForeArm": (-25, 0, 0),
             "LeftFoot": (0, -5, 14), "RightFoot": (0, -5, 14)}

# The pose at each breakpoint: (Z, X, Y) degrees per joint; the root also moves forward along z.
# Alternate steps: left leg forward / right leg forward, arms swinging against the legs.
def pose(step):
    s = 1 if step % 2 == 0 else -1
    lift = 0 if step in (0, len(BREAKS) - 1) else 1
    return {
        "Hips": (0, 0, 4 * s * lift),
        "Spine": (2 * s * lift, 3 * lift, 0),
        "Chest": (0, 2 * lift, -5 * s * lift),
        "Neck": (0, -3 * lift, 0),
        "Head": (0, 5 * lift, 3 * s * lift),
        "LeftArm": (-70, 25 * s * lift, 0),
        "LeftForeArm": (0, 0, -20 * lift - 10),
        "RightArm": (70, -25 * s * lift, 0),
        "RightForeArm": (0, 0, 20 * lift + 10),
        "LeftUpLeg": (0, -30 * s * lift, 0),
        "LeftLeg": (0, 35 * lift if s < 0 else 5 * lift, 0),
        "LeftFoot": (0, -10 * s * lift, 0),
        "RightUpLeg": (0, 30 * s * lift, 0),
        "RightLeg": (0, 35 * lift if s > 0 else 5 * lift, 0),
        "RightFoot": (0, 10 * s * lift, 0),
    }


def lerp(a, b, t):
    return a + (b - a) * t


def frame_values(frame):
    k = max(i for i in range(len(BREAKS) - 1) if BREAKS[i] <= frame) if frame < BREAKS[-1] else len(BREAKS) - 2
    t = (frame - BREAKS[k]) / (BREAKS[k + 1] - BREAKS[k])
    a, b = pose(k), pose(k + 1)
    row = [0.0, lerp(95.0 + 2.0 * (k % 2), 95.0 + 2.0 * ((k + 1) % 2), t), lerp(45.0 * k, 45.0 * (k + 1), t)]
    for name, _, _ in JOINTS:
        row += [lerp(a[name][c], b[name][c], t) for c in range(3)]
    return row


def hierarchy():
    lines = ["HIERARCHY"]
    children = {}
    for name, parent, _ in JOINTS:
        children.setdefault(parent, []).append(name)
    offsets = {name: offset for name, _, offset in JOINTS}

    def write(name, depth):
        pad = "  " * depth
        lines.append(pad + ("ROOT " if depth == 0 else "JOINT ") + name)
        lines.append(pad + "{")
        lines.append(pad + "  OFFSET %g %g %g" % offsets[name])
        if depth == 0:
            lines.append(pad + "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation")
        else:
            lines.append(pad + "  CHANNELS 3 Zrotation Xrotation Yrotation")
        for child in children.get(name, []):
            write(child, depth + 1)
        if name in END_SITES:
            lines.append(pad + "  End Site")
            lines.append(pad + "  {")
            lines.append(pad + "    OFFSET %g %g %g" % END_SITES[name])
            lines.append(pad + "  }")
        lines.append(pad + "}")

    write("Hips", 0)
    return lines


def main():
    lines = hierarchy()
    frames = BREAKS[-1] + 1
    lines += ["MOTION", "Frames: %d" % frames, "Frame Time: %.8f" % FRAME_TIME]
    for f in range(frames):
        lines.append(" ".join("%.6f" % v for v in frame_values(f)))
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "fallback.bvh")
    with open(path, "w", newline="\n") as out:
        out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
