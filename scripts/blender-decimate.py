# Blender's Graph Editor Decimate on one BVH clip, measured the way docs/performance.md compares
# it with `keyscope extract --method optimal --interp cubic`:
#   1. import the BVH with rotate_mode='NATIVE' (each joint keeps its own Euler order);
#   2. record the world position of every bone head and every leaf bone's tail at every frame;
#   3. decimate every F-curve in ratio mode down to KEYS keys (each curve keeps that many Bezier
#      keys with their handles), timed;
#   4. record the same positions again and report the distances, in file units.
# Blender needs a window for the Graph Editor's operators: run it under Xvfb, through
# scripts/blender-decimate.sh, which also installs Debian's blender when it is missing:
#   xvfb-run -a blender --factory-startup --python scripts/blender-decimate.py -- CLIP.bvh KEYS OUT.json
import json
import math
import sys
import time

import bpy


def arguments():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) != 3:
        raise SystemExit("usage: blender --python blender-decimate.py -- CLIP.bvh KEYS OUT.json")
    return argv[0], int(argv[1]), argv[2]


def points(armature):
    """World positions of every bone head and every leaf bone's tail, in bone order."""
    out = []
    for bone in armature.pose.bones:
        out.append((armature.matrix_world @ bone.head).copy())
        if not bone.children:
            out.append((armature.matrix_world @ bone.tail).copy())
    return out


def sample(scene, armature, first, last):
    frames = []
    for frame in range(first, last + 1):
        scene.frame_set(frame)
        frames.append(points(armature))
    return frames


def graph_editor_context():
    window = bpy.context.window_manager.windows[0]
    area = max(window.screen.areas, key=lambda a: a.width * a.height)
    area.type = "GRAPH_EDITOR"
    space = area.spaces.active
    space.dopesheet.show_only_selected = False
    space.dopesheet.show_hidden = True
    region = next(r for r in area.regions if r.type == "WINDOW")
    return window, area, region


def main():
    path, keys, out = arguments()
    # Debian's blender 3.4 runs Python 3.11, where the importer's open(path, 'rU') is an error:
    # give the importer an open that drops the old 'U' flag (text mode reads universal newlines).
    import builtins
    import io_anim_bvh.import_bvh as importer
    importer.open = lambda file, mode="r", *rest, **named: builtins.open(file, mode.replace("U", ""), *rest, **named)
    bpy.ops.import_anim.bvh(filepath=path, rotate_mode="NATIVE", update_scene_duration=True,
                            use_fps_scale=False, global_scale=1.0)
    armature = bpy.context.active_object
    scene = bpy.context.scene
    first, last = scene.frame_start, scene.frame_end
    before = sample(scene, armature, first, last)

    curves = armature.animation_data.action.fcurves
    counts = [len(c.keyframe_points) for c in curves]
    frames = max(counts)
    window, area, region = graph_editor_context()
    for c in curves:
        c.select = True
        c.hide = False
        for point in c.keyframe_points:
            point.select_control_point = True
    # The operator's factor is the share of keys it removes.
    remove = 1.0 - keys / frames
    start = time.perf_counter()
    with bpy.context.temp_override(window=window, area=area, region=region):
        bpy.ops.graph.select_all(action="SELECT")
        bpy.ops.graph.decimate(mode="RATIO", factor=remove)
    seconds = time.perf_counter() - start
    kept = [len(c.keyframe_points) for c in curves]

    after = sample(scene, armature, first, last)
    distances = [(a - b).length for fa, fb in zip(after, before) for a, b in zip(fa, fb)]
    result = {
        "clip": path,
        "frames": last - first + 1,
        "keys_asked": keys,
        "keys_per_curve_before": {"min": min(counts), "max": max(counts)},
        "keys_per_curve_after": {"min": min(kept), "max": max(kept), "mean": sum(kept) / len(kept)},
        "curves": len(curves),
        "points": len(before[0]),
        "position_mean": sum(distances) / len(distances),
        "position_max": max(distances),
        "decimate_seconds": seconds,
        "blender": bpy.app.version_string,
    }
    with open(out, "w") as f:
        json.dump(result, f, indent=2)
    print(json.dumps(result))
    bpy.ops.wm.quit_blender()


try:
    main()
except BaseException as error:  # quit with a status the wrapper sees, not a hanging window
    import traceback
    traceback.print_exc()
    sys.stdout.flush()
    import os
    os._exit(1)
