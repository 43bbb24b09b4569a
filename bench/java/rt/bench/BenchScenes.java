package rt.bench;

import java.util.Locale;

/** The benchmark's own scenes, generated as RTS text: thin features, mirrors, and a large mesh. */
final class BenchScenes {
    private BenchScenes() {}

    /**
     * Dark slivers (0.15–0.6 px wide at 128 px), tiny spheres and a fine fence in front of a
     * bright wall: features the pixel-point ray misses, with full-contrast edges.
     */
    static String thin() {
        StringBuilder s = new StringBuilder("## thin dark features in front of a bright wall\nse d s a 1 1\n");
        // default camera: at depth 10 the image is 10/(√3/2) ≈ 11.5 units wide, ≈ 0.09 unit per pixel at 128 px
        s.append("vv 4 6 10 0 0 0\npl 0 0.4\n");
        s.append("am 0.85 0.85 0.8\ndm 0.3 0.3 0.3\nsm 0 0 0 1\nvv 0 0 -14 0 0 1\nps 1\n");
        s.append("am 0.02 0.02 0.05\ndm 0.05 0.05 0.1\nsm 0.6 0.6 0.6 64\n");
        int v = 2;
        // slivers fanning out from the lower left, each narrower than the last
        for (int i = 0; i < 12; i++) {
            double a = Math.toRadians(8 + i * 6.5), w = 0.014 + 0.004 * (i % 4);
            double x0 = -5.2, y0 = -4.8, len = 10.5;
            double dx = Math.cos(a), dy = Math.sin(a), nx = -dy * w, ny = dx * w;
            s.append(vv(x0 - nx, y0 - ny, -10)).append(vv(x0 + nx, y0 + ny, -10))
                    .append(vv(x0 + len * dx, y0 + len * dy, -10))
                    .append(String.format(Locale.ROOT, "ts %d %d %d%n", v, v + 1, v + 2));
            v += 3;
        }
        // a fence of thin horizontal bars on the right
        for (int i = 0; i < 10; i++) {
            double y = -4 + i * 0.83, h = 0.012 + 0.003 * i;
            s.append(vv(1.5, y - h, -9)).append(vv(5.6, y - h + 0.3, -9)).append(vv(5.6, y + h + 0.3, -9)).append(vv(1.5, y + h, -9))
                    .append(String.format(Locale.ROOT, "ts %d %d %d%nts %d %d %d%n", v, v + 1, v + 2, v + 2, v + 3, v));
            v += 4;
        }
        // tiny shiny spheres, radius 0.25–1.3 px
        s.append("am 0.3 0.02 0.02\ndm 0.6 0.1 0.1\n");
        for (int i = 0; i < 40; i++) {
            double x = -4.5 + (i % 8) * 0.9 + 0.2 * (i / 8), y = 1 + (i / 8) * 0.75, r = 0.02 + 0.003 * (i % 7) * (i % 5);
            s.append(String.format(Locale.ROOT, "vv %.5f %.5f -10 %.5f 0 0%nss %d%n", x, y, r, v++));
        }
        return s.toString();
    }

    /** Five mirror spheres and a mirror back wall over a checkerboard: reflections of reflections, depth 8. */
    static String mirrors() {
        StringBuilder s = new StringBuilder("## mirror-heavy: five mirror spheres, a mirror wall, a checkerboard\nse d s a 8 0.5\n");
        s.append("vv 0 7 24 0 -0.3 -1\ncc 0\nvv -15 25 20 0 0 0\npl 1 0.6\nvv 20 15 10 0 0 0\npl 2 0.4\n");
        int v = 3;
        s.append("am 0.05 0.05 0.08\ndm 0.1 0.1 0.1\nsm 0.85 0.85 0.9 200\nvv 0 0 -12 0 0.1 1\nps 3\n");
        v++;
        double[][] spheres = {{-6, 3, -2, 3}, {0, 2.5, 1, 2.5}, {6, 3, -2, 3}, {-3, 1.2, 5, 1.2}, {3.5, 1.5, 5.5, 1.5}};
        String[] tint = {"0.3 0.05 0.05", "0.05 0.3 0.05", "0.05 0.05 0.3", "0.3 0.3 0.05", "0.2 0.2 0.2"};
        for (int i = 0; i < spheres.length; i++) {
            double[] b = spheres[i];
            s.append("am ").append(tint[i]).append("\ndm 0.2 0.2 0.2\nsm 0.8 0.8 0.8 128\n")
                    .append(String.format(Locale.ROOT, "vv %s %s %s %s 0 0%nss %d%n", b[0], b[1], b[2], b[3], v++));
        }
        // 12×12 checkerboard of triangle pairs on y = 0
        for (int i = 0; i < 12; i++) {
            for (int j = 0; j < 12; j++) {
                double x = -18 + 3 * i, z = -12 + 3 * j;
                s.append((i + j) % 2 == 0 ? "am 0.7 0.7 0.7\ndm 0.3 0.3 0.3\n" : "am 0.08 0.08 0.08\ndm 0.1 0.1 0.1\n")
                        .append("sm 0.2 0.2 0.2 16\n")
                        .append(vv(x, 0, z)).append(vv(x + 3, 0, z)).append(vv(x + 3, 0, z + 3)).append(vv(x, 0, z + 3))
                        .append(String.format(Locale.ROOT, "ts %d %d %d%nts %d %d %d%n", v, v + 1, v + 2, v + 2, v + 3, v));
                v += 4;
            }
        }
        return s.toString();
    }

    /**
     * A bumpy sphere of {@code 2·stacks·(slices − 1)} curved triangles (stacks = 100,
     * slices = 100: 19,800) on a floor, vertex normals averaged from the faces around them.
     */
    static String mesh(int stacks, int slices) {
        int n = (stacks + 1) * slices;
        double[] p = new double[3 * n], nrm = new double[3 * n];
        for (int i = 0; i <= stacks; i++) {
            double th = Math.PI * i / stacks;
            for (int j = 0; j < slices; j++) {
                double ph = 2 * Math.PI * j / slices, r = 4 * (1 + 0.06 * Math.sin(9 * th) * Math.sin(11 * ph));
                int k = 3 * (i * slices + j);
                p[k] = r * Math.sin(th) * Math.cos(ph);
                p[k + 1] = 4.5 + r * Math.cos(th);
                p[k + 2] = r * Math.sin(th) * Math.sin(ph);
            }
        }
        StringBuilder tris = new StringBuilder();
        int count = 0;
        for (int i = 0; i < stacks; i++) {
            for (int j = 0; j < slices; j++) {
                int a = i * slices + j, b = i * slices + (j + 1) % slices, c = a + slices, d = b + slices;
                if (i > 0) count += face(tris, p, nrm, a, c, b); // the caps' first/last rows are degenerate
                if (i < stacks - 1) count += face(tris, p, nrm, b, c, d);
            }
        }
        StringBuilder s = new StringBuilder("## large mesh: a bumpy sphere of " + count + " curved triangles on a floor\n");
        s.append("se d s a 2 0.6\n");
        for (int k = 0; k < n; k++) s.append(String.format(Locale.ROOT, "vv %.6f %.6f %.6f %.6f %.6f %.6f%n",
                p[3 * k], p[3 * k + 1], p[3 * k + 2], nrm[3 * k], nrm[3 * k + 1], nrm[3 * k + 2]));
        s.append("am 0.15 0.1 0.05\ndm 0.7 0.5 0.2\nsm 0.5 0.5 0.5 40\n").append(tris);
        s.append(String.format(Locale.ROOT, "vv 0 6 16 0 -0.15 -1%ncc %d%nvv -12 20 12 0 0 0%npl %d 0.8%n", n, n + 1));
        s.append(String.format(Locale.ROOT, "am 0.2 0.2 0.25%ndm 0.5 0.5 0.55%nsm 0.3 0.3 0.3 8%nvv 0 0 0 0 1 0%nps %d%n", n + 2));
        return s.toString();
    }

    private static int face(StringBuilder out, double[] p, double[] nrm, int a, int b, int c) {
        double ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1], uz = p[3 * b + 2] - p[3 * a + 2];
        double vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1], vz = p[3 * c + 2] - p[3 * a + 2];
        double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        for (int v : new int[] {a, b, c}) {
            nrm[3 * v] += nx;
            nrm[3 * v + 1] += ny;
            nrm[3 * v + 2] += nz;
        }
        out.append("ts ").append(a).append(' ').append(b).append(' ').append(c).append('\n');
        return 1;
    }

    private static String vv(double x, double y, double z) {
        return String.format(Locale.ROOT, "vv %.6f %.6f %.6f 0 0 0%n", x, y, z);
    }
}
