# Blender Cycles on frames that animconv-quality-bench exported (--export DIR), for
# scripts/bench.d/65-quality:
#   blender -b --factory-startup -P cycles_frames.py -- DIR FRAME WIDTH HEIGHT SPP[,SPP...] OUT
# Renders DIR/FRAME.obj with DIR/camera.json's camera and lights at each sample count, direct
# light only (no bounces), 2 threads, no denoising, no adaptive sampling, a fixed seed, and
# writes OUT/<spp>spp/FRAME.png (8-bit sRGB, the "Standard" view, as animconv's frames are).
# Prints "cycles frame FRAME SPP spp: S s" per render, the time of the render call alone.
#
# What is the same as animconv: the triangles and smooth normals as posed, each part's linear
# albedo (a diffuse BSDF), the camera, each light's place, colour and falloff (a point light
# whose power gives animconv's irradiance, with the key light's sphere radius), which lights
# cast shadows, and the ambient colour as a uniform world. What is not: the Blinn-Phong
# highlight (left out), the ambient term's 0.5 m occlusion reach (Cycles' world light has none),
# the rim light (it lights only the figures in animconv; Blender 3.4 has no light linking, so
# it is left out rather than let it light the back wall) and the background's gradient.
import json
import math
import os
import sys
import time

import bpy
from mathutils import Matrix, Vector

argv = sys.argv[sys.argv.index("--") + 1:]
folder, frame, width, height, spps, out = argv[0], argv[1], int(argv[2]), int(argv[3]), argv[4], argv[5]
rig = json.load(open(os.path.join(folder, "camera.json")))

# animconv is y up; Blender is z up: (x, y, z) -> (x, -z, y).
def blender(v):
    return Vector((v[0], -v[2], v[1]))

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
bpy.ops.wm.obj_import(filepath=os.path.join(folder, frame + ".obj"), forward_axis="NEGATIVE_Z", up_axis="Y")

# Each material: a diffuse BSDF of the MTL's albedo.
for mat in bpy.data.materials:
    mat.use_nodes = True
    nodes = mat.node_tree.nodes
    albedo = mat.diffuse_color
    principled = nodes.get("Principled BSDF")
    if principled is not None:
        albedo = principled.inputs["Base Color"].default_value
    color = tuple(albedo[:3])
    nodes.clear()
    diffuse = nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Color"].default_value = (*color, 1.0)
    output = nodes.new("ShaderNodeOutputMaterial")
    mat.node_tree.links.new(diffuse.outputs["BSDF"], output.inputs["Surface"])

# The camera: Blender's looks down its -Z with +Y up.
cam_data = bpy.data.cameras.new("camera")
cam_data.sensor_fit = "VERTICAL"
cam_data.angle = math.radians(rig["camera"]["verticalFovDegrees"])
cam = bpy.data.objects.new("camera", cam_data)
scene.collection.objects.link(cam)
forward = blender(rig["camera"]["forward"]).normalized()
up = blender(rig["camera"]["up"]).normalized()
right = forward.cross(up).normalized()
up = right.cross(forward).normalized()
m = Matrix.Identity(4)
for row in range(3):
    m[row][0], m[row][1], m[row][2] = right[row], up[row], -forward[row]
    m[row][3] = blender(rig["camera"]["eye"])[row]
cam.matrix_world = m
scene.camera = cam

# The lights: animconv's intensity I (irradiance at 1 m, per colour) lights a Lambert surface
# with albedo * I / d^2; a Cycles point light of power P gives albedo / pi * P / (4 pi d^2).
for i, l in enumerate(rig["lights"]):
    if l["figuresOnly"]:
        continue  # the rim lights only the figures; without light linking it would light the wall
    intensity = l["intensity"]
    strength = max(intensity)
    data = bpy.data.lights.new(f"light{i}", type="POINT")
    data.color = tuple(c / strength for c in intensity) if strength > 0 else (1, 1, 1)
    data.energy = 4 * math.pi * math.pi * strength
    data.shadow_soft_size = l["radius"]
    data.cycles.cast_shadow = bool(l["castsShadow"])
    light = bpy.data.objects.new(f"light{i}", data)
    light.location = blender(l["position"])
    light.visible_camera = False  # animconv's lights light the scene but are not seen
    scene.collection.objects.link(light)

world = bpy.data.worlds.new("world")
world.use_nodes = True
world.node_tree.nodes["Background"].inputs["Color"].default_value = (*rig["ambient"], 1.0)
world.node_tree.nodes["Background"].inputs["Strength"].default_value = 1.0
scene.world = world

scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.max_bounces = 0          # direct light only
scene.cycles.use_denoising = False
scene.cycles.use_adaptive_sampling = False
scene.cycles.seed = 1
scene.render.threads_mode = "FIXED"
scene.render.threads = 2
scene.render.resolution_x, scene.render.resolution_y = width, height
scene.render.resolution_percentage = 100
scene.render.image_settings.file_format = "PNG"
scene.render.image_settings.color_depth = "8"
scene.view_settings.view_transform = "Standard"

for spp in [int(s) for s in spps.split(",")]:
    scene.cycles.samples = spp
    path = os.path.join(out, f"{spp}spp", frame + ".png")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    scene.render.filepath = path
    start = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    print(f"cycles frame {int(frame)} {spp} spp: {time.perf_counter() - start:.3f} s", flush=True)
