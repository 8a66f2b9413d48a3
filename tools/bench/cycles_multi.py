# Anchor: Blender Cycles on one recipe frame that bench_multi_frame or bench_single_frame exported
# (its surfaces with the materials they render with, the point light and area lights, the
# constant world and what the camera sees instead of it, the camera), at a fixed sample count,
# CPU, 2 threads, no denoiser, no adaptive sampling unless --adaptive T (Cycles' noise threshold T,
# its automatic minimum of samples, SPP the most), a 1-pixel box filter (ov9d's) or with
# --filter bh1.5 Blackman-Harris, textures filtered in linear values (cycles_shared.py); with
# --ov9d-material, ov9d's surface model instead of the Principled BSDF (cycles_frame.py says
# which); with --lambert, a Diffuse BSDF; lights invisible to the camera.
# Usage: blender -b --factory-startup --python cycles_multi.py -- SCENE.json OUTDIR SPP
#        [--standard] [--seed N] [--filter box1|bh1.5] [--adaptive T] [--lambert | --ov9d-material]
# The argument list is cycles_frame.py's, so the same runner drives both. Prints
# `CYCLES_BENCH setup_s=… render_s=… spp=…` and writes OUTDIR/cycles.png.
import bpy, json, os, sys, time, mathutils

argv = sys.argv[sys.argv.index("--") + 1:]
scene_file, outdir, spp = argv[0], argv[1], int(argv[2])
standard_view = "--standard" in argv[3:]
seed = int(argv[argv.index("--seed") + 1]) if "--seed" in argv[3:] else 0
pixel_filter = argv[argv.index("--filter") + 1] if "--filter" in argv[3:] else "box1"
adaptive = float(argv[argv.index("--adaptive") + 1]) if "--adaptive" in argv[3:] else 0.0
if pixel_filter not in ("box1", "bh1.5"):
    sys.exit("cycles_multi.py: --filter must be box1 or bh1.5, not " + pixel_filter)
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

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cycles_shared
cycles_shared.linear_float_textures()
if "--ov9d-material" in argv[3:]:
    cycles_shared.replace_principled(cycles_shared.ov9d_surface)
elif "--lambert" in argv[3:]:
    cycles_shared.replace_principled(cycles_shared.lambert_surface)


def hidden_from_camera(obj):
    obj.visible_camera = False  # ov9d's datasets show the object, not the studio
    scene.collection.objects.link(obj)


if "point_light" in spec:
    pl = spec["point_light"]
    light_data = bpy.data.lights.new("point", type="POINT")
    light_data.energy = pl["power_w"]
    light_data.color = pl["color"]
    light_data.shadow_soft_size = 0  # ov9d's point light is a point
    light = bpy.data.objects.new("point", light_data)
    light.location = pl["position_m"]
    hidden_from_camera(light)

for i, r in enumerate(spec.get("rect_lights", [])):
    # An area light emits along its local -z, its sides along local x and y: x = u, y = -v, so
    # that -z = u x v, the side ov9d's rectangle emits towards. Cycles gives power P over area A
    # the radiance P / (4 A) (cycles_frame_scene.cpp), so P = 4 A max(radiance).
    d = bpy.data.lights.new("rect%d" % i, type="AREA")
    d.shape = "RECTANGLE"
    d.size, d.size_y = r["size_u_m"], r["size_v_m"]
    peak = max(r["radiance"])
    d.energy = 4.0 * r["size_u_m"] * r["size_v_m"] * peak
    d.color = [c / peak for c in r["radiance"]] if peak > 0 else (1, 1, 1)
    u, v = mathutils.Vector(r["axis_u"]), mathutils.Vector(r["axis_v"])
    rot = mathutils.Matrix((u, -v, -u.cross(v))).transposed()
    light = bpy.data.objects.new("rect%d" % i, d)
    light.matrix_world = mathutils.Matrix.Translation(r["centre_m"]) @ rot.to_4x4()
    hidden_from_camera(light)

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
nodes, links = world.node_tree.nodes, world.node_tree.links
lighting = nodes["Background"]
lighting.inputs["Color"].default_value = (*spec["world"]["radiance"], 1)
lighting.inputs["Strength"].default_value = 1.0
if "camera" in spec["world"]:
    # Camera rays see the recipe's background colour; every other ray the environment.
    seen = nodes.new("ShaderNodeBackground")
    seen.inputs["Color"].default_value = (*spec["world"]["camera"], 1)
    seen.inputs["Strength"].default_value = 1.0
    path = nodes.new("ShaderNodeLightPath")
    mix = nodes.new("ShaderNodeMixShader")
    links.new(path.outputs["Is Camera Ray"], mix.inputs["Fac"])
    links.new(lighting.outputs["Background"], mix.inputs[1])
    links.new(seen.outputs["Background"], mix.inputs[2])
    links.new(mix.outputs["Shader"], nodes["World Output"].inputs["Surface"])
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = spp
scene.cycles.seed = seed
scene.cycles.use_adaptive_sampling = adaptive > 0
if adaptive > 0:
    scene.cycles.adaptive_threshold = adaptive
    scene.cycles.adaptive_min_samples = 0  # Cycles' own choice: 64 at 0.01
scene.cycles.use_denoising = False
scene.cycles.max_bounces = spec["max_bounces"]
scene.cycles.sample_clamp_indirect = spec["clamp_indirect"]
if pixel_filter == "box1":
    scene.cycles.pixel_filter_type = "BOX"
    scene.cycles.filter_width = 1.0
else:  # Cycles doubles this width for Blackman-Harris: a 3-pixel window, ov9d's bh1.5
    scene.cycles.pixel_filter_type = "BLACKMAN_HARRIS"
    scene.cycles.filter_width = 1.5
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
