package rt.accel;

import java.util.Arrays;

/**
 * A bounding volume hierarchy over the bounded primitives (spheres, then triangles) of a
 * {@link SceneGeometry}, built top-down with a binned surface-area heuristic (Wald 2007,
 * "On fast construction of SAH-based bounding volume hierarchies") and stored flat:
 *
 * <ul>
 *   <li>{@code box[6n..6n+5]}: node n's bounds (min x y z, max x y z);
 *   <li>interior node: its left child is n + 1, {@code link[n]} its right child and
 *       {@code axis[n]} (0–2) the split axis, used to visit the nearer child first;
 *   <li>leaf: {@code link[n]} the first entry in {@code primitives}, {@code count[n]} (> 0)
 *       how many.
 * </ul>
 */
public final class Bvh {
    private static final int BINS = 16;
    private static final int MAX_LEAF = 4;
    static final int MAX_DEPTH = 60;

    final double[] box;
    final int[] link;
    final int[] count;
    final byte[] axis;
    final int[] primitives;
    final int nodeCount;

    private Bvh(double[] box, int[] link, int[] count, byte[] axis, int[] primitives, int nodeCount) {
        this.box = box;
        this.link = link;
        this.count = count;
        this.axis = axis;
        this.primitives = primitives;
        this.nodeCount = nodeCount;
    }

    public int nodeCount() { return nodeCount; }

    public static Bvh build(SceneGeometry g) {
        int n = g.boundedCount();
        double[] bounds = new double[6 * n];
        double[] centroid = new double[3 * n];
        for (int i = 0; i < n; i++) {
            g.bounds(i, bounds, 6 * i);
            for (int k = 0; k < 3; k++) centroid[3 * i + k] = 0.5 * (bounds[6 * i + k] + bounds[6 * i + 3 + k]);
        }
        Builder b = new Builder(bounds, centroid, n);
        if (n > 0) b.build(0, n, 0);
        return new Bvh(Arrays.copyOf(b.box, 6 * b.nodes), Arrays.copyOf(b.link, b.nodes), Arrays.copyOf(b.count, b.nodes),
                Arrays.copyOf(b.axis, b.nodes), b.order, b.nodes);
    }

    private static final class Builder {
        final double[] bounds, centroid;
        final int[] order;
        double[] box;
        int[] link, count;
        byte[] axis;
        int nodes;
        // scratch for binning
        final double[] binBox = new double[6 * BINS];
        final int[] binCount = new int[BINS];
        final double[] rightArea = new double[BINS];

        Builder(double[] bounds, double[] centroid, int n) {
            this.bounds = bounds;
            this.centroid = centroid;
            order = new int[n];
            for (int i = 0; i < n; i++) order[i] = i;
            int cap = Math.max(1, 2 * n - 1);
            box = new double[6 * cap];
            link = new int[cap];
            count = new int[cap];
            axis = new byte[cap];
        }

        /** Builds the subtree over order[from, to) and returns its node index. */
        int build(int from, int to, int depth) {
            int node = nodes++;
            double[] nb = new double[6];
            empty(nb, 0);
            double[] cb = new double[6];
            empty(cb, 0);
            for (int i = from; i < to; i++) {
                int p = order[i];
                grow(nb, 0, bounds, 6 * p);
                growPoint(cb, centroid, 3 * p);
            }
            System.arraycopy(nb, 0, box, 6 * node, 6);
            int n = to - from;
            int ax = 0;
            double extent = cb[3] - cb[0];
            if (cb[4] - cb[1] > extent) { ax = 1; extent = cb[4] - cb[1]; }
            if (cb[5] - cb[2] > extent) { ax = 2; extent = cb[5] - cb[2]; }
            if (n <= MAX_LEAF / 2 || depth >= MAX_DEPTH || !(extent > 0)) return leaf(node, from, n);

            // bin the centroids along the widest axis
            Arrays.fill(binCount, 0);
            for (int k = 0; k < BINS; k++) empty(binBox, 6 * k);
            double lo = cb[ax], scale = BINS / extent;
            for (int i = from; i < to; i++) {
                int p = order[i];
                int k = bin(centroid[3 * p + ax], lo, scale);
                binCount[k]++;
                grow(binBox, 6 * k, bounds, 6 * p);
            }
            // sweep from the right, then from the left, for the cheapest split
            double[] acc = new double[6];
            empty(acc, 0);
            int accCount = 0;
            for (int k = BINS - 1; k > 0; k--) {
                grow(acc, 0, binBox, 6 * k);
                accCount += binCount[k];
                rightArea[k] = accCount == 0 ? 0 : area(acc) * accCount;
            }
            empty(acc, 0);
            accCount = 0;
            double best = Double.POSITIVE_INFINITY;
            int split = -1;
            for (int k = 0; k < BINS - 1; k++) {
                grow(acc, 0, binBox, 6 * k);
                accCount += binCount[k];
                if (accCount == 0 || accCount == n) continue;
                double cost = area(acc) * accCount + rightArea[k + 1];
                if (cost < best) {
                    best = cost;
                    split = k;
                }
            }
            double parentArea = area(nb);
            // SAH: traversal cost 1 against intersecting every primitive of a leaf
            double splitCost = 1 + (parentArea > 0 ? best / parentArea : n);
            if (split < 0 || (n <= MAX_LEAF && splitCost >= n)) return leaf(node, from, n);

            int mid = from;
            for (int i = from; i < to; i++) {
                int p = order[i];
                if (bin(centroid[3 * p + ax], lo, scale) <= split) {
                    order[i] = order[mid];
                    order[mid++] = p;
                }
            }
            if (mid == from || mid == to) mid = (from + to) >>> 1;
            build(from, mid, depth + 1);
            int right = build(mid, to, depth + 1);
            link[node] = right;
            count[node] = 0;
            axis[node] = (byte) ax;
            return node;
        }

        int leaf(int node, int from, int n) {
            link[node] = from;
            count[node] = n;
            return node;
        }

        static int bin(double c, double lo, double scale) {
            int k = (int) ((c - lo) * scale);
            return k < 0 ? 0 : Math.min(k, BINS - 1);
        }

        static void empty(double[] b, int o) {
            b[o] = b[o + 1] = b[o + 2] = Double.POSITIVE_INFINITY;
            b[o + 3] = b[o + 4] = b[o + 5] = Double.NEGATIVE_INFINITY;
        }

        static void grow(double[] b, int o, double[] src, int s) {
            for (int k = 0; k < 3; k++) {
                if (src[s + k] < b[o + k]) b[o + k] = src[s + k];
                if (src[s + 3 + k] > b[o + 3 + k]) b[o + 3 + k] = src[s + 3 + k];
            }
        }

        static void growPoint(double[] b, double[] p, int s) {
            for (int k = 0; k < 3; k++) {
                if (p[s + k] < b[k]) b[k] = p[s + k];
                if (p[s + k] > b[3 + k]) b[3 + k] = p[s + k];
            }
        }

        static double area(double[] b) {
            double x = b[3] - b[0], y = b[4] - b[1], z = b[5] - b[2];
            return x * y + y * z + z * x;
        }
    }
}
