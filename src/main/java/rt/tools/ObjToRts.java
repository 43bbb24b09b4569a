package rt.tools;

import java.io.BufferedReader;
import java.io.IOException;
import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;

/**
 * Converts a Wavefront OBJ mesh to RTS: {@code v} positions, {@code vn} normals and
 * {@code f} faces (any of the forms v, v/t, v//n, v/t/n, negative indices relative to the
 * end), each polygon triangulated as a fan. A face corner with a normal keeps it; a corner
 * without one gets its position's area-weighted average of the normals of the faces that
 * use it (a smooth surface, as most OBJ files without normals mean). Other statements
 * (vt, g, o, s, usemtl, ...) are ignored. Output vertex indices start at 0 behind {@code rv 0},
 * so the result can be appended to any scene.
 */
final class ObjToRts {
    private double[] pos = new double[3 * 1024];
    private int posCount;
    private double[] nrm = new double[3 * 1024];
    private int nrmCount;
    /** Triangle corners: position index, normal index (−1: computed), three corners per triangle. */
    private int[] cornerPos = new int[3 * 1024], cornerNrm = new int[3 * 1024];
    private int cornerCount;
    private int skipped;

    /** Triangles read. */
    int triangleCount() { return cornerCount / 3; }

    /** Face corners that referred to a missing vertex: their faces were left out. */
    int skippedFaces() { return skipped; }

    void read(BufferedReader in) throws IOException {
        int[] fp = new int[8], fn = new int[8];
        for (String line; (line = in.readLine()) != null; ) {
            String[] f = line.trim().split("\\s+");
            if (f.length == 0) continue;
            switch (f[0]) {
                case "v" -> {
                    if (f.length < 4) continue;
                    pos = grow(pos, 3 * posCount + 3);
                    for (int k = 0; k < 3; k++) pos[3 * posCount + k] = Double.parseDouble(f[1 + k]);
                    posCount++;
                }
                case "vn" -> {
                    if (f.length < 4) continue;
                    nrm = grow(nrm, 3 * nrmCount + 3);
                    for (int k = 0; k < 3; k++) nrm[3 * nrmCount + k] = Double.parseDouble(f[1 + k]);
                    nrmCount++;
                }
                case "f" -> {
                    int n = f.length - 1;
                    if (n < 3) continue;
                    if (fp.length < n) {
                        fp = new int[n];
                        fn = new int[n];
                    }
                    boolean ok = true;
                    for (int c = 0; c < n; c++) {
                        String[] parts = f[1 + c].split("/", -1);
                        fp[c] = index(parts[0], posCount);
                        fn[c] = parts.length >= 3 && !parts[2].isEmpty() ? index(parts[2], nrmCount) : -1;
                        if (fp[c] < 0 || (parts.length >= 3 && !parts[2].isEmpty() && fn[c] < 0)) ok = false;
                    }
                    if (!ok) {
                        skipped++;
                        continue;
                    }
                    for (int c = 1; c + 1 < n; c++) { // fan from the first corner
                        corner(fp[0], fn[0]);
                        corner(fp[c], fn[c]);
                        corner(fp[c + 1], fn[c + 1]);
                    }
                }
                default -> { } // vt, g, o, s, usemtl, mtllib, comments: not geometry
            }
        }
    }

    /** A 1-based (or negative, from the end) OBJ index as 0-based, or −1 when out of range. */
    private static int index(String s, int count) {
        int i = Integer.parseInt(s);
        int z = i > 0 ? i - 1 : count + i;
        return z >= 0 && z < count ? z : -1;
    }

    private void corner(int p, int n) {
        cornerPos = grow(cornerPos, cornerCount + 1);
        cornerNrm = grow(cornerNrm, cornerCount + 1);
        cornerPos[cornerCount] = p;
        cornerNrm[cornerCount++] = n;
    }

    /** Writes the mesh: one {@code vv} per distinct (position, normal) pair, then the triangles. */
    void write(SceneText s) throws IOException {
        double[] computed = vertexNormals();
        s.line("## converted from OBJ: " + triangleCount() + " triangles");
        s.line("rv 0");
        Map<Long, Integer> ids = new HashMap<>();
        int[] id = new int[cornerCount];
        int next = 0;
        for (int c = 0; c < cornerCount; c++) {
            long key = ((long) cornerPos[c] << 32) | (cornerNrm[c] + 1L);
            Integer known = ids.get(key);
            if (known == null) {
                int p = cornerPos[c], n = cornerNrm[c];
                double[] src = n >= 0 ? nrm : computed;
                int o = n >= 0 ? 3 * n : 3 * p;
                Generators.vertex(s, pos[3 * p], pos[3 * p + 1], pos[3 * p + 2], src[o], src[o + 1], src[o + 2]);
                known = next++;
                ids.put(key, known);
            }
            id[c] = known;
        }
        for (int c = 0; c < cornerCount; c += 3) s.word("ts").num(id[c]).num(id[c + 1]).num(id[c + 2]).end();
    }

    /** Per position: the sum of the (area-weighted) normals of the triangles using it, normalised. */
    double[] vertexNormals() {
        double[] n = new double[3 * posCount];
        for (int c = 0; c < cornerCount; c += 3) {
            int a = 3 * cornerPos[c], b = 3 * cornerPos[c + 1], d = 3 * cornerPos[c + 2];
            double ux = pos[b] - pos[a], uy = pos[b + 1] - pos[a + 1], uz = pos[b + 2] - pos[a + 2];
            double vx = pos[d] - pos[a], vy = pos[d + 1] - pos[a + 1], vz = pos[d + 2] - pos[a + 2];
            // the cross product's length is twice the area: summing it weights by area
            double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
            for (int k = 0; k < 3; k++) {
                int p = 3 * cornerPos[c + k];
                n[p] += cx;
                n[p + 1] += cy;
                n[p + 2] += cz;
            }
        }
        for (int p = 0; p < n.length; p += 3) {
            double len = Math.sqrt(n[p] * n[p] + n[p + 1] * n[p + 1] + n[p + 2] * n[p + 2]);
            if (len > 0) {
                n[p] /= len;
                n[p + 1] /= len;
                n[p + 2] /= len;
            }
        }
        return n;
    }

    private static double[] grow(double[] a, int need) { return need <= a.length ? a : Arrays.copyOf(a, Math.max(need, 2 * a.length)); }

    private static int[] grow(int[] a, int need) { return need <= a.length ? a : Arrays.copyOf(a, Math.max(need, 2 * a.length)); }
}
