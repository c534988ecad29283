"""Imports a BVH file into Blender and prints what came in, as one JSON line.

Run headless:

    blender --background --factory-startup --python tests/blender/import_bvh.py -- FILE.bvh [FRAME ...]

FRAME are 0-based BVH frames whose posed bone positions are reported (Blender frame
1 + FRAME). The line printed starts with ``GAITWAVE_BVH_JSON `` and holds:

- ``bones``: every bone of the imported armature, in armature order, with its ``parent``
  (or null) and its rest ``head`` and ``tail`` in world coordinates (Blender's, Z up);
- ``frameRange``: the imported action's first and last frame;
- ``fps``: the scene's frame rate after the import (``render.fps / render.fps_base``);
- ``sceneFrames``: the scene's ``frame_start`` and ``frame_end``;
- ``poses``: for each FRAME asked, every bone's posed ``head`` and ``tail`` in world
  coordinates.

Debian's Blender 3.4 opens BVH files with mode "rU", which its Python 3.11 refuses: the
``open`` builtin is wrapped here to drop the ``U`` before the importer runs.
"""

import builtins
import json
import sys

import bpy

_builtin_open = builtins.open


def _open_without_u(file, mode="r", *args, **kwargs):
    if isinstance(mode, str) and "U" in mode:
        mode = mode.replace("U", "") or "r"
    return _builtin_open(file, mode, *args, **kwargs)


builtins.open = _open_without_u


def vec(v):
    return [float(v[0]), float(v[1]), float(v[2])]


def main(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    if not args:
        raise SystemExit("usage: blender --background --python import_bvh.py -- FILE.bvh [FRAME ...]")
    path = args[0]
    frames = [int(a) for a in args[1:]]

    result = bpy.ops.import_anim.bvh(
        filepath=path,
        update_scene_fps=True,
        update_scene_duration=True,
    )
    if "FINISHED" not in result:
        raise SystemExit("the BVH import did not finish: %r" % (result,))

    arm = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
    world = arm.matrix_world
    bones = [
        {
            "name": b.name,
            "parent": b.parent.name if b.parent else None,
            "head": vec(world @ b.head_local),
            "tail": vec(world @ b.tail_local),
        }
        for b in arm.data.bones
    ]
    action = arm.animation_data.action
    scene = bpy.context.scene
    poses = {}
    for f in frames:
        scene.frame_set(1 + f)
        poses[str(f)] = {
            pb.name: {"head": vec(world @ pb.head), "tail": vec(world @ pb.tail)}
            for pb in arm.pose.bones
        }
    out = {
        "bones": bones,
        "frameRange": [float(action.frame_range[0]), float(action.frame_range[1])],
        "fps": scene.render.fps / scene.render.fps_base,
        "sceneFrames": [scene.frame_start, scene.frame_end],
        "poses": poses,
    }
    print("GAITWAVE_BVH_JSON " + json.dumps(out))
    sys.stdout.flush()


main(sys.argv)
