package rt.accel;

import java.util.Arrays;

/**
 * A bounding volume hierarchy over n boxes, built top-down with a binned surface-area
 * heuristic (Wald 2007, "On fast construction of SAH-based bounding volume hierarchies")
 * and stored flat, 32 bytes a node:
 *
 * <ul>
 *   <li>{@code box[6n..6n+5]}: node n's bounds (min x y z, max x y z) as floats rounded
 *       outwards, so a box never shrinks below the doubles it bounds;
 *   <li>interior node: its left child is n + 1, {@code link[n]} its right child and
 *       {@code info[n] & 3} the split axis, used to visit the nearer child first;
 *   <li>leaf: {@code link[n]} the first entry in {@code primitives}, {@code info[n] >>> 2}
 *       (> 0) how many.
 * </ul>
 *
 * The build keeps, per bin, the bounds of the boxes and of their centroids, so a node's
 * children get both without another pass; above {@link #PARALLEL_BUILD} boxes the root's
 * two subtrees are built on two threads (into separate arrays joined afterwards, so the
 * tree is the same either way).
 */
public final class BvhTree {
    private static final int BINS = 16;
    private static final int MAX_LEAF = 4;
    /**
     * Ranges this small become leaves without an SAH test: against 2, trees have 40% fewer
     * nodes (13 MB less at 10⁶ triangles) at the cost of a few more triangle tests.
     */
    static final int LEAF_AT_ONCE = 4;
    static final int MAX_DEPTH = 60;
    static final int PARALLEL_BUILD = 50_000;
    /** Ranges above this many boxes choose their split from a sample of about {@link #SAMPLES}. */
    static final int SAMPLED_ABOVE = 1 << 15, SAMPLES = 1 << 13;

    final float[] box;
    final int[] link;
    final int[] info;
    final int[] primitives;
    final int nodeCount;

    private BvhTree(float[] box, int[] link, int[] info, int[] primitives, int nodeCount) {
        this.box = box;
        this.link = link;
        this.info = info;
        this.primitives = primitives;
        this.nodeCount = nodeCount;
    }

    public int nodeCount() { return nodeCount; }

    /**
     * Builds over boxes 0..n−1, box i at bounds[6i..6i+5] (min x y z, max x y z). The build
     * reorders {@code bounds} along with the ids (so every pass reads memory in order): the
     * caller hands the array over.
     */
    static BvhTree build(float[] bounds, int n) {
        int[] order = new int[n];
        for (int i = 0; i < n; i++) order[i] = i;
        if (n == 0) return new BvhTree(new float[0], new int[0], new int[0], order, 0);
        float[] rootBox = new float[6], rootCentroids = new float[6];
        empty(rootBox, 0);
        empty(rootCentroids, 0);
        for (int p = 0; p < n; p++) {
            grow(rootBox, 0, bounds, 6 * p);
            growCentroid(rootCentroids, 0, bounds, 6 * p);
        }
        Builder b = new Builder(bounds, order, n);
        if (n < PARALLEL_BUILD) {
            b.build(0, n, 0, rootBox, rootCentroids);
            return b.finish(order);
        }
        // split the root here, then build the two subtrees at once
        int node = b.alloc();
        System.arraycopy(rootBox, 0, b.box, 0, 6);
        float[] lb = new float[6], lc = new float[6], rb = new float[6], rc = new float[6];
        int mid = b.split(0, n, rootBox, rootCentroids, lb, lc, rb, rc);
        int rootAxis = b.splitAxis;
        if (mid < 0) {
            b.leaf(node, 0, n);
            return b.finish(order);
        }
        Builder right = new Builder(bounds, order, n - mid);
        Thread worker = new Thread(() -> right.build(mid, n, 1, rb, rc), "rt-bvh-build");
        worker.start();
        b.build(0, mid, 1, lb, lc);
        try {
            worker.join();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while building the BVH", e);
        }
        int offset = b.nodes;
        b.ensure(offset + right.nodes);
        System.arraycopy(right.box, 0, b.box, 6 * offset, 6 * right.nodes);
        for (int i = 0; i < right.nodes; i++) {
            boolean leaf = right.info[i] >>> 2 != 0;
            b.link[offset + i] = leaf ? right.link[i] : right.link[i] + offset;
            b.info[offset + i] = right.info[i];
        }
        b.nodes += right.nodes;
        b.link[node] = offset;
        b.info[node] = rootAxis;
        return b.finish(order);
    }

    private static final class Builder {
        final float[] bounds;
        final int[] order;
        float[] box;
        int[] link, info;
        int nodes;
        int splitAxis;
        double bestCost;
        // scratch for binning: per bin the box bounds and the centroid bounds
        final float[] binBox = new float[6 * BINS], binCentroids = new float[6 * BINS];
        final int[] binCount = new int[BINS];
        final float[] rightBox = new float[6 * BINS];
        final int[] rightCount = new int[BINS];

        Builder(float[] bounds, int[] order, int n) {
            this.bounds = bounds;
            this.order = order;
            // grows if needed: with leaves of up to 4 a tree has about 0.6 n nodes
            int cap = Math.max(16, (int) Math.min(Integer.MAX_VALUE / 6, 2L * n / 3));
            box = new float[6 * cap];
            link = new int[cap];
            info = new int[cap];
        }

        BvhTree finish(int[] order) {
            return new BvhTree(box, link, info, order, nodes);
        }

        int alloc() {
            ensure(nodes + 1);
            return nodes++;
        }

        void ensure(int need) {
            if (need <= link.length) return;
            int cap = Math.max(need, link.length + (link.length >> 1));
            box = Arrays.copyOf(box, 6 * cap);
            link = Arrays.copyOf(link, cap);
            info = Arrays.copyOf(info, cap);
        }

        /** Builds the subtree over order[from, to), with its bounds nb and centroid bounds cb. */
        void build(int from, int to, int depth, float[] nb, float[] cb) {
            int node = alloc();
            System.arraycopy(nb, 0, box, 6 * node, 6);
            int n = to - from;
            if (n <= LEAF_AT_ONCE || depth >= MAX_DEPTH) {
                leaf(node, from, n);
                return;
            }
            float[] lb = new float[6], lc = new float[6], rb = new float[6], rc = new float[6];
            int mid = split(from, to, nb, cb, lb, lc, rb, rc);
            if (mid < 0) {
                leaf(node, from, n);
                return;
            }
            int ax = splitAxis;
            build(from, mid, depth + 1, lb, lc);
            link[node] = nodes;
            info[node] = ax;
            build(mid, to, depth + 1, rb, rc);
        }

        void leaf(int node, int from, int n) {
            link[node] = from;
            info[node] = n << 2;
        }

        /**
         * Chooses the cheapest split of order[from, to) by SAH over binned centroids and
         * partitions there; fills the children's bounds and sets {@link #splitAxis}. Returns
         * the first index of the right child, or −1 when a leaf is cheaper.
         */
        int split(int from, int to, float[] nb, float[] cb, float[] lb, float[] lc, float[] rb, float[] rc) {
            int n = to - from;
            int ax = 0;
            float extent = cb[3] - cb[0];
            if (cb[4] - cb[1] > extent) { ax = 1; extent = cb[4] - cb[1]; }
            if (cb[5] - cb[2] > extent) { ax = 2; extent = cb[5] - cb[2]; }
            splitAxis = ax;
            if (!(extent > 0)) { // all centroids coincide: halve by index so no leaf is huge
                if (n <= MAX_LEAF) return -1;
                int mid = (from + to) >>> 1;
                bound(from, mid, lb, lc);
                bound(mid, to, rb, rc);
                return mid;
            }
            final float lo = cb[ax];
            final double scale = BINS / (double) extent;
            // a big range is binned from a sample (the SAH costs hardly change), and the
            // partition pass then bounds the children exactly
            int stride = n > SAMPLED_ABOVE ? n / SAMPLES : 1;
            int split = sweep(from, to, ax, lo, scale, stride);
            if (split < 0 && stride > 1) split = sweep(from, to, ax, lo, scale, stride = 1);
            if (split < 0) return -1;
            if (stride > 1) return partitionBounding(from, to, ax, lo, scale, split, lb, lc, rb, rc);
            double parentArea = area(nb, 0);
            // SAH: traversal cost 1 against intersecting every primitive of a leaf
            double splitCost = 1 + (parentArea > 0 ? bestCost / parentArea : n);
            if (n <= MAX_LEAF && splitCost >= n) return -1;

            empty(lb, 0);
            empty(lc, 0);
            empty(rb, 0);
            empty(rc, 0);
            for (int k = 0; k < BINS; k++) {
                if (binCount[k] == 0) continue;
                grow(k <= split ? lb : rb, 0, binBox, 6 * k);
                grow(k <= split ? lc : rc, 0, binCentroids, 6 * k);
            }
            return partition(from, to, ax, lo, scale, split);
        }

        /**
         * Bins every {@code stride}-th box of order[from, to) and returns the bin after which
         * the split is cheapest by SAH (its cost in {@link #bestCost}), or −1 if none splits.
         */
        int sweep(int from, int to, int ax, float lo, double scale, int stride) {
            Arrays.fill(binCount, 0);
            for (int k = 0; k < BINS; k++) {
                empty(binBox, 6 * k);
                empty(binCentroids, 6 * k);
            }
            binAll(from, to, stride, ax, lo, scale);
            int n = 0;
            for (int k = 0; k < BINS; k++) n += binCount[k];
            // sweep from the right, then from the left, for the cheapest split
            float[] acc = new float[6];
            empty(acc, 0);
            int accCount = 0;
            for (int k = BINS - 1; k > 0; k--) {
                grow(acc, 0, binBox, 6 * k);
                accCount += binCount[k];
                System.arraycopy(acc, 0, rightBox, 6 * k, 6);
                rightCount[k] = accCount;
            }
            empty(acc, 0);
            accCount = 0;
            double best = Double.POSITIVE_INFINITY;
            int split = -1;
            for (int k = 0; k < BINS - 1; k++) {
                grow(acc, 0, binBox, 6 * k);
                accCount += binCount[k];
                if (accCount == 0 || accCount == n) continue;
                double cost = area(acc, 0) * accCount + area(rightBox, 6 * (k + 1)) * rightCount[k + 1];
                if (cost < best) {
                    best = cost;
                    split = k;
                }
            }
            bestCost = best;
            return split;
        }

        // The two passes over a node's boxes are methods of their own, so the JIT compiles
        // them early (they are called once per node) rather than only by on-stack replacement.

        void binAll(int from, int to, int stride, int ax, float lo, double scale) {
            final float[] bd = bounds;
            for (int i = from; i < to; i += stride) {
                int p = 6 * i;
                int k = bin(bd[p + ax] + bd[p + 3 + ax], lo, scale);
                binCount[k]++;
                grow(binBox, 6 * k, bd, p);
                growCentroid(binCentroids, 6 * k, bd, p);
            }
        }

        /** Moves the boxes of bins 0..split (with their ids) to the front; returns where the rest start. */
        int partition(int from, int to, int ax, float lo, double scale, int split) {
            final float[] bd = bounds;
            int mid = from, end = to - 1;
            while (mid <= end) {
                if (bin(bd[6 * mid + ax] + bd[6 * mid + 3 + ax], lo, scale) <= split) {
                    mid++;
                } else {
                    swap(mid, end--);
                }
            }
            return mid;
        }

        /** {@link #partition}, growing the children's box and centroid bounds on the way. */
        int partitionBounding(int from, int to, int ax, float lo, double scale, int split,
                float[] lb, float[] lc, float[] rb, float[] rc) {
            empty(lb, 0);
            empty(lc, 0);
            empty(rb, 0);
            empty(rc, 0);
            final float[] bd = bounds;
            int mid = from, end = to - 1;
            while (mid <= end) {
                int p = 6 * mid;
                if (bin(bd[p + ax] + bd[p + 3 + ax], lo, scale) <= split) {
                    grow(lb, 0, bd, p);
                    growCentroid(lc, 0, bd, p);
                    mid++;
                } else {
                    grow(rb, 0, bd, p);
                    growCentroid(rc, 0, bd, p);
                    swap(mid, end--);
                }
            }
            return mid;
        }

        void swap(int i, int j) {
            int t = order[i];
            order[i] = order[j];
            order[j] = t;
            float[] b = bounds;
            for (int k = 0; k < 6; k++) {
                float f = b[6 * i + k];
                b[6 * i + k] = b[6 * j + k];
                b[6 * j + k] = f;
            }
        }

        /** The box and centroid bounds of order[from, to). */
        void bound(int from, int to, float[] b, float[] c) {
            empty(b, 0);
            empty(c, 0);
            for (int i = from; i < to; i++) {
                grow(b, 0, bounds, 6 * i);
                growCentroid(c, 0, bounds, 6 * i);
            }
        }

        /** The bin of a centroid given as the sum lo + hi (twice the centroid). */
        static int bin(float c2, float lo, double scale) {
            int k = (int) ((c2 - lo) * scale);
            return k < 0 ? 0 : Math.min(k, BINS - 1);
        }
    }

    static void empty(float[] b, int o) {
        b[o] = b[o + 1] = b[o + 2] = Float.POSITIVE_INFINITY;
        b[o + 3] = b[o + 4] = b[o + 5] = Float.NEGATIVE_INFINITY;
    }

    static void grow(float[] b, int o, float[] src, int s) {
        for (int k = 0; k < 3; k++) {
            if (src[s + k] < b[o + k]) b[o + k] = src[s + k];
            if (src[s + 3 + k] > b[o + 3 + k]) b[o + 3 + k] = src[s + 3 + k];
        }
    }

    /** Grows centroid bounds b by the centroid of box src, kept as lo + hi (twice the centroid). */
    static void growCentroid(float[] b, int o, float[] src, int s) {
        for (int k = 0; k < 3; k++) {
            float c = src[s + k] + src[s + 3 + k];
            if (c < b[o + k]) b[o + k] = c;
            if (c > b[o + 3 + k]) b[o + 3 + k] = c;
        }
    }

    static double area(float[] b, int o) {
        double x = b[o + 3] - b[o], y = b[o + 4] - b[o + 1], z = b[o + 5] - b[o + 2];
        return x * y + y * z + z * x;
    }

    /** Stores [lo, hi] as floats that contain it. */
    static void putBounds(float[] out, int at, double lo, double hi) {
        float l = (float) lo, h = (float) hi;
        out[at] = l > lo ? Math.nextDown(l) : l;
        out[at + 3] = h < hi ? Math.nextUp(h) : h;
    }
}
