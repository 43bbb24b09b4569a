#!/usr/bin/env python3
"""Translates an RTS scene (the whole format: vv am dm sm ts ss ps se pl dl cc, the transforms
tx rx hx ux ix, models so eo io, and rv) to POV-Ray 3.7 SDL, as faithfully as POV's model allows,
so that both renderers can be timed on the same scene:

  RTS                                   POV-Ray
  camera e, d, 60° horizontal fov       perspective camera, right-handed (right -x), angle 60
  colour = k_a·I                        pigment k_d, finish ambient k_a/k_d, ambient_light I
         + k_d·I_L·(n·l)                diffuse 1 (brilliance 1)
         + k_s·I_L·(n·h)^p              specular k_s roughness 1/p (Blinn-Phong half vector)
         + k_s·trace(reflected)         reflection k_s, max_trace_level m + 1 (POV counts the eye ray)
  point light, no fall-off              light_source, rgb I
  directional light along d             light_source { -d·10^6 parallel point_at 0 }
  no gamma curve                        assumed_gamma 1
  triangles of one model and CMT        one mesh2 (smooth where every corner has a normal), declared
                                        once and placed as object { ... matrix } per instance, as rt
                                        stores a mesh once per model and CMT
  sphere under a CMT                    sphere { p, r matrix C } (the exact ellipsoid)

Usage: rts2pov.py scene.rts > scene.pov
(Only what the renderers compute is translated: the bad-input rules of RTS-SPEC §1 are not
repeated here; give it scenes that rt reads without errors.)"""
import math
import sys

IDENTITY = (1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def times(a, b):
    """Affine a·b, both 12 entries row-major (rows 1-3 of the 4x4)."""
    r = []
    for i in range(3):
        for j in range(4):
            s = a[4 * i] * b[j] + a[4 * i + 1] * b[4 + j] + a[4 * i + 2] * b[8 + j]
            if j == 3:
                s += a[4 * i + 3]
            r.append(s)
    return tuple(r)


def rotation(axis, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    if axis == 0:
        return (1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0)
    if axis == 1:
        return (c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0)
    return (c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0)


def is_identity(m):
    return all(abs(x - y) == 0 for x, y in zip(m, IDENTITY))


class Model:
    def __init__(self, name):
        self.name = name
        self.surfaces = []   # (kind, vertex indices, material, CMT)
        self.instances = []  # (name or Model, CMT)


def read(path):
    """The scene as read: vertices, models, lights, camera, settings (RTS-SPEC §1-§4)."""
    vertices, lights = [], []
    material = ((0.2, 0.2, 0.2), (1.0, 1.0, 1.0), (1.0, 1.0, 1.0), 64.0)
    settings = ('d', 's', 'a', 1, 1.0)
    camera = None
    cmt, undo = IDENTITY, []
    top = Model(None)
    models, open_model, shift = {}, None, 0
    with open(path, encoding='latin-1') as f:
        lines = [l.split() for l in f]
    for f in lines:
        if not f or f[0].startswith('##'):
            continue
        t, a = f[0], f[1:]
        here = open_model or top
        if t == 'vv':
            vertices.append(tuple(float(x) for x in a[:6]))
        elif t == 'rv':
            shift = len(vertices) - int(a[0])
        elif t == 'am':
            material = (tuple(float(x) for x in a[:3]),) + material[1:]
        elif t == 'dm':
            material = material[:1] + (tuple(float(x) for x in a[:3]),) + material[2:]
        elif t == 'sm':
            material = material[:2] + (tuple(float(x) for x in a[:3]), min(128.0, max(1.0, float(a[3]))))
        elif t == 'se':
            settings = (a[0], a[1], a[2], int(a[3]), float(a[4]))
        elif t in ('ts', 'ss', 'ps'):
            here.surfaces.append((t, [int(x) + shift for x in a[:3 if t == 'ts' else 1]], material, cmt))
        elif t in ('pl', 'dl'):
            lights.append((t, int(a[0]) + shift, min(1.0, max(0.0, float(a[1])))))
        elif t == 'cc':
            camera = int(a[0]) + shift
        elif t in ('tx', 'rx', 'hx'):
            v = [float(x) for x in a]
            if t == 'tx':
                m = (1, 0, 0, v[0], 0, 1, 0, v[1], 0, 0, 1, v[2])
            elif t == 'rx':
                m = times(rotation(2, v[2]), times(rotation(0, v[0]), rotation(1, v[1])))
            else:
                m = tuple(v[:12])
            undo.append(cmt)
            cmt = times(cmt, m)
        elif t == 'ux':
            if undo:
                cmt = undo.pop()
        elif t == 'ix':
            cmt, undo = IDENTITY, []
        elif t == 'so':
            open_model = Model(a[0])
            models.setdefault(a[0], open_model)
        elif t == 'eo':
            hidden = len(a) > 0 and a[0] not in ('x', 'X')
            if not hidden:
                top.instances.append((open_model, IDENTITY))
            open_model = None
        elif t == 'io':
            here.instances.append((a[0], cmt))
    if open_model is not None:
        top.instances.append((open_model, IDENTITY))
    return vertices, top, models, lights, camera, settings


def main(path):
    vertices, top, models, lights, camera, (fd, fs, fa, depth, ambient) = read(path)
    out = [f"// translated from {path.split('/')[-1]} by rts2pov.py",
           f"global_settings {{ assumed_gamma 1.0 max_trace_level {depth + 1} ambient_light rgb {ambient:g} }}"]
    if camera is None:
        e, d = (0, 0, 0), (0, 0, -1)
    else:
        e, d = vertices[camera][:3], vertices[camera][3:6]
    out.append(f"camera {{ perspective location {vec(e)} look_at {vec([a + b for a, b in zip(e, d)])}"
               f" right -x*image_width/image_height up y angle 60 }}")
    for kind, i, intensity in lights:
        if intensity <= 0:
            continue
        shadow = 'shadowless' if fa in ('x', 'X') else ''
        if kind == 'pl':
            out.append(f"light_source {{ {vec(vertices[i][:3])} color rgb {intensity:g} {shadow} }}")
        else:
            dv = vertices[i][3:6]
            far = [-c * 1e6 / math.sqrt(sum(x * x for x in dv)) for c in dv]
            out.append(f"light_source {{ {vec(far)} color rgb {intensity:g} parallel point_at <0, 0, 0> {shadow} }}")
    out.append("background { rgb 0 }")
    textures = {}

    def texture(mat):
        if mat not in textures:
            textures[mat] = f"T{len(textures)}"
            out.append(f"#declare {textures[mat]} = {finish(mat, fd, fs, depth)}")
        return textures[mat]

    meshes = {}  # (model, CMT S) -> declared mesh name

    def mesh(model, s, triangles):
        key = (id(model), s)
        if key in meshes:
            return meshes[key]
        name = f"M{len(meshes)}"
        meshes[key] = name
        used = sorted({i for tri in triangles for i in tri[0]})
        local = {v: k for k, v in enumerate(used)}
        smooth = [tri for tri in triangles if all(any(vertices[i][3:6]) for i in tri[0])]
        flat = [tri for tri in triangles if not all(any(vertices[i][3:6]) for i in tri[0])]
        tex = sorted({texture(tri[1]) for tri in triangles})
        tex_index = {t: k for k, t in enumerate(tex)}
        parts = []
        for group, with_normals in ((smooth, True), (flat, False)):
            if not group:
                continue
            body = [f"vertex_vectors {{ {len(used)}, " + ", ".join(vec(vertices[v][:3]) for v in used) + " }"]
            if with_normals:
                body.append(f"normal_vectors {{ {len(used)}, "
                            + ", ".join(vec(vertices[v][3:6]) if any(vertices[v][3:6]) else "<0, 1, 0>" for v in used) + " }")
            body.append(f"texture_list {{ {len(tex)}, " + ", ".join(f"texture {{ {t} }}" for t in tex) + " }")
            body.append(f"face_indices {{ {len(group)}, "
                        + ", ".join(f"<{local[a]}, {local[b]}, {local[c]}>, {tex_index[texture(m)]}" for (a, b, c), m in group) + " }")
            if with_normals:
                body.append(f"normal_indices {{ {len(group)}, "
                            + ", ".join(f"<{local[a]}, {local[b]}, {local[c]}>" for (a, b, c), m in group) + " }")
            parts.append("mesh2 { " + " ".join(body) + " }")
        out.append(f"#declare {name} = " + (parts[0] if len(parts) == 1 else "union { " + " ".join(parts) + " }"))
        return name

    def place(model, parent, seen):
        by_cmt = {}
        for kind, idx, mat, s in model.surfaces:
            world = times(parent, s)
            if kind == 'ts':
                by_cmt.setdefault(s, []).append((tuple(idx), mat))
            elif kind == 'ss':
                v = vertices[idx[0]]
                r = math.sqrt(sum(x * x for x in v[3:6]))
                out.append(f"sphere {{ {vec(v[:3])}, {r:g} texture {{ {texture(mat)} }}{matrix(world)} }}")
            else:
                v = vertices[idx[0]]
                n = v[3:6]
                dist = sum(a * b for a, b in zip(n, v[:3])) / math.sqrt(sum(c * c for c in n))
                out.append(f"plane {{ {vec(n)}, {dist:g} texture {{ {texture(mat)} }}{matrix(world)} }}")
        for s, triangles in by_cmt.items():
            out.append(f"object {{ {mesh(model, s, triangles)}{matrix(times(parent, s))} }}")
        for target, c in model.instances:
            m = target if isinstance(target, Model) else models.get(target)
            if m is not None and id(m) not in seen:
                place(m, times(parent, c), seen | {id(m)})

    place(top, IDENTITY, frozenset())
    print("\n".join(out))


def finish(mat, fd, fs, depth):
    ka, kd, ks, p = mat
    amb = [a / d if d > 0 else 0 for a, d in zip(ka, kd)]
    fin = [f"ambient rgb {vec(amb)}", f"diffuse {1 if fd not in ('x', 'X') else 0}"]
    if fs not in ('x', 'X') and max(ks) > 0:
        fin.append(f"specular {max(ks):g} roughness {1 / p:g}")
    else:
        fin.append("specular 0")
    if depth > 0 and max(ks) > 0:
        fin.append(f"reflection {{ rgb {vec(ks)} }}")
    return f"texture {{ pigment {{ rgb {vec(kd)} }} finish {{ {' '.join(fin)} }} }}"


def matrix(m):
    if is_identity(m):
        return ""
    # POV's matrix is the transpose: 4 rows of 3, the last the translation
    cols = [m[0], m[4], m[8], m[1], m[5], m[9], m[2], m[6], m[10], m[3], m[7], m[11]]
    return " matrix <" + ", ".join(f"{x:.17g}" for x in cols) + ">"


def vec(c):
    return "<" + ", ".join(f"{x:.9g}" for x in c) + ">"


if __name__ == '__main__':
    main(sys.argv[1])
