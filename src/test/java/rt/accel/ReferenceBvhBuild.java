package rt.accel;

import java.util.Arrays;

/**
 * The BVH build as it was before issue 17 (main at 3005bc7), kept verbatim as the reference
 * the parallel build is held to: the same nodes and the same leaf order, bit for bit.
 */
final class ReferenceBvhBuild {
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

    /** Ints per interior node in {@link #nodes}. */
    static final int NODE = 16;

    final int[] nodes;
    final int[] primitives;
    final float[] rootBox = new float[6];
    /** Primitives in the root when it is a leaf, else 0. */
    final int rootCount;
    /** Nodes of the binary tree, leaves included. */
    final int nodeCount;

    private ReferenceBvhBuild(int[] nodes, int interior, int[] primitives, float[] rootBox, int rootCount) {
        // the builder's estimate of the node count is mostly close: copy only to give back much
        this.nodes = nodes.length <= NODE * (interior + (interior >> 3) + 16) ? nodes : Arrays.copyOf(nodes, NODE * interior);
        this.primitives = primitives;
        System.arraycopy(rootBox, 0, this.rootBox, 0, 6);
        this.rootCount = rootCount;
        // a full binary tree: interior nodes and one more leaf than that
        this.nodeCount = primitives.length == 0 ? 0 : 2 * interior + 1;
    }

    public int nodeCount() { return nodeCount; }

    // The children of interior node n, i = 0 (left) or 1 (right), for tests and tools; the
    // traversal reads the ints itself.

    /** Primitives in child i of node n if it is a leaf, else 0. */
    int childCount(int n, int i) { return i == 0 ? nodes[NODE * n + 14] >>> 2 : nodes[NODE * n + 15]; }

    /** Child i's interior node index, or, for a leaf, its first entry in {@link #primitives}. */
    int childRef(int n, int i) { return nodes[NODE * n + 12 + i]; }

    /** Bound k (min x y z, max x y z) of child i's box. */
    float childBound(int n, int i, int k) { return Float.intBitsToFloat(nodes[NODE * n + 6 * i + k]); }

    /**
     * Builds over boxes 0..n−1, box i at bounds[6i..6i+5] (min x y z, max x y z). The build
     * reorders {@code bounds} along with the ids (so every pass reads memory in order): the
     * caller hands the array over.
     */
    static ReferenceBvhBuild build(float[] bounds, int n) {
        int[] order = new int[n];
        for (int i = 0; i < n; i++) order[i] = i;
        float[] rootBox = new float[6], rootCentroids = new float[6];
        empty(rootBox, 0);
        empty(rootCentroids, 0);
        for (int p = 0; p < n; p++) {
            grow(rootBox, 0, bounds, 6 * p);
            growCentroid(rootCentroids, 0, bounds, 6 * p);
        }
        Builder b = new Builder(bounds, order, n);
        if (n == 0) return new ReferenceBvhBuild(b.nodes, 0, order, rootBox, 0);
        if (n < PARALLEL_BUILD) {
            int root = b.node(0, n, 0, rootBox, rootCentroids);
            return new ReferenceBvhBuild(b.nodes, b.count, order, rootBox, root < 0 ? n : 0);
        }
        // split the root here, then build the two subtrees at once
        float[][] c = b.scratch[0];
        int mid = n <= LEAF_AT_ONCE ? -1 : b.split(0, n, rootBox, rootCentroids, c[0], c[1], c[2], c[3]);
        if (mid < 0) return new ReferenceBvhBuild(b.nodes, 0, order, rootBox, n);
        int root = b.alloc(), rootAxis = b.splitAxis;
        Builder right = new Builder(bounds, order, n - mid);
        Thread worker = new Thread(() -> right.fill(-1, 1, mid, n, 1, c[2], c[3]), "rt-bvh-build");
        worker.start();
        b.fill(root, 0, 0, mid, 1, c[0], c[1]);
        try {
            worker.join();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while building the BVH", e);
        }
        // the right builder's slot for the root's right child is its node -1: append its nodes
        int offset = b.count;
        b.ensure(offset + right.count);
        System.arraycopy(right.nodes, 0, b.nodes, NODE * offset, NODE * right.count);
        for (int i = offset; i < offset + right.count; i++) {
            int o = NODE * i;
            if (b.nodes[o + 14] >>> 2 == 0) b.nodes[o + 12] += offset;
            if (b.nodes[o + 15] == 0) b.nodes[o + 13] += offset;
        }
        b.count += right.count;
        System.arraycopy(right.rootSlot, 0, b.nodes, NODE * root + 6, 6);
        int rightRef = right.rootSlot[6] < 0 ? mid : right.rootSlot[6] + offset;
        b.nodes[NODE * root + 13] = rightRef;
        b.nodes[NODE * root + 15] = right.rootSlot[6] < 0 ? n - mid : 0;
        b.nodes[NODE * root + 14] |= rootAxis;
        return new ReferenceBvhBuild(b.nodes, b.count, order, rootBox, 0);
    }

    private static final class Builder {
        final float[] bounds;
        final int[] order;
        int[] nodes;
        int count;
        int splitAxis;
        double bestCost;
        /** Per depth: the children's box and centroid bounds (left box, left centroids, right box, right centroids). */
        final float[][][] scratch = new float[MAX_DEPTH + 1][4][6];
        /** For a builder of a subtree with no parent node here: its root's box bits and interior index (−1: a leaf). */
        final int[] rootSlot = new int[7];
        // scratch for binning: per bin the box bounds and the centroid bounds
        final float[] binBox = new float[6 * BINS], binCentroids = new float[6 * BINS];
        final int[] binCount = new int[BINS];
        final float[] rightBox = new float[6 * BINS], sweepBox = new float[6];
        final int[] rightCount = new int[BINS];

        Builder(float[] bounds, int[] order, int n) {
            this.bounds = bounds;
            this.order = order;
            // grows if needed: with leaves of up to 4 (3.4 on average) a tree has 0.29–0.32 n interior nodes
            nodes = new int[NODE * (int) Math.min(Integer.MAX_VALUE / NODE, 16 + 8L * n / 25)];
        }

        int alloc() {
            ensure(count + 1);
            return count++;
        }

        void ensure(int need) {
            if (NODE * (long) need <= nodes.length) return;
            nodes = Arrays.copyOf(nodes, (int) Math.min(Integer.MAX_VALUE, Math.max(NODE * (long) need, nodes.length * 5L / 4)));
        }

        /**
         * Builds the subtree over order[from, to), with bounds nb and centroid bounds cb: a leaf
         * (returns −1) or interior nodes from the one it returns on, numbered depth first.
         */
        int node(int from, int to, int depth, float[] nb, float[] cb) {
            int n = to - from;
            if (n <= LEAF_AT_ONCE || depth >= MAX_DEPTH) return -1;
            float[][] c = scratch[depth];
            int mid = split(from, to, nb, cb, c[0], c[1], c[2], c[3]);
            if (mid < 0) return -1;
            int me = alloc();
            int axis = splitAxis;
            fill(me, 0, from, mid, depth + 1, c[0], c[1]);
            fill(me, 1, mid, to, depth + 1, c[2], c[3]);
            nodes[NODE * me + 14] |= axis;
            return me;
        }

        /** Builds child {@code slot} (0 left, 1 right) of interior node {@code parent} (−1: {@link #rootSlot}) over order[from, to). */
        void fill(int parent, int slot, int from, int to, int depth, float[] nb, float[] cb) {
            int child = node(from, to, depth, nb, cb);
            if (parent < 0) {
                for (int k = 0; k < 6; k++) rootSlot[k] = Float.floatToRawIntBits(nb[k]);
                rootSlot[6] = child;
                return;
            }
            int o = NODE * parent; // read after the recursion: it may have grown the array
            for (int k = 0; k < 6; k++) nodes[o + 6 * slot + k] = Float.floatToRawIntBits(nb[k]);
            nodes[o + 12 + slot] = child < 0 ? from : child;
            int leafCount = child < 0 ? to - from : 0;
            if (slot == 0) nodes[o + 14] = leafCount << 2;
            else nodes[o + 15] = leafCount;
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
            final float[] acc = sweepBox;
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
