package rt.robust;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/** Closed triangle meshes for the robustness tests, written as RTS text. */
final class Meshes {
    /** Unit-sphere vertices (x y z each) and triangles (three vertex indices each), outward winding. */
    record Mesh(double[] v, int[] t) {
        int vertexCount() { return v.length / 3; }
        int triangleCount() { return t.length / 3; }
    }

    private Meshes() {}

    /** An icosahedron subdivided {@code levels} times, vertices pushed onto the unit sphere. */
    static Mesh icosphere(int levels) {
        double p = (1 + Math.sqrt(5)) / 2;
        List<double[]> v = new ArrayList<>(List.of(
                new double[] {-1, p, 0}, new double[] {1, p, 0}, new double[] {-1, -p, 0}, new double[] {1, -p, 0},
                new double[] {0, -1, p}, new double[] {0, 1, p}, new double[] {0, -1, -p}, new double[] {0, 1, -p},
                new double[] {p, 0, -1}, new double[] {p, 0, 1}, new double[] {-p, 0, -1}, new double[] {-p, 0, 1}));
        v.replaceAll(Meshes::unit);
        int[] t = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
            3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
        for (int l = 0; l < levels; l++) {
            Map<Long, Integer> mid = new HashMap<>();
            int[] next = new int[t.length * 4];
            int n = 0;
            for (int i = 0; i < t.length; i += 3) {
                int a = t[i], b = t[i + 1], c = t[i + 2];
                int ab = midpoint(v, mid, a, b), bc = midpoint(v, mid, b, c), ca = midpoint(v, mid, c, a);
                int[] four = {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca};
                System.arraycopy(four, 0, next, n, 12);
                n += 12;
            }
            t = next;
        }
        return new Mesh(flatten(v), t);
    }

    /** A latitude/longitude sphere: fans of thin triangles meet at the two poles. */
    static Mesh uvSphere(int rings, int segments) {
        List<double[]> v = new ArrayList<>();
        v.add(new double[] {0, 1, 0});
        for (int r = 1; r < rings; r++) {
            double th = Math.PI * r / rings;
            for (int s = 0; s < segments; s++) {
                double ph = 2 * Math.PI * s / segments;
                v.add(new double[] {Math.sin(th) * Math.cos(ph), Math.cos(th), Math.sin(th) * Math.sin(ph)});
            }
        }
        v.add(new double[] {0, -1, 0});
        int south = v.size() - 1;
        List<Integer> t = new ArrayList<>();
        for (int s = 0; s < segments; s++) {
            int s1 = (s + 1) % segments;
            t.addAll(List.of(0, 1 + s1, 1 + s));
            for (int r = 0; r < rings - 2; r++) {
                int a = 1 + r * segments + s, b = 1 + r * segments + s1, c = a + segments, d = b + segments;
                t.addAll(List.of(a, b, d, a, d, c));
            }
            int base = 1 + (rings - 2) * segments;
            t.addAll(List.of(south, base + s, base + s1));
        }
        return new Mesh(flatten(v), t.stream().mapToInt(Integer::intValue).toArray());
    }

    /**
     * The mesh scaled by {@code scale} about the origin and moved to (cx, cy, cz), as RTS
     * lines starting at vertex index {@code firstVertex}; flat triangles, or curved ones with
     * the sphere's normals as corner directions.
     */
    static String rts(Mesh m, double scale, double cx, double cy, double cz, int firstVertex, boolean curved) {
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < m.vertexCount(); i++) {
            double x = m.v[3 * i], y = m.v[3 * i + 1], z = m.v[3 * i + 2];
            sb.append("vv ").append(cx + scale * x).append(' ').append(cy + scale * y).append(' ').append(cz + scale * z);
            if (curved) sb.append(' ').append(x).append(' ').append(y).append(' ').append(z).append('\n');
            else sb.append(" 0 0 0\n");
        }
        for (int i = 0; i < m.t.length; i += 3) {
            sb.append("ts ").append(firstVertex + m.t[i]).append(' ').append(firstVertex + m.t[i + 1]).append(' ')
                    .append(firstVertex + m.t[i + 2]).append('\n');
        }
        return sb.toString();
    }

    /** Every edge once, as pairs of vertex indices. */
    static int[] edges(Mesh m) {
        java.util.Set<Long> seen = new java.util.LinkedHashSet<>();
        for (int i = 0; i < m.t.length; i += 3) {
            for (int k = 0; k < 3; k++) {
                int a = m.t[i + k], b = m.t[i + (k + 1) % 3];
                seen.add((long) Math.min(a, b) << 32 | Math.max(a, b));
            }
        }
        int[] e = new int[2 * seen.size()];
        int n = 0;
        for (long k : seen) {
            e[n++] = (int) (k >>> 32);
            e[n++] = (int) k;
        }
        return e;
    }

    private static int midpoint(List<double[]> v, Map<Long, Integer> mid, int a, int b) {
        long key = (long) Math.min(a, b) << 32 | Math.max(a, b);
        return mid.computeIfAbsent(key, k -> {
            double[] p = v.get(a), q = v.get(b);
            v.add(unit(new double[] {p[0] + q[0], p[1] + q[1], p[2] + q[2]}));
            return v.size() - 1;
        });
    }

    private static double[] unit(double[] p) {
        double l = Math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        return new double[] {p[0] / l, p[1] / l, p[2] / l};
    }

    private static double[] flatten(List<double[]> v) {
        double[] out = new double[3 * v.size()];
        for (int i = 0; i < v.size(); i++) System.arraycopy(v.get(i), 0, out, 3 * i, 3);
        return out;
    }
}
