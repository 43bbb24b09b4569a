package rt.accel;

import java.util.Arrays;

/**
 * A bounding volume hierarchy over n boxes, built top-down with a binned surface-area
 * heuristic (Wald 2007, "On fast construction of SAH-based bounding volume hierarchies").
 *
 * <p>Stored for traversal as {@link #nodes}, 16 ints (64 bytes) per interior node, which
 * hold both children, so that visiting a node reads one stretch of memory and tests both
 * child boxes from it (the layout of Aila and Laine 2009, "Understanding the efficiency of
 * ray traversal on GPUs"):
 *
 * <ul>
 *   <li>ints 0–5 and 6–11: the boxes of child 0 (the left) and child 1 (the right), min x y z
 *       then max x y z, as the bits of floats rounded outwards, so a box never shrinks below
 *       the doubles it bounds;
 *   <li>ints 12, 13: per child, the index of its interior node, or for a leaf its first entry
 *       in {@link #primitives};
 *   <li>int 14: the left child's primitive count (0: an interior node) shifted left by 2, and
 *       the split axis in the low 2 bits, used to visit the child nearer the ray first;
 *       int 15: the right child's primitive count.
 * </ul>
 *
 * Interior nodes are numbered in depth-first order, left child first, so a left child
 * mostly follows its parent in memory; there are (nodeCount − 1) / 2 of them, and the array
 * may be longer than that (the build's estimate), the rest of no meaning. The root's own box is {@link #rootBox}; a root that
 * is a leaf has no interior node ({@link #rootCount} &gt; 0).
 *
 * <p>The build keeps, per bin, the bounds of the boxes and of their centroids, so a node's
 * children get both without another pass; above {@link #PARALLEL_BUILD} boxes subtrees are
 * built on all cores (see {@link #build}), and the tree is the same either way.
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

    /** Ints per interior node in {@link #nodes}. */
    static final int NODE = 16;

    final int[] nodes;
    final int[] primitives;
    final float[] rootBox = new float[6];
    /** Primitives in the root when it is a leaf, else 0. */
    final int rootCount;
    /** Nodes of the binary tree, leaves included. */
    final int nodeCount;

    private BvhTree(int[] nodes, int interior, int[] primitives, float[] rootBox, int rootCount) {
        // the builder's estimate of the node count is mostly close: copy only to give back much
        this.nodes = nodes.length <= NODE * (interior + (interior >> 2) + 1024L) ? nodes : Arrays.copyOf(nodes, NODE * interior);
        this.primitives = primitives;
        System.arraycopy(rootBox, 0, this.rootBox, 0, 6);
        this.rootCount = rootCount;
        // a full binary tree: interior nodes and one more leaf than that
        this.nodeCount = primitives.length == 0 ? 0 : 2 * interior + 1;
    }

    public int nodeCount() { return nodeCount; }

    /**
     * The tree's cost by the surface area heuristic, in the build's own units (a traversal
     * step 1, a primitive test 1): Σ over interior nodes of A(node)/A(root) plus Σ over leaves
     * of A(leaf)/A(root)·(its primitives), A the box's surface area (MacDonald and Booth 1990).
     * A tree that is one leaf costs its primitive count; an empty one 0.
     */
    public double sahCost() {
        if (primitives.length == 0) return 0;
        if (rootCount > 0) return rootCount;
        double root = area(rootBox, 0);
        if (!(root > 0)) return Double.NaN;
        double sum = 1; // the root
        float[] box = new float[6];
        int interior = (nodeCount - 1) / 2;
        for (int n = 0; n < interior; n++) {
            for (int i = 0; i < 2; i++) {
                for (int k = 0; k < 6; k++) box[k] = childBound(n, i, k);
                int count = childCount(n, i);
                sum += area(box, 0) / root * (count > 0 ? count : 1);
            }
        }
        return sum;
    }

    /** Boxes placed in the leaves of big trees so far, by all builds of this process: a load's progress. */
    public static long boxesBuilt() { return BUILT.get(); }

    private static final java.util.concurrent.atomic.AtomicLong BUILT = new java.util.concurrent.atomic.AtomicLong();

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
     *
     * <p>Above {@link #PARALLEL_BUILD} boxes, subtrees of more than {@link #FORK_AT} boxes are
     * built as tasks of their own on all cores (Wald 2007's parallelism over subtrees). A
     * subtree's nodes, its splits and the order of its leaves depend only on its own range,
     * so the tree is the same as a build on one thread, node for node: each task numbers its
     * nodes as if alone, and {@link Task#place} lays them out in the one depth-first order.
     */
    static BvhTree build(float[] bounds, int n) {
        int[] order = new int[n];
        for (int i = 0; i < n; i++) order[i] = i;
        float[] rootBox = new float[6], rootCentroids = new float[6];
        empty(rootBox, 0);
        empty(rootCentroids, 0);
        for (int p = 0; p < n; p++) {
            grow(rootBox, 0, bounds, 6 * p);
            growCentroid(rootCentroids, 0, bounds, 6 * p);
        }
        if (n == 0) return new BvhTree(new int[0], 0, order, rootBox, 0);
        Slab slab = new Slab(n);
        Task root = new Task(slab, bounds, order, new byte[n], 0, n, 0, rootBox, rootCentroids, n >= PARALLEL_BUILD);
        if (n < PARALLEL_BUILD) {
            root.compute();
            BUILT.addAndGet(n);
        } else {
            java.util.concurrent.ForkJoinPool pool = new java.util.concurrent.ForkJoinPool(
                    Runtime.getRuntime().availableProcessors());
            try {
                pool.invoke(root);
            } finally {
                pool.shutdown();
            }
        }
        if (root.root < 0) return new BvhTree(new int[0], 0, order, rootBox, n);
        int total = root.total();
        return new BvhTree(slab.layOut(root, total), total, order, rootBox, 0);
    }

    /** Subtrees of more than this many boxes are built as tasks of their own (in a parallel build). */
    static final int FORK_AT = 1 << 12;

    /**
     * The one array all tasks of a build write their nodes into, in blocks of {@link #BLOCK}
     * nodes taken in turn, so that no task copies its nodes into a final array: once all are
     * built, {@link #layOut} moves them within it into depth-first order. (A task that finds
     * it full, which the estimate of 0.32 n nodes makes rare, gets blocks of its own, and the
     * nodes are then copied into a new array.) Blocks of 16 nodes: each task leaves its last
     * block part-filled, and the array is allocated, so touched, whole; with 64, that slack
     * was 2 of its 22 bytes per triangle.
     */
    static final class Slab {
        static final int BLOCK_SHIFT = 4, BLOCK = 1 << BLOCK_SHIFT;
        final int[] nodes;
        final int capacity;
        private final java.util.concurrent.atomic.AtomicInteger next = new java.util.concurrent.atomic.AtomicInteger();
        private volatile boolean overflowed;

        Slab(int n) {
            long want = 16 + 8L * n / 25 + BLOCK * (2L * n / FORK_AT + 2); // the tree, and the tasks' part-filled blocks
            capacity = (int) Math.min(Integer.MAX_VALUE / NODE, want);
            nodes = new int[NODE * capacity];
        }

        /** The first node of a new block for a task, in {@code into}; its array is {@link #nodes} or a private one. */
        int[] block(int[] base) {
            int at = next.getAndAdd(BLOCK);
            if (at >= 0 && at + BLOCK <= capacity) {
                base[0] = at;
                return nodes;
            }
            overflowed = true;
            base[0] = 0;
            return new int[NODE * BLOCK];
        }

        /** The tree in depth-first order: node i at ints NODE·i of the array returned. */
        int[] layOut(Task root, int total) {
            if (overflowed) {
                int[] out = new int[NODE * total];
                root.place(out, 0, null);
                return out;
            }
            // every used slot's final index; then each node moved once, following the permutation's chains
            int used = Math.min(capacity, next.get());
            int[] finalOf = new int[used];
            java.util.Arrays.fill(finalOf, -1);
            root.place(null, 0, finalOf);
            // a node's final slot is free (never used, or its node already moved away) or holds
            // the next node to move; finalOf −1 marks a slot whose node needs no more moving
            int[] carry = new int[NODE], next = new int[NODE];
            for (int p = 0; p < used; p++) {
                int d = finalOf[p];
                if (d < 0 || d == p) continue;
                System.arraycopy(nodes, NODE * p, carry, 0, NODE);
                finalOf[p] = -1;
                while (true) {
                    int after = d < used ? finalOf[d] : -1;
                    if (after >= 0) System.arraycopy(nodes, NODE * d, next, 0, NODE);
                    System.arraycopy(carry, 0, nodes, NODE * d, NODE);
                    if (d < used) finalOf[d] = -1;
                    if (after < 0) break;
                    int[] t = carry;
                    carry = next;
                    next = t;
                    d = after;
                }
            }
            return nodes;
        }
    }

    /**
     * The build of the subtree over order[from, to): its own interior nodes in depth-first
     * order, as a build on one thread would number them, less the subtrees it gave to tasks
     * of their own ({@link #kids}); the node where a child task's subtree would have begun is
     * its place ({@link #kidAt}). A reference to a child task's root is −1 − (its index in kids).
     * Own node i is in block i / BLOCK: ints NODE·(blockBase + i % BLOCK) of blockArray.
     */
    static final class Task extends java.util.concurrent.RecursiveAction {
        final Slab slab;
        final float[] bounds;
        final int[] order;
        final int from, to, depth;
        final float[] nb, cb;
        final boolean fork;
        int[][] blockArray = new int[4][];
        int[] blockBase = new int[4];
        int count;
        /** The subtree's root: 0 (its first node) or −1 when it is a leaf. */
        int root;
        Task[] kids = new Task[0];
        int[] kidAt = new int[0];
        int kidCount;

        /** Per box, its bin in the last full binning of the range that holds it (tasks own disjoint ranges). */
        final byte[] bins;

        Task(Slab slab, float[] bounds, int[] order, byte[] bins, int from, int to, int depth, float[] nb, float[] cb, boolean fork) {
            this.slab = slab;
            this.bins = bins;
            this.bounds = bounds;
            this.order = order;
            this.from = from;
            this.to = to;
            this.depth = depth;
            this.nb = nb;
            this.cb = cb;
            this.fork = fork;
        }

        /** A new own node: its index. */
        int alloc() {
            int i = count++;
            int b = i >>> Slab.BLOCK_SHIFT;
            if ((i & (Slab.BLOCK - 1)) == 0) {
                if (b == blockArray.length) {
                    blockArray = Arrays.copyOf(blockArray, 2 * b);
                    blockBase = Arrays.copyOf(blockBase, 2 * b);
                }
                int[] base = new int[1];
                blockArray[b] = slab.block(base);
                blockBase[b] = base[0];
            }
            return i;
        }

        /** The array that holds own node i. */
        int[] array(int i) { return blockArray[i >>> Slab.BLOCK_SHIFT]; }

        /** Where own node i begins in {@link #array}. */
        int at(int i) { return NODE * (blockBase[i >>> Slab.BLOCK_SHIFT] + (i & (Slab.BLOCK - 1))); }

        @Override
        protected void compute() {
            Builder b = new Builder(this);
            root = b.node(from, to, depth, nb, cb);
            if (fork) {
                long own = to - from;
                for (int k = 0; k < kidCount; k++) own -= kids[k].to - kids[k].from;
                BUILT.addAndGet(own);
            }
            for (int k = 0; k < kidCount; k++) {
                Task kid = kids[k];
                kid.join();
                if (kid.root < 0) { // a leaf after all: the parent's slot says so directly
                    int[] a = array(kid.parent);
                    int o = at(kid.parent);
                    a[o + 12 + kid.slot] = kid.from;
                    if (kid.slot == 0) a[o + 14] = (kid.to - kid.from) << 2 | (a[o + 14] & 3);
                    else a[o + 15] = kid.to - kid.from;
                }
            }
        }

        /** The parent node (in the parent task's numbering) and slot this task's root fills. */
        int parent, slot;

        /** Interior nodes of the whole subtree, child tasks' included. */
        int total() {
            int t = count;
            for (int k = 0; k < kidCount; k++) if (kids[k].root >= 0) t += kids[k].total();
            return t;
        }

        /**
         * Gives the subtree's nodes their final indices from {@code base} on, in depth-first
         * order, and makes their child references final: either copies them into {@code out},
         * or (out null) rewrites them where they are and records each slab slot's final index
         * in {@code finalOf}.
         */
        void place(int[] out, int base, int[] finalOf) {
            // where each child task's subtree begins: after the own nodes before its place and the subtrees placed before it
            int[] kidBase = new int[kidCount], kidTotal = new int[kidCount];
            int shift = 0;
            for (int k = 0; k < kidCount; k++) {
                kidTotal[k] = kids[k].root >= 0 ? kids[k].total() : 0;
                kidBase[k] = base + kidAt[k] + shift;
                shift += kidTotal[k];
            }
            int k = 0;
            shift = 0;
            for (int i = 0; i < count; i++) {
                while (k < kidCount && kidAt[k] <= i) shift += kidTotal[k++];
                int[] a = array(i);
                int o = at(i), g = base + i + shift;
                int left = a[o + 14] >>> 2 == 0 ? global(a[o + 12], base, kidBase, kidTotal) : a[o + 12];
                int right = a[o + 15] == 0 ? global(a[o + 13], base, kidBase, kidTotal) : a[o + 13];
                if (out != null) {
                    System.arraycopy(a, o, out, NODE * g, NODE);
                    a = out;
                    o = NODE * g;
                } else {
                    finalOf[o / NODE] = g;
                }
                a[o + 12] = left;
                a[o + 13] = right;
            }
            for (int j = 0; j < kidCount; j++) if (kids[j].root >= 0) kids[j].place(out, kidBase[j], finalOf);
        }

        /** The final index of interior child reference r. */
        private int global(int r, int base, int[] kidBase, int[] kidTotal) {
            if (r < 0) return kidBase[-1 - r];
            int shift = 0;
            for (int k = 0; k < kidCount && kidAt[k] <= r; k++) shift += kidTotal[k];
            return base + r + shift;
        }

        void addKid(Task t) {
            if (kidCount == kids.length) {
                kids = Arrays.copyOf(kids, Math.max(4, 2 * kidCount));
                kidAt = Arrays.copyOf(kidAt, kids.length);
            }
            kids[kidCount] = t;
            kidAt[kidCount++] = t.parentCount;
        }

        /** The own node count at the moment this task was made: where its subtree goes among the parent's nodes. */
        int parentCount;
    }

    private static final class Builder {
        final Task task;
        final float[] bounds;
        final int[] order;
        int splitAxis;
        double bestCost;
        /** Per depth: the children's box and centroid bounds (left box, left centroids, right box, right centroids). */
        final float[][][] scratch = new float[MAX_DEPTH + 1][][];
        // scratch for binning: per bin the box bounds and the centroid bounds
        final float[] binBox = new float[6 * BINS], binCentroids = new float[6 * BINS];
        final int[] binCount = new int[BINS];
        final float[] rightBox = new float[6 * BINS], sweepBox = new float[6];
        final int[] rightCount = new int[BINS];
        /** The bins that hold a box, ascending, after {@link #sweep}. */
        final int[] used = new int[BINS];
        int usedCount;

        Builder(Task task) {
            this.task = task;
            this.bounds = task.bounds;
            this.order = task.order;
            for (int k = 0; k < BINS; k++) {
                empty(binBox, 6 * k);
                empty(binCentroids, 6 * k);
            }
        }

        float[][] scratch(int depth) {
            float[][] c = scratch[depth];
            if (c == null) c = scratch[depth] = new float[4][6];
            return c;
        }

        /**
         * Builds the subtree over order[from, to), with bounds nb and centroid bounds cb: a leaf
         * (returns −1) or interior nodes from the one it returns on, numbered depth first.
         */
        int node(int from, int to, int depth, float[] nb, float[] cb) {
            int n = to - from;
            if (n <= LEAF_AT_ONCE || depth >= MAX_DEPTH) return -1;
            float[][] c = scratch(depth);
            int mid = split(from, to, nb, cb, c[0], c[1], c[2], c[3]);
            if (mid < 0) return -1;
            int me = task.alloc();
            int axis = splitAxis;
            fill(me, 0, from, mid, depth + 1, c[0], c[1]);
            fill(me, 1, mid, to, depth + 1, c[2], c[3]);
            task.array(me)[task.at(me) + 14] |= axis;
            return me;
        }

        /** Builds child {@code slot} (0 left, 1 right) of interior node {@code parent} over order[from, to). */
        void fill(int parent, int slot, int from, int to, int depth, float[] nb, float[] cb) {
            if (task.fork && to - from > FORK_AT && depth < MAX_DEPTH) {
                // its own task: the box is known now, the reference once the task has decided
                Task t = new Task(task.slab, bounds, order, task.bins, from, to, depth, nb.clone(), cb.clone(), true);
                t.parent = parent;
                t.slot = slot;
                t.parentCount = task.count;
                task.addKid(t);
                int[] a = task.array(parent);
                int o = task.at(parent);
                for (int k = 0; k < 6; k++) a[o + 6 * slot + k] = Float.floatToRawIntBits(nb[k]);
                a[o + 12 + slot] = -task.kidCount;
                if (slot == 0) a[o + 14] = 0;
                else a[o + 15] = 0;
                t.fork();
                return;
            }
            int child = node(from, to, depth, nb, cb);
            int[] a = task.array(parent);
            int o = task.at(parent);
            for (int k = 0; k < 6; k++) a[o + 6 * slot + k] = Float.floatToRawIntBits(nb[k]);
            a[o + 12 + slot] = child < 0 ? from : child;
            int leafCount = child < 0 ? to - from : 0;
            if (slot == 0) a[o + 14] = leafCount << 2;
            else a[o + 15] = leafCount;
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
            if (split < 0) {
                clearBins();
                return -1;
            }
            if (stride > 1) {
                clearBins();
                return partitionBounding(from, to, ax, lo, scale, split, lb, lc, rb, rc);
            }
            double parentArea = area(nb, 0);
            // SAH: traversal cost 1 against intersecting every primitive of a leaf
            double splitCost = 1 + (parentArea > 0 ? bestCost / parentArea : n);
            if (n <= MAX_LEAF && splitCost >= n) {
                clearBins();
                return -1;
            }

            empty(lb, 0);
            empty(lc, 0);
            empty(rb, 0);
            empty(rc, 0);
            for (int j = 0; j < usedCount; j++) {
                int k = used[j];
                grow(k <= split ? lb : rb, 0, binBox, 6 * k);
                grow(k <= split ? lc : rc, 0, binCentroids, 6 * k);
            }
            clearBins();
            return partition(from, to, split);
        }

        /** Empties the bins {@link #sweep} filled, for the next one. */
        void clearBins() {
            for (int j = 0; j < usedCount; j++) {
                int k = used[j];
                binCount[k] = 0;
                empty(binBox, 6 * k);
                empty(binCentroids, 6 * k);
            }
            usedCount = 0;
        }

        /**
         * Bins every {@code stride}-th box of order[from, to) and returns the bin after which
         * the split is cheapest by SAH (its cost in {@link #bestCost}), or −1 if none splits.
         *
         * <p>Only the bins that hold a box are swept: a split after an empty bin has the same
         * two children, so the same cost, as the split after the last bin before it that
         * holds one, and the first of equal costs wins; so the split and its cost are exactly
         * those of a sweep over all the bins.
         */
        int sweep(int from, int to, int ax, float lo, double scale, int stride) {
            if (usedCount > 0) clearBins();
            binAll(from, to, stride, ax, lo, scale);
            int m = 0, n = 0;
            for (int k = 0; k < BINS; k++) {
                if (binCount[k] == 0) continue;
                used[m++] = k;
                n += binCount[k];
            }
            usedCount = m;
            // sweep from the right, then from the left, for the cheapest split
            final float[] acc = sweepBox;
            empty(acc, 0);
            int accCount = 0;
            for (int j = m - 1; j > 0; j--) {
                int k = used[j];
                grow(acc, 0, binBox, 6 * k);
                accCount += binCount[k];
                System.arraycopy(acc, 0, rightBox, 6 * j, 6);
                rightCount[j] = accCount;
            }
            empty(acc, 0);
            accCount = 0;
            double best = Double.POSITIVE_INFINITY;
            int split = -1;
            for (int j = 0; j < m - 1; j++) {
                int k = used[j];
                grow(acc, 0, binBox, 6 * k);
                accCount += binCount[k];
                double cost = area(acc, 0) * accCount + area(rightBox, 6 * (j + 1)) * rightCount[j + 1];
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

        /**
         * Bins every {@code stride}-th box of order[from, to) (with stride 1 keeping each box's
         * bin for the partition that follows). Neighbouring boxes mostly fall in the same bin,
         * so the bin being grown is held in locals while they do, and written back when the
         * bin changes: growing it in the arrays made each box wait for the last one's stores.
         * The bounds are grown by the same operations in the same order, so they are the same
         * floats.
         */
        void binAll(int from, int to, int stride, int ax, float lo, double scale) {
            final float[] bd = bounds, bb = binBox, bc = binCentroids;
            final byte[] bins = stride == 1 ? task.bins : null;
            int cur = -1, count = 0;
            float b0 = 0, b1 = 0, b2 = 0, b3 = 0, b4 = 0, b5 = 0, c0 = 0, c1 = 0, c2 = 0, c3 = 0, c4 = 0, c5 = 0;
            for (int i = from; i < to; i += stride) {
                int p = 6 * i;
                int k = bin(bd[p + ax] + bd[p + 3 + ax], lo, scale);
                if (bins != null) bins[i] = (byte) k;
                if (k != cur) {
                    if (cur >= 0) {
                        int o = 6 * cur;
                        binCount[cur] = count;
                        bb[o] = b0; bb[o + 1] = b1; bb[o + 2] = b2; bb[o + 3] = b3; bb[o + 4] = b4; bb[o + 5] = b5;
                        bc[o] = c0; bc[o + 1] = c1; bc[o + 2] = c2; bc[o + 3] = c3; bc[o + 4] = c4; bc[o + 5] = c5;
                    }
                    cur = k;
                    int o = 6 * k;
                    count = binCount[k];
                    b0 = bb[o]; b1 = bb[o + 1]; b2 = bb[o + 2]; b3 = bb[o + 3]; b4 = bb[o + 4]; b5 = bb[o + 5];
                    c0 = bc[o]; c1 = bc[o + 1]; c2 = bc[o + 2]; c3 = bc[o + 3]; c4 = bc[o + 4]; c5 = bc[o + 5];
                }
                count++;
                // grow and growCentroid, inlined on the locals
                float l0 = bd[p], l1 = bd[p + 1], l2 = bd[p + 2], h0 = bd[p + 3], h1 = bd[p + 4], h2 = bd[p + 5];
                b0 = l0 < b0 ? l0 : b0;
                b1 = l1 < b1 ? l1 : b1;
                b2 = l2 < b2 ? l2 : b2;
                b3 = h0 > b3 ? h0 : b3;
                b4 = h1 > b4 ? h1 : b4;
                b5 = h2 > b5 ? h2 : b5;
                float m0 = l0 + h0, m1 = l1 + h1, m2 = l2 + h2;
                c0 = m0 < c0 ? m0 : c0;
                c1 = m1 < c1 ? m1 : c1;
                c2 = m2 < c2 ? m2 : c2;
                c3 = m0 > c3 ? m0 : c3;
                c4 = m1 > c4 ? m1 : c4;
                c5 = m2 > c5 ? m2 : c5;
            }
            if (cur >= 0) {
                int o = 6 * cur;
                binCount[cur] = count;
                bb[o] = b0; bb[o + 1] = b1; bb[o + 2] = b2; bb[o + 3] = b3; bb[o + 4] = b4; bb[o + 5] = b5;
                bc[o] = c0; bc[o + 1] = c1; bc[o + 2] = c2; bc[o + 3] = c3; bc[o + 4] = c4; bc[o + 5] = c5;
            }
        }

        /**
         * Moves the boxes of bins 0..split (with their ids) to the front; returns where the rest
         * start. Their bins are those {@link #binAll} kept, moved along with them.
         */
        int partition(int from, int to, int split) {
            final byte[] bins = task.bins;
            int mid = from, end = to - 1;
            while (mid <= end) {
                if (bins[mid] <= split) {
                    mid++;
                } else {
                    byte t = bins[mid];
                    bins[mid] = bins[end];
                    bins[end] = t;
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

    // Grown by "x < b ? x : b" rather than Math.min (which differs on the sign of a zero), and
    // stored unconditionally, so the JIT can use conditional moves instead of branches that
    // random boxes make unpredictable.

    static void grow(float[] b, int o, float[] src, int s) {
        for (int k = 0; k < 3; k++) {
            float lo = src[s + k], hi = src[s + 3 + k], bl = b[o + k], bh = b[o + 3 + k];
            b[o + k] = lo < bl ? lo : bl;
            b[o + 3 + k] = hi > bh ? hi : bh;
        }
    }

    /** Grows centroid bounds b by the centroid of box src, kept as lo + hi (twice the centroid). */
    static void growCentroid(float[] b, int o, float[] src, int s) {
        for (int k = 0; k < 3; k++) {
            float c = src[s + k] + src[s + 3 + k], bl = b[o + k], bh = b[o + 3 + k];
            b[o + k] = c < bl ? c : bl;
            b[o + 3 + k] = c > bh ? c : bh;
        }
    }

    static double area(float[] b, int o) {
        double x = b[o + 3] - b[o], y = b[o + 4] - b[o + 1], z = b[o + 5] - b[o + 2];
        return x * y + y * z + z * x;
    }

    /** Stores [lo, hi] as floats that contain it. */
    static void putBounds(float[] out, int at, double lo, double hi) {
        float l = (float) lo, h = (float) hi;
        out[at] = l > lo ? down(l) : l;
        out[at + 3] = h < hi ? up(h) : h;
    }

    /** {@link Math#nextDown(float)} for an f that is neither NaN nor −∞ (f > some double), without its special cases' calls. */
    private static float down(float f) {
        return f == 0 ? -Float.MIN_VALUE : Float.intBitsToFloat(Float.floatToRawIntBits(f) + (f > 0 ? -1 : 1));
    }

    /** {@link Math#nextUp(float)} for an f that is neither NaN nor +∞ (f < some double). */
    private static float up(float f) {
        return f == 0 ? Float.MIN_VALUE : Float.intBitsToFloat(Float.floatToRawIntBits(f) + (f > 0 ? 1 : -1));
    }
}
