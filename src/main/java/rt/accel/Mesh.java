package rt.accel;

import java.util.Arrays;
import rt.scene.Triangles;
import rt.scene.Vertices;

/**
 * Triangles of one model under one CMT, ready for the intersection tests: the corner
 * positions copied into one array of their own, numbered in the order the triangles use
 * them (with their normals, in an array of their own, read only where a ray hits), and the
 * triangles in the order of their BVH's leaves (a leaf is a run of them), so that a ray
 * crossing a leaf reads memory that lies together. Materials and lines stay in the scene
 * model, reached through {@link #original}.
 */
final class Mesh {
    /**
     * Meshes of at least this many triangles (with a tree) collect the garbage twice: before
     * the build, and after it, before making their own arrays. RSS is the memory ever
     * touched, and the heap returns none to the system without a collection, so every array
     * made after the build would take fresh memory while the build's boxes (24 bytes per
     * triangle) lie dead; the collection after the build frees them, and the corners and
     * positions (together about 24 bytes per triangle for a closed mesh) are then made in
     * the regions they leave. That fits only if the collection does not first compact the
     * heap's small live objects (the reader's small chunks, the vertex map's scratch) into
     * those regions, as it compacts into the lowest free ones: hence the collection before
     * the build, which moves them below where the boxes then go. Peak RSS above an empty
     * scene's run, at 10⁶ triangles: 107–109 bytes per triangle, against 118 with the second
     * collection alone and 141 with none; at 10⁷, 101–102 against 112. Each full
     * collection of what is mostly a few large arrays takes 10–20 ms; below this size the
     * garbage is too small to be worth it.
     */
    static final int COLLECT_AFTER_BUILD = 1 << 18;

    /** x y z per mesh vertex. */
    final double[] positions;
    /**
     * Per mesh vertex, the scene vertex it is: its normal (the vertex's direction, read only
     * where a ray hits) stays in the scene's vertices rather than in a copy here.
     */
    final int[] sceneVertex;
    /** Per triangle, the offsets of its three corners in {@link #positions} (3 × mesh vertex). */
    final int[] corners;
    final Vertices vertices;
    final Triangles source;
    /** The BVH over the triangles in this order, or null (then they keep the input order). */
    final BvhTree tree;
    final int count;
    final double[] box = new double[6]; // in the mesh's own space
    /** A ball holding the mesh, in its own space: the box's centre and the farthest vertex's distance (x y z, r). */
    final double[] ball = new double[4];

    /**
     * With {@code count >= treeAt} the triangles get a tree. {@code scratch} maps scene
     * vertices to mesh vertices: all −1 on entry and on return.
     */
    Mesh(Vertices v, Triangles t, int treeAt, int[] scratch) {
        this.vertices = v;
        this.source = t;
        this.count = t.count();
        // The arrays are made only after the build (see COLLECT_AFTER_BUILD), the two big
        // ones first, where the boxes were; so the vertices are counted before.
        int m = countVertices(t, scratch);
        boolean collect = count >= treeAt && count >= COLLECT_AFTER_BUILD;
        if (collect) System.gc();
        tree = count >= treeAt ? tree(v, t) : null;
        if (collect) System.gc();
        corners = new int[3 * count];
        positions = new double[3 * m];
        sceneVertex = new int[m];
        // renumber the vertices in the order the (reordered) triangles first use them
        m = 0;
        for (int i = 0; i < count; i++) {
            int src = original(i);
            for (int k = 0; k < 3; k++) {
                int sv = t.corner(src, k);
                if (scratch[sv] < 0) {
                    scratch[sv] = m;
                    sceneVertex[m++] = sv;
                }
                corners[3 * i + k] = 3 * scratch[sv];
            }
        }
        Arrays.fill(box, 0, 3, Double.POSITIVE_INFINITY);
        Arrays.fill(box, 3, 6, Double.NEGATIVE_INFINITY);
        for (int j = 0; j < m; j++) {
            int sv = sceneVertex[j];
            scratch[sv] = -1;
            for (int k = 0; k < 3; k++) {
                double x = v.component(sv, k);
                positions[3 * j + k] = x;
                box[k] = Math.min(box[k], x);
                box[3 + k] = Math.max(box[3 + k], x);
            }
        }
        double cx = 0.5 * (box[0] + box[3]), cy = 0.5 * (box[1] + box[4]), cz = 0.5 * (box[2] + box[5]), r2 = 0;
        for (int j = 0; j < m; j++) {
            double ex = positions[3 * j] - cx, ey = positions[3 * j + 1] - cy, ez = positions[3 * j + 2] - cz;
            r2 = Math.max(r2, ex * ex + ey * ey + ez * ez);
        }
        ball[0] = cx;
        ball[1] = cy;
        ball[2] = cz;
        ball[3] = Math.sqrt(r2) * (1 + 1e-9);
    }

    /**
     * The scene vertices t's triangles use, each counted once; marks them −2 in scratch
     * (which the renumbering then treats as unnumbered, as −1, and leaves −1).
     */
    private static int countVertices(Triangles t, int[] scratch) {
        int m = 0;
        for (int i = 0; i < t.count(); i++) {
            for (int k = 0; k < 3; k++) {
                int sv = t.corner(i, k);
                if (scratch[sv] == -1) {
                    scratch[sv] = -2;
                    m++;
                }
            }
        }
        return m;
    }

    /** The BVH over t's triangles; the boxes it is built from are garbage on return. */
    private static BvhTree tree(Vertices v, Triangles t) {
        return BvhTree.build(bounds(v, t), t.count());
    }

    /** The triangles' boxes, 6 floats each (min x y z, max x y z), rounded outwards; on all cores for a big mesh. */
    static float[] bounds(Vertices v, Triangles t) {
        float[] bounds = new float[6 * t.count()];
        BoundsTask all = new BoundsTask(v, t, bounds, 0, t.count());
        if (t.count() < BoundsTask.GRAIN) all.compute();
        else java.util.concurrent.ForkJoinPool.commonPool().invoke(all);
        return bounds;
    }

    /** The boxes of triangles from..to−1, halved into tasks down to {@link #GRAIN}. */
    private static final class BoundsTask extends java.util.concurrent.RecursiveAction {
        static final int GRAIN = 1 << 15;
        final Vertices v;
        final Triangles t;
        final float[] bounds;
        final int from, to;

        BoundsTask(Vertices v, Triangles t, float[] bounds, int from, int to) {
            this.v = v;
            this.t = t;
            this.bounds = bounds;
            this.from = from;
            this.to = to;
        }

        @Override
        protected void compute() {
            if (to - from > GRAIN) {
                int mid = (from + to) >>> 1;
                invokeAll(new BoundsTask(v, t, bounds, from, mid), new BoundsTask(v, t, bounds, mid, to));
                return;
            }
            for (int i = from; i < to; i++) {
                int a = t.corner(i, 0), b = t.corner(i, 1), c = t.corner(i, 2);
                for (int k = 0; k < 3; k++) {
                    double x = v.component(a, k), y = v.component(b, k), z = v.component(c, k);
                    BvhTree.putBounds(bounds, 6 * i + k, Math.min(x, Math.min(y, z)), Math.max(x, Math.max(y, z)));
                }
            }
        }
    }

    /** The normal of the mesh vertex at offset {@code at} of {@link #positions} (3 × its index) into out[to..to+2]. */
    void normal(int at, double[] out, int to) {
        int sv = sceneVertex[at / 3];
        out[to] = vertices.component(sv, 3);
        out[to + 1] = vertices.component(sv, 4);
        out[to + 2] = vertices.component(sv, 5);
    }

    /** The index in {@link #source} of triangle i. */
    int original(int i) { return tree == null ? i : tree.primitives[i]; }
}
