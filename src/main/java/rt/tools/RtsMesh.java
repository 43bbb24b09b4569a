package rt.tools;

import java.io.IOException;
import rt.scene.Material;

/**
 * An {@link ObjMesh} as it will be written to RTS: one vertex per distinct (position, normal)
 * pair, every number already rounded to the output's decimals, and the triangles that keep
 * an area once rounded.
 *
 * <p>Normals: a corner with an OBJ normal keeps it (normalised). A corner without one gets
 * the area-weighted average of the facet normals of the triangles of its smoothing group
 * that meet at its position (the OBJ's {@code s} groups; a file without {@code s} lines is one
 * smooth group, as most such files mean). Faces after {@code s off} get a zero direction, which
 * RTS shades flat with the facet normal (RTS-SPEC §2).
 *
 * <p>A triangle whose rounded corners have a zero cross product — computed exactly as the
 * scene reader computes it, on the doubles it will parse — is left out and counted, so the
 * reader never has to warn about the output.
 */
final class RtsMesh {
    /** Position (3) and direction (3) per vertex, rounded to the output's decimals. */
    final double[] vertex;
    final int vertexCount;
    /** Three vertex indices per triangle, grouped by material (the triangles without one first). */
    final int[] corners;
    /** Per triangle: its OBJ material index, −1 for none or an unknown one. */
    final int[] material;
    private final Material[] materials;
    final int triangleCount;
    /** Triangles left out because they have no area once rounded (or none to begin with). */
    final int degenerate;

    /**
     * Maps each position p to round((p − origin)·scale, decimals); directions are unit vectors
     * rounded to the same decimals. {@code materials[i]} is OBJ material i (null: unknown).
     */
    RtsMesh(ObjMesh m, Material[] materials, double[] origin, double scale, int decimals) {
        this.materials = materials;
        int corners3 = m.cornerCount;
        // 1. one output vertex per (position, OBJ normal) or (position, smoothing group)
        LongIntMap explicit = new LongIntMap(), computed = new LongIntMap();
        int[] id = new int[corners3];
        int[] srcPos = new int[Math.max(16, m.posCount)];
        int[] srcNrm = new int[srcPos.length]; // ≥ 0: OBJ normal; −1: computed; −2: flat
        int n = 0;
        for (int c = 0; c < corners3; c++) {
            int p = m.cornerPos[c], nn = m.cornerNrm[c], group = m.triGroup[c / 3];
            long key;
            LongIntMap map;
            if (nn >= 0) {
                key = ((long) p << 32) | nn;
                map = explicit;
            } else {
                key = ((long) p << 32) | (group & 0xffffffffL);
                map = computed;
            }
            int v = map.get(key);
            if (v < 0) {
                v = n++;
                map.put(key, v);
                srcPos = ObjMesh.grow(srcPos, n);
                srcNrm = ObjMesh.grow(srcNrm, n);
                srcPos[v] = p;
                srcNrm[v] = nn >= 0 ? nn : group == ObjMesh.FLAT ? -2 : -1;
            }
            id[c] = v;
        }
        // 2. computed normals: sum the facet normals (their length is twice the area, so the sum weights by area)
        double[] sum = new double[3 * n];
        double[] pos = m.pos;
        for (int c = 0; c < corners3; c += 3) {
            int a = 3 * m.cornerPos[c], b = 3 * m.cornerPos[c + 1], d = 3 * m.cornerPos[c + 2];
            double ux = pos[b] - pos[a], uy = pos[b + 1] - pos[a + 1], uz = pos[b + 2] - pos[a + 2];
            double vx = pos[d] - pos[a], vy = pos[d + 1] - pos[a + 1], vz = pos[d + 2] - pos[a + 2];
            double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
            for (int k = 0; k < 3; k++) {
                int v = id[c + k];
                if (srcNrm[v] != -1) continue;
                sum[3 * v] += cx;
                sum[3 * v + 1] += cy;
                sum[3 * v + 2] += cz;
            }
        }
        // 3. the vertices as written
        double[] out = new double[6 * n];
        for (int v = 0; v < n; v++) {
            int p = 3 * srcPos[v];
            for (int k = 0; k < 3; k++) out[6 * v + k] = SceneText.round((pos[p + k] - origin[k]) * scale, decimals);
            double dx = 0, dy = 0, dz = 0;
            if (srcNrm[v] >= 0) {
                int q = 3 * srcNrm[v];
                dx = m.nrm[q];
                dy = m.nrm[q + 1];
                dz = m.nrm[q + 2];
            } else if (srcNrm[v] == -1) {
                dx = sum[3 * v];
                dy = sum[3 * v + 1];
                dz = sum[3 * v + 2];
            }
            double len = Math.sqrt(dx * dx + dy * dy + dz * dz);
            if (len > 0 && Double.isFinite(len)) {
                out[6 * v + 3] = SceneText.round(dx / len, decimals);
                out[6 * v + 4] = SceneText.round(dy / len, decimals);
                out[6 * v + 5] = SceneText.round(dz / len, decimals);
            } // else: a zero direction, so the triangle is shaded flat
        }
        // 4. keep the triangles with an area, grouped by material (counting sort, stable), vertices renumbered by first use
        int triangles = m.triangleCount(), kept = 0;
        int[] known = new int[triangles]; // the material index, −1 for none or unknown
        int[] start = new int[materials.length + 2];
        for (int t = 0; t < triangles; t++) {
            int mi = m.triMaterial[t];
            known[t] = mi >= 0 && materials[mi] != null ? mi : -1;
            if (!hasArea(out, id[3 * t], id[3 * t + 1], id[3 * t + 2])) {
                known[t] = Integer.MIN_VALUE; // left out
                continue;
            }
            kept++;
            start[known[t] + 2]++;
        }
        for (int k = 1; k < start.length; k++) start[k] += start[k - 1];
        int[] order = new int[kept];
        for (int t = 0; t < triangles; t++) if (known[t] != Integer.MIN_VALUE) order[start[known[t] + 1]++] = t;
        int[] renumber = new int[n];
        java.util.Arrays.fill(renumber, -1);
        double[] vertices = new double[6 * n];
        corners = new int[3 * kept];
        material = new int[kept];
        int written = 0;
        for (int i = 0; i < kept; i++) {
            int t = order[i];
            material[i] = known[t];
            for (int k = 0; k < 3; k++) {
                int v = id[3 * t + k];
                if (renumber[v] < 0) {
                    renumber[v] = written;
                    System.arraycopy(out, 6 * v, vertices, 6 * written++, 6);
                }
                corners[3 * i + k] = renumber[v];
            }
        }
        vertex = written == n ? vertices : java.util.Arrays.copyOf(vertices, 6 * written);
        vertexCount = written;
        triangleCount = kept;
        degenerate = triangles - kept;
    }

    /** The scene reader's zero-area test (SceneResolver: (b − a) × (c − a) ≠ 0), on the written numbers. */
    private static boolean hasArea(double[] v, int a, int b, int c) {
        a *= 6;
        b *= 6;
        c *= 6;
        double ux = v[b] - v[a], uy = v[b + 1] - v[a + 1], uz = v[b + 2] - v[a + 2];
        double wx = v[c] - v[a], wy = v[c + 1] - v[a + 1], wz = v[c + 2] - v[a + 2];
        return uy * wz - uz * wy != 0 || uz * wx - ux * wz != 0 || ux * wy - uy * wx != 0;
    }

    /** Whether some triangle lies wholly in the plane y = {@code y}. */
    boolean hasTriangleAtHeight(double y) {
        for (int t = 0; t < 3 * triangleCount; t += 3) {
            if (vertex[6 * corners[t] + 1] == y && vertex[6 * corners[t + 1] + 1] == y && vertex[6 * corners[t + 2] + 1] == y) return true;
        }
        return false;
    }

    /** Lowest y of any vertex. */
    double minY() {
        double y = Double.POSITIVE_INFINITY;
        for (int v = 0; v < vertexCount; v++) y = Math.min(y, vertex[6 * v + 1]);
        return y;
    }

    /**
     * Writes the mesh behind {@code rv 0} (so its indices start at 0 wherever it is appended):
     * the vertices, then the triangles, each run of one material after its {@code am}/{@code dm}/{@code sm}
     * lines. Triangles without a known material get {@code fallback}, or, when it is null,
     * whatever material is current where the mesh is appended (they are written first).
     */
    void write(SceneText s, Material fallback) throws IOException {
        s.line("rv 0");
        for (int v = 0; v < vertexCount; v++) {
            int o = 6 * v;
            Generators.vertex(s, vertex[o], vertex[o + 1], vertex[o + 2], vertex[o + 3], vertex[o + 4], vertex[o + 5]);
        }
        Material current = null;
        for (int t = 0; t < triangleCount; t++) {
            Material want = material[t] >= 0 ? materials[material[t]] : fallback;
            if (want != null && !want.equals(current)) {
                materialLines(s, want);
                current = want;
            }
            s.word("ts").num(corners[3 * t]).num(corners[3 * t + 1]).num(corners[3 * t + 2]).end();
        }
    }

    static void materialLines(SceneText s, Material m) throws IOException {
        s.word("am").num(m.ambient().x()).num(m.ambient().y()).num(m.ambient().z()).end();
        s.word("dm").num(m.diffuse().x()).num(m.diffuse().y()).num(m.diffuse().z()).end();
        s.word("sm").num(m.specular().x()).num(m.specular().y()).num(m.specular().z()).num(Math.round(m.exponent())).end();
    }
}
