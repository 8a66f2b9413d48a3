# Shared by cycles_frame.py and cycles_multi.py: textures filtered in linear values, and the
# surface models both renderers can share built from Cycles nodes (Lambert, ov9d's).
import sys

import bpy
import numpy as np


def linear_float_textures():
    # Blender's 8-bit sRGB images replaced by float copies decoded to linear, so that Cycles
    # filters texels in linear values as ov9d does (Cycles filters an 8-bit sRGB texture's
    # encoded values and decodes after, which darkens high-contrast edges).
    for img in [i for i in bpy.data.images if not i.is_float and i.size[0] > 0]:
        px = np.empty(len(img.pixels), dtype=np.float32)
        img.pixels.foreach_get(px)
        px = px.reshape(-1, img.channels)
        if img.colorspace_settings.name == "sRGB":
            rgb = px[:, :3]
            px[:, :3] = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
        if img.channels != 4:
            rgb = px[:, :3] if img.channels >= 3 else np.repeat(px[:, :1], 3, axis=1)
            px = np.concatenate([rgb, np.ones((len(px), 1), np.float32)], axis=1)
        lin = bpy.data.images.new(img.name + " linear", img.size[0], img.size[1], alpha=True,
                                  float_buffer=True)
        lin.colorspace_settings.name = "Linear"
        lin.pixels.foreach_set(px.ravel())
        img.user_remap(lin)


def ov9d_surface(nt, p):
    # S, the specular lobe's weight: Schlick's Fresnel at the view angle.
    if p.inputs["Metallic"].is_linked or p.inputs["Metallic"].default_value > 0:
        sys.exit("--ov9d-material takes dielectrics only (Metallic 0)")
    f0 = 0.08 * p.inputs["Specular"].default_value
    facing = nt.nodes.new("ShaderNodeLayerWeight"); facing.inputs["Blend"].default_value = 0.5
    pow5 = nt.nodes.new("ShaderNodeMath"); pow5.operation = "POWER"; pow5.inputs[1].default_value = 5.0
    nt.links.new(facing.outputs["Facing"], pow5.inputs[0])
    s = nt.nodes.new("ShaderNodeMath"); s.operation = "MULTIPLY_ADD"
    s.inputs[1].default_value = 1.0 - f0; s.inputs[2].default_value = f0
    nt.links.new(pow5.outputs[0], s.inputs[0])
    d = nt.nodes.new("ShaderNodeBsdfDiffuse"); d.inputs["Roughness"].default_value = 0.0
    g = nt.nodes.new("ShaderNodeBsdfGlossy"); g.distribution = "GGX"
    g.inputs["Color"].default_value = (1, 1, 1, 1)
    rough = p.inputs["Roughness"]
    if rough.is_linked:
        nt.links.new(rough.links[0].from_socket, g.inputs["Roughness"])
    else:
        g.inputs["Roughness"].default_value = max(0.03, rough.default_value)  # ov9d's floor
    mix = nt.nodes.new("ShaderNodeMixShader")
    nt.links.new(s.outputs[0], mix.inputs["Fac"])
    nt.links.new(d.outputs["BSDF"], mix.inputs[1]); nt.links.new(g.outputs["BSDF"], mix.inputs[2])
    return d, mix


def replace_principled(make_surface):
    # Every Principled BSDF but emitters' replaced by make_surface(node_tree, principled), which
    # returns the node to feed the same base colour and the node whose output takes the BSDF's
    # place.
    for mat in [m for m in bpy.data.materials if m.use_nodes]:
        nt = mat.node_tree
        for p in [n for n in nt.nodes if n.type == "BSDF_PRINCIPLED"]:
            if any(p.inputs["Emission"].default_value[:3]):
                continue  # an emitter (the multi-object room's ceiling panel) keeps its own
            coloured, out = make_surface(nt, p)
            base = p.inputs["Base Color"]
            if base.is_linked:
                nt.links.new(base.links[0].from_socket, coloured.inputs["Color"])
            else:
                coloured.inputs["Color"].default_value = base.default_value
            for link in list(p.outputs["BSDF"].links):
                nt.links.new(out.outputs[0], link.to_socket)
            nt.nodes.remove(p)


def lambert_surface(nt, p):
    # Cycles' Diffuse BSDF at roughness 0 is Lambert.
    d = nt.nodes.new("ShaderNodeBsdfDiffuse")
    d.inputs["Roughness"].default_value = 0.0
    return d, d
