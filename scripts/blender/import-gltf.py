# Imports glTF files with Blender's own glTF importer, headless, one empty scene per file,
# and prints what Blender made of each as one JSON line:
#   /usr/bin/blender -b --factory-startup --python-exit-code 1 --python scripts/blender/import-gltf.py -- FILE.glb ...
# Run it with a clean environment (env -i PATH=/usr/bin:/bin ...): the importer needs numpy,
# which Blender looks for through the first python3 on PATH.
# Exits 1 when an import fails or makes no objects.
import json
import struct
import sys

import numpy

# Debian 12's Blender 3.4 importer still names numpy.bool, an alias NumPy 1.24 removed.
if "bool" not in vars(numpy):
    numpy.bool = bool

import bpy  # noqa: E402


def frame_rate(path):
    """asset.extras.fps of a .glb (animconv's animation.glb carries it), else None."""
    with open(path, "rb") as f:
        header = f.read(20)
        if len(header) < 20 or header[:4] != b"glTF":
            return None
        length = struct.unpack("<I", header[12:16])[0]
        extras = json.loads(f.read(length)).get("asset", {}).get("extras", {})
    return extras.get("fps")


def import_one(path):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    # The importer places keys at seconds times the scene's frame rate: use the file's.
    fps = frame_rate(path)
    if fps:
        bpy.context.scene.render.fps = round(fps)
        bpy.context.scene.render.fps_base = round(fps) / fps
    result = bpy.ops.import_scene.gltf(filepath=path)
    actions = list(bpy.data.actions)
    keys = sum(len(c.keyframe_points) for a in actions for c in a.fcurves)
    frames = [a.frame_range for a in actions]
    return {
        "file": path,
        "result": sorted(result),
        "objects": len(bpy.data.objects),
        "meshes": len(bpy.data.meshes),
        "materials": len(bpy.data.materials),
        "shapeKeys": sum(len(k.key_blocks) for k in bpy.data.shape_keys),
        "actions": len(actions),
        "fcurves": sum(len(a.fcurves) for a in actions),
        "keyframes": keys,
        "lastFrame": max((f[1] for f in frames), default=0),
    }


def main():
    files = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    ok = bool(files)
    for path in files:
        try:
            info = import_one(path)
        except Exception as e:  # the importer raises on files it rejects
            info = {"file": path, "error": str(e)}
        ok = ok and "error" not in info and info["result"] == ["FINISHED"] and info["objects"] > 0
        print("gltf-import " + json.dumps(info), flush=True)
    sys.exit(0 if ok else 1)


main()
