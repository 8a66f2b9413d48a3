# Anchor: Blender's rigid-body world (Bullet inside Blender, what BlenderProc settles its BOP
# scenes with) on a scene that bench_physics wrote: the same convex hulls (vertices about each
# body's centre of mass, metres), starting poses, room, margin, friction, damping, substeps and
# solver iterations, simulated for the same number of seconds ov9d simulated.
# Usage: blender -b --factory-startup --python blender_physics.py -- SCENE.json
# Prints `BLENDER_PHYSICS setup_s=… bake_s=… frames=… max_speed_mm_s=… max_angular_rad_s=…`
# where the speeds are each body's over the last simulated second (its rest test).
import bpy, bmesh, json, math, sys, time, mathutils

argv = sys.argv[sys.argv.index("--") + 1:]
scene_file = argv[0]
t0 = time.time()
with open(scene_file) as f:
    spec = json.load(f)
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
s = spec["settings"]
fps = int(round(1 / s["frame_s"]))
scene.render.fps = fps
frames = int(math.ceil(spec["simulate_s"] * fps))
scene.frame_start, scene.frame_end = 1, frames + 1
bpy.ops.rigidbody.world_add()
world = scene.rigidbody_world
world.substeps_per_frame = s["substeps"]
world.solver_iterations = s["solver_iterations"]
world.point_cache.frame_start, world.point_cache.frame_end = 1, frames + 1


def add_object(name, vertices, matrix):
    mesh = bpy.data.meshes.new(name)
    bm = bmesh.new()
    for v in vertices:
        bm.verts.new(v)
    bmesh.ops.convex_hull(bm, input=bm.verts)
    bm.to_mesh(mesh)
    bm.free()
    obj = bpy.data.objects.new(name, mesh)
    scene.collection.objects.link(obj)
    obj.matrix_world = mathutils.Matrix(matrix)
    return obj


def enable_rigid_body(obj, passive):
    bpy.context.view_layer.objects.active = obj
    obj.select_set(True)
    bpy.ops.rigidbody.object_add()
    rb = obj.rigid_body
    rb.type = "PASSIVE" if passive else "ACTIVE"
    rb.collision_shape = "BOX" if passive else "CONVEX_HULL"
    rb.use_margin = True
    rb.collision_margin = s["margin_m"]
    rb.friction = s["friction"]
    rb.restitution = 0
    if not passive:
        rb.mass = s["mass_kg"]
        rb.linear_damping = s["linear_damping"]
        rb.angular_damping = s["angular_damping"]
    obj.select_set(False)


def add_box(name, centre, half):
    x, y, z = half
    corners = [(sx * x, sy * y, sz * z) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    obj = add_object(name, corners, mathutils.Matrix.Translation(centre))
    enable_rigid_body(obj, passive=True)


room = spec["room"]
half, height, t = room["floor_half_extent_m"], room["wall_height_m"], room["wall_thickness_m"]
# ov9d's floor is an infinite plane; a 40 m slab is as good for bodies that stay near the room.
add_box("floor", (0, 0, -0.5), (20, 20, 0.5))
for axis in range(2):
    for side in (-1, 1):
        centre = [0, 0, height / 2]
        centre[axis] = side * (half + t / 2)
        extent = [half + t, half + t, height / 2]
        extent[axis] = t / 2
        add_box("wall", tuple(centre), tuple(extent))
bodies = []
for b in spec["bodies"]:
    obj = add_object(b["name"], b["hull_vertices_m"], b["world_from_com"])
    enable_rigid_body(obj, passive=False)
    bodies.append(obj)
bpy.context.view_layer.update()

t1 = time.time()
with bpy.context.temp_override(scene=scene, point_cache=world.point_cache):
    bpy.ops.ptcache.bake(bake=True)
t2 = time.time()


def poses_at(frame):
    scene.frame_set(frame)
    return [o.matrix_world.copy() for o in bodies]


last, before = poses_at(frames + 1), poses_at(max(1, frames + 1 - fps))
span_s = (frames + 1 - max(1, frames + 1 - fps)) / fps
speed = max((a.translation - b.translation).length for a, b in zip(last, before)) / span_s
angle = max(
    (b.to_quaternion().rotation_difference(a.to_quaternion())).angle for a, b in zip(last, before)
) / span_s
print("BLENDER_PHYSICS setup_s=%.3f bake_s=%.3f frames=%d max_speed_mm_s=%.3f "
      "max_angular_rad_s=%.4f" % (t1 - t0, t2 - t1, frames, speed * 1000, angle))
