#!/usr/bin/env python3
"""Translates the RTS subset used by the reference three-sphere scenes (vv am dm sm ss ps ts
pl dl cc se; no transforms, models or rv) to POV-Ray 3.7 SDL, as faithfully as POV's model allows:

  RTS                                   POV-Ray
  camera e, d, 60° horizontal fov       perspective camera, right-handed (right -x), angle 60
  colour = k_a·I                        pigment k_d, finish ambient k_a/k_d, ambient_light I
         + k_d·I_L·(n·l)                diffuse 1 (brilliance 1)
         + k_s·I_L·(n·h)^p              specular k_s roughness 1/p (Blinn-Phong half vector)
         + k_s·trace(reflected)         reflection k_s, max_trace_level m + 1 (POV counts the eye ray)
  point light, no fall-off              light_source, rgb I
  no gamma curve                        assumed_gamma 1
Usage: rts2pov.py scene.rts > scene.pov"""
import sys

def main(path):
    lines = [l.split() for l in open(path) if l.strip() and not l.startswith('##')]
    v = []
    for f in lines:
        if f[0] == 'vv':
            v.append([float(x) for x in f[1:7]])
    ka, kd, ks, p = [0.2] * 3, [1.0] * 3, [1.0] * 3, 64.0
    settings = ['d', 's', 'a', '1', '1.0']
    out, lights, camera = [], [], None
    for f in lines:
        t = f[0]
        if t == 'am': ka = [float(x) for x in f[1:4]]
        elif t == 'dm': kd = [float(x) for x in f[1:4]]
        elif t == 'sm': ks, p = [float(x) for x in f[1:4]], float(f[4])
        elif t == 'se': settings = f[1:6]
        elif t == 'cc': camera = v[int(f[1])]
        elif t == 'pl': lights.append((v[int(f[1])][:3], float(f[2])))
        elif t in ('ss', 'ps', 'ts'):
            tex = texture(ka, kd, ks, p, settings)
            if t == 'ss':
                q = v[int(f[1])]
                r = sum(c * c for c in q[3:6]) ** 0.5
                out.append(f"sphere {{ {vec(q[:3])}, {r:g} {tex} }}")
            elif t == 'ps':
                q = v[int(f[1])]
                n = q[3:6]
                d = sum(a * b for a, b in zip(n, q[:3])) / sum(c * c for c in n) ** 0.5
                out.append(f"plane {{ {vec(n)}, {d:g} {tex} }}")
            else:
                a, b, c = (v[int(i)] for i in f[1:4])
                out.append(f"triangle {{ {vec(a[:3])}, {vec(b[:3])}, {vec(c[:3])} {tex} }}")
    e, d = camera[:3], camera[3:6]
    depth = int(settings[3])
    print(f"// translated from {path.split('/')[-1]} by rts2pov.py")
    print(f"global_settings {{ assumed_gamma 1.0 max_trace_level {depth + 1} ambient_light rgb {float(settings[4]):g} }}")
    print(f"camera {{ perspective location {vec(e)} look_at {vec([a + b for a, b in zip(e, d)])}"
          f" right -x up y angle 60 }}")
    for pos, i in lights:
        print(f"light_source {{ {vec(pos)} color rgb {i:g} {'shadowless' if settings[2] == 'x' else ''} }}")
    print("background { rgb 0 }")
    print("\n".join(out))

def texture(ka, kd, ks, p, s):
    amb = [a / d if d > 0 else 0 for a, d in zip(ka, kd)]
    fin = [f"ambient rgb {vec(amb)}", f"diffuse {1 if s[0] != 'x' else 0}"]
    if s[1] != 'x' and max(ks) > 0:
        fin.append(f"specular {max(ks):g} roughness {1 / p:g}")
    else:
        fin.append("specular 0")
    if int(s[3]) > 0 and max(ks) > 0:
        fin.append(f"reflection {{ rgb {vec(ks)} }}")
    return f"texture {{ pigment {{ rgb {vec(kd)} }} finish {{ {' '.join(fin)} }} }}"

def vec(c):
    return "<" + ", ".join(f"{x:g}" for x in c) + ">"

if __name__ == '__main__':
    main(sys.argv[1])
