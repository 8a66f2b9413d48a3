# Anchor: Blender Cycles on one multi-object frame that bench_multi_frame exported (its room,
# ceiling panel, settled objects with the roughness and specular level the scene drew, point
# light and camera), at a fixed sample count, CPU, 2 threads, no denoiser, no adaptive sampling,
# a 1-pixel box filter (ov9d's), a black world (the room is closed).
# Usage: blender -b --factory-startup --python cycles_multi.py -- SCENE.json OUTDIR SPP
#        [--standard] [--seed N]
# The argument list is cycles_frame.py's, so the same runner drives both. Prints
# `CYCLES_BENCH setup_s=… render_s=… spp=…` and writes OUTDIR/cycles.png.
import bpy, json, sys, time, mathutils

argv = sys.argv[sys.argv.index("--") + 1:]
scene_file, outdir, spp = argv[0], argv[1], int(argv[2])
standard_view = "--standard" in argv[3:]
seed = int(argv[argv.index("--seed") + 1]) if "--seed" in argv[3:] else 0
t0 = time.time()
with open(scene_file) as f:
    spec = json.load(f)
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
# The OBJ is in Blender's frame already (z up, metres): no axis conversion.
bpy.ops.wm.obj_import(filepath=spec["obj"], forward_axis="Y", up_axis="Z")


def principled(material, m):
    material.use_nodes = True
    nodes, links = material.node_tree.nodes, material.node_tree.links
    nodes.clear()
    out = nodes.new("ShaderNodeOutputMaterial")
    bsdf = nodes.new("ShaderNodeBsdfPrincipled")
    links.new(bsdf.outputs["BSDF"], out.inputs["Surface"])
    bsdf.inputs["Base Color"].default_value = (*m["base_color"], 1)
    bsdf.inputs["Metallic"].default_value = m["metallic"]
    bsdf.inputs["Roughness"].default_value = m["roughness"]
    bsdf.inputs["Specular"].default_value = m["specular"]
    if any(m["emission"]):
        bsdf.inputs["Emission"].default_value = (*m["emission"], 1)
        bsdf.inputs["Emission Strength"].default_value = 1.0
    if "texture" in m:
        tex = nodes.new("ShaderNodeTexImage")
        tex.image = bpy.data.images.load(m["texture"])
        tint = nodes.new("ShaderNodeMixRGB")
        tint.blend_type = "MULTIPLY"
        tint.inputs["Fac"].default_value = 1.0
        tint.inputs["Color2"].default_value = (*m["base_color"], 1)
        links.new(tex.outputs["Color"], tint.inputs["Color1"])
        links.new(tint.outputs["Color"], bsdf.inputs["Base Color"])


missing = []
for name, m in spec["materials"].items():
    material = bpy.data.materials.get(name)
    if material is None:
        missing.append(name)
        continue
    principled(material, m)
if missing:
    raise SystemExit("cycles_multi.py: the OBJ has no material " + ", ".join(missing))

pl = spec["point_light"]
light_data = bpy.data.lights.new("point", type="POINT")
light_data.energy = pl["power_w"]
light_data.color = pl["color"]
light_data.shadow_soft_size = 0  # ov9d's point light is a point
light = bpy.data.objects.new("point", light_data)
light.location = pl["position_m"]
scene.collection.objects.link(light)

c = spec["camera"]
W, H = c["width"], c["height"]
cam_data = bpy.data.cameras.new("cam")
cam = bpy.data.objects.new("cam", cam_data)
scene.collection.objects.link(cam)
scene.camera = cam
scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = W, H, 100
cam_data.sensor_fit = "HORIZONTAL"
cam_data.sensor_width = 36.0
cam_data.lens = c["fx"] * 36.0 / W
# Shifts are fractions of the larger side: the optical axis lands on (cx, cy).
cam_data.shift_x = (W / 2 - c["cx"]) / max(W, H)
cam_data.shift_y = (c["cy"] - H / 2) / max(W, H)
# OpenCV's camera looks down +z with y down; Blender's down −z with y up.
cam.matrix_world = mathutils.Matrix(c["world_from_cam_opencv"]) @ mathutils.Matrix.Diagonal((1, -1, -1, 1))

world = bpy.data.worlds.new("w")
scene.world = world
world.use_nodes = True
world.node_tree.nodes["Background"].inputs[1].default_value = 0.0
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = spp
scene.cycles.seed = seed
scene.cycles.use_adaptive_sampling = False
scene.cycles.use_denoising = False
scene.cycles.max_bounces = spec["max_bounces"]
scene.cycles.sample_clamp_indirect = spec["clamp_indirect"]
scene.cycles.pixel_filter_type = "BOX"
scene.cycles.filter_width = 1.0
scene.render.threads_mode = "FIXED"
scene.render.threads = 2
if standard_view:
    scene.view_settings.view_transform = "Standard"
scene.render.dither_intensity = 0.0  # as cycles_frame.py: no noise added to the 8-bit PNG
scene.render.image_settings.file_format = "PNG"
scene.render.filepath = outdir + "/cycles.png"
t1 = time.time()
bpy.ops.render.render(write_still=True)
t2 = time.time()
print("CYCLES_BENCH setup_s=%.2f render_s=%.2f spp=%d" % (t1 - t0, t2 - t1, spp))
