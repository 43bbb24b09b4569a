package rt.tools;

import java.io.IOException;
import java.util.SplittableRandom;

/**
 * Synthetic RTS scenes for benchmarks and tests. Each is a complete scene (camera, lights,
 * settings) and depends only on its parameters and seed.
 */
final class Generators {
    private Generators() {}

    /** An n×n checkerboard of squares (2n² triangles) on y = 0, seen from above at an angle. */
    static void checkerboard(SceneText s, int n) throws IOException {
        s.line("## checkerboard " + n + "x" + n + " (" + 2L * n * n + " triangles)");
        s.line("se d s a 1 0.3");
        double half = n / 2.0;
        vertex(s, 0, 0.9 * n, 1.1 * n, 0, -0.9, -1.1);
        s.line("cc 0");
        vertex(s, -0.3 * n, n, 0.4 * n, 0, 0, 0);
        s.line("pl 1 0.9");
        s.line("rv 0"); // the board's vertices are numbered from 0 again
        for (int j = 0; j <= n; j++) for (int i = 0; i <= n; i++) vertex(s, i - half, 0, j - half, 0, 1, 0);
        int row = n + 1;
        for (int colour = 0; colour < 2; colour++) {
            s.line(colour == 0 ? "dm 0.9 0.9 0.9" : "dm 0.1 0.1 0.1");
            s.line("sm 0.2 0.2 0.2 32");
            for (int j = 0; j < n; j++) {
                for (int i = 0; i < n; i++) {
                    if (((i + j) & 1) != colour) continue;
                    int a = j * row + i, b = a + 1, c = a + row + 1, d = a + row;
                    s.word("ts").num(a).num(d).num(c).end();
                    s.word("ts").num(c).num(b).num(a).end();
                }
            }
        }
        s.line("am 0 0 0");
        s.line("dm 0.5 0.2 0.2");
        s.line("sm 0.5 0.5 0.5 64");
        s.line("rv 2");
        vertex(s, 0, 0.2 * n, 0, 0.2 * n, 0, 0);
        s.line("ss 2");
    }

    /**
     * A unit sphere tessellated as a latitude/longitude mesh of about {@code n} triangles
     * (stacks s, slices 2s, 4s(s−1) triangles), each vertex with its true normal, so it is
     * shaded as a curved surface. Vertex indices start at the current count (written after
     * {@code rv 0}). Returns the triangle count.
     */
    static long sphereMesh(SceneText s, long n) throws IOException {
        int stacks = (int) Math.max(2, Math.round(Math.sqrt(n / 4.0)));
        int slices = 2 * stacks;
        s.line("rv 0");
        // the poles, then rings 1..stacks−1 of `slices` vertices each
        vertex(s, 0, 1, 0, 0, 1, 0);
        vertex(s, 0, -1, 0, 0, -1, 0);
        for (int i = 1; i < stacks; i++) {
            double theta = Math.PI * i / stacks, y = Math.cos(theta), r = Math.sin(theta);
            for (int j = 0; j < slices; j++) {
                double phi = 2 * Math.PI * j / slices, x = r * Math.cos(phi), z = r * Math.sin(phi);
                vertex(s, x, y, z, x, y, z);
            }
        }
        long triangles = 0;
        for (int j = 0; j < slices; j++) {
            int k = (j + 1) % slices;
            s.word("ts").num(0).num(ring(1, k, slices)).num(ring(1, j, slices)).end();
            s.word("ts").num(1).num(ring(stacks - 1, j, slices)).num(ring(stacks - 1, k, slices)).end();
            triangles += 2;
        }
        for (int i = 1; i < stacks - 1; i++) {
            for (int j = 0; j < slices; j++) {
                int k = (j + 1) % slices;
                int a = ring(i, j, slices), b = ring(i, k, slices), c = ring(i + 1, k, slices), d = ring(i + 1, j, slices);
                s.word("ts").num(a).num(b).num(c).end();
                s.word("ts").num(c).num(d).num(a).end();
                triangles += 2;
            }
        }
        return triangles;
    }

    private static int ring(int i, int j, int slices) { return 2 + (i - 1) * slices + j; }

    /** One tessellated sphere of about n triangles over a plane, one point light, shadows on. */
    static void sphereScene(SceneText s, long n) throws IOException {
        s.line("## tessellated sphere, about " + n + " triangles");
        s.line("se d s a 0 0.3");
        vertex(s, 0, 1.5, 4, 0, -0.3, -1);
        s.line("cc 0");
        vertex(s, -4, 6, 5, 0, 0, 0);
        s.line("pl 1 0.9");
        vertex(s, 0, -1, 0, 0, 1, 0);
        s.line("dm 0.6 0.6 0.6");
        s.line("sm 0 0 0 1");
        s.line("ps 2");
        s.line("dm 0.2 0.4 0.9");
        s.line("sm 0.5 0.5 0.5 64");
        sphereMesh(s, n);
    }

    /** n spheres of random radius and colour in a cube, in front of the camera. */
    static void sphereField(SceneText s, int n, long seed) throws IOException {
        SplittableRandom r = new SplittableRandom(seed);
        s.line("## " + n + " random spheres, seed " + seed);
        s.line("se d s a 2 0.3");
        double side = 10 * Math.cbrt(n);
        vertex(s, 0, 0, side * 1.2, 0, 0, -1);
        s.line("cc 0");
        vertex(s, side, side, side * 1.5, 0, 0, 0);
        s.line("pl 1 0.8");
        s.line("rv 0");
        double rmax = 3;
        for (int i = 0; i < n; i++) {
            s.word("dm").num(r.nextDouble()).num(r.nextDouble()).num(r.nextDouble()).end();
            double ks = r.nextDouble() * 0.5;
            s.word("sm").num(ks).num(ks).num(ks).num(1 + r.nextInt(128)).end();
            vertex(s, (r.nextDouble() - 0.5) * side, (r.nextDouble() - 0.5) * side, (r.nextDouble() - 0.5) * side,
                    0.3 + r.nextDouble() * (rmax - 0.3), 0, 0);
            s.word("ss").num(i).end();
        }
    }

    /**
     * A k×k grid of instances of one hidden model (a tessellated sphere of about n
     * triangles), each turned about y by a random angle.
     */
    static void instanceGrid(SceneText s, int k, long n, long seed) throws IOException {
        SplittableRandom r = new SplittableRandom(seed);
        s.line("## " + k + "x" + k + " instances of a " + n + "-triangle model, seed " + seed);
        s.line("se d s a 1 0.3");
        vertex(s, 0, 0.8 * k * 2.5, 1.2 * k * 2.5, 0, -0.8, -1.2);
        s.line("cc 0");
        vertex(s, -k * 2.0, k * 4.0, k * 3.0, 0, 0, 0);
        s.line("pl 1 0.9");
        vertex(s, 0, -1, 0, 0, 1, 0);
        s.line("dm 0.5 0.5 0.5");
        s.line("sm 0 0 0 1");
        s.line("ps 2");
        s.line("so ball");
        s.line("dm 0.8 0.5 0.2");
        s.line("sm 0.3 0.3 0.3 32");
        sphereMesh(s, n);
        s.line("eo h");
        double step = 2.5;
        for (int i = 0; i < k; i++) {
            for (int j = 0; j < k; j++) {
                s.word("tx").num((i - (k - 1) / 2.0) * step).num(0).num((j - (k - 1) / 2.0) * step).end();
                s.word("rx").num(0).num(r.nextDouble() * 360).num(0).end();
                s.line("io ball");
                s.line("ix");
            }
        }
    }

    /** What the innermost model of {@link #nested} holds. */
    enum Leaf { NONE, SPHERE, TRIANGLE }

    /**
     * Models nested {@code depth} deep: model m0 holds the leaf (nothing, a unit sphere or a
     * triangle), and each model m1..m{depth} places {@code fanout} copies of the one before,
     * each moved to a random point of the unit ball, turned at random and scaled by
     * {@link #NESTED_SCALE}; the scene places m{depth} once, over a ground plane. With fanout
     * 10 and depth 24 that is 10²⁴ leaves from about 30·depth lines: a cloud (the copies'
     * union is a fractal of dimension log 10 / log(1/0.45) ≈ 2.9, so rays meet it) that only
     * multi-level instancing can render.
     */
    static void nested(SceneText s, int depth, int fanout, Leaf leaf, long seed) throws IOException {
        SplittableRandom r = new SplittableRandom(seed);
        s.line("## models nested " + depth + " deep, each placing " + fanout + " copies of the one before, of "
                + leaf.name().toLowerCase(java.util.Locale.ROOT) + ", seed " + seed);
        s.line("se d s a 1 0.25");
        double reach = 1 / (1 - NESTED_SCALE); // the cloud lies within this radius of the origin
        vertex(s, 0, 0.35 * reach, 2.6 * reach, 0, -0.35, -2.6);
        s.line("cc 0");
        vertex(s, -2 * reach, 3 * reach, 2.5 * reach, 0, 0, 0);
        s.line("pl 1 0.9");
        vertex(s, 0, -1.05 * reach, 0, 0, 1, 0);
        s.line("dm 0.45 0.5 0.55");
        s.line("sm 0 0 0 1");
        s.line("ps 2");
        s.line("so m0");
        s.line("dm 0.9 0.55 0.25");
        s.line("sm 0.3 0.3 0.3 24");
        switch (leaf) {
            case SPHERE -> {
                vertex(s, 0, 0, 0, 1, 0, 0);
                s.line("ss 3");
            }
            case TRIANGLE -> {
                vertex(s, -1, -0.8, 0, 0, 0, 1);
                vertex(s, 1, -0.8, 0, 0, 0, 1);
                vertex(s, 0, 1, 0, 0, 0, 1);
                s.line("ts 3 4 5");
            }
            case NONE -> { }
        }
        s.line("eo h");
        double k = NESTED_SCALE;
        for (int level = 1; level <= depth; level++) {
            s.line("so m" + level);
            for (int c = 0; c < fanout; c++) {
                double x, y, z; // uniform in the unit ball
                do {
                    x = 2 * r.nextDouble() - 1;
                    y = 2 * r.nextDouble() - 1;
                    z = 2 * r.nextDouble() - 1;
                } while (x * x + y * y + z * z > 1);
                s.line("ix");
                s.word("tx").num(x).num(y).num(z).end();
                s.word("rx").num(r.nextDouble() * 360).num(r.nextDouble() * 360).num(r.nextDouble() * 360).end();
                s.word("hx").num(k).num(0).num(0).num(0).num(0).num(k).num(0).num(0).num(0).num(0).num(k).num(0).end();
                s.line("io m" + (level - 1));
            }
            s.line("eo h");
        }
        s.line("ix");
        s.line("io m" + depth);
    }

    /** The scale of each copy in {@link #nested}. */
    static final double NESTED_SCALE = 0.45;

    static void vertex(SceneText s, double x, double y, double z, double dx, double dy, double dz) throws IOException {
        s.word("vv").num(x).num(y).num(z).num(dx).num(dy).num(dz).end();
    }
}
