package rt.accel;

import java.util.Arrays;

/**
 * Finds where rays meet a {@link SceneGeometry}: the nearest hit, or whether anything at all
 * lies on a segment (shadow rays, which stop at the first). Not thread-safe: each rendering
 * thread has its own, sharing the immutable geometry and its {@link Bvh}.
 *
 * <p>Rays are o + t·d with any non-zero d (not necessarily unit); hits count for t strictly
 * inside (tMin, tMax). Planes are unbounded and are tested outside the BVHs. Each level
 * (the world, and every nested level: spheres, mesh instances and child instances) and each
 * mesh are searched through their BVH, or linearly when small. A ray enters a transformed
 * instance as M⁻¹o + t·M⁻¹d, so t means the same in every space; it enters a child instance
 * the same way, and the level's search runs on the stack above its parent's; below a
 * small level (one without a tree) the children wait in one queue, nearest ball first,
 * whatever level they are in.
 */
public final class Intersector {
    /**
     * Below this many primitives a linear search beats a BVH (measured with the JMH
     * benchmark in bench/java: see docs/performance.md).
     */
    public static final int BVH_THRESHOLD = 8;
    /** Widens box exits by 2γ₃ so rounding never culls a box the ray touches (pbrt-v4 §6.8). */
    private static final double BOX_ROBUST = 1 + 2 * (3 * 0x1p-53) / (1 - 3 * 0x1p-53);

    /** The level being searched and its tree: the world, or a nested level while the ray is in it. */
    private SceneGeometry g;
    private BvhTree top;
    private final SceneGeometry world;
    private final BvhTree worldTop;
    /** The nested levels' trees, by level id. */
    private final BvhTree[] levelTop;
    private final BvhTree[] meshBvh;
    // the traversal stack: deferred children, as node or first primitive, primitive count (0: an interior node) and entry distance
    private final int[] stackNode, stackCount;
    private final double[] stackEntry;
    // the nested levels the ray is in: how many, the child instance taken at each, and the ray of the level above each
    private int depth;
    private final int[] path;
    private final double[] savedRay;
    private final int[] savedSetUp;
    private final SceneGeometry[] savedLevel;
    private static final int SAVED = 16;
    /** Per level the ray is in, the child instances of a small level still to enter, by entry distance. */
    private final double[] candidateEntry;
    private final int[] candidateChild;
    /** Whether small levels start a best-first search ({@link #nearestBestFirst}); whether one is under way. */
    private final boolean bestFirst;
    private boolean searching;
    // the best-first search's small levels expanded: per node its ray (7 doubles), level, depth, the node it was entered from and by which child
    private double[] nodeRay = new double[7 * 64];
    private SceneGeometry[] nodeLevel = new SceneGeometry[64];
    private int[] nodeDepth = new int[64], nodeParent = new int[64], nodeChild = new int[64];
    private int nodeCount;
    // its list of child instances not yet entered, two longs each, side by side (where four
    // arrays took four places): the entry distance as an ordered key ({@link #key}), and
    // the order it was queued in, the node it was found from and which child (order << 32 |
    // node << 4 | child: under 2^28 nodes and 16 children, as the budget and LINEAR_LEVEL
    // bound them); a binary min-heap by entry, ties by the order queued (a stack in a second start until its first hit)
    private long[] queue = new long[2 * 64];
    private int queueSize;
    private long queued;
    /**
     * Nested levels of at most this many primitives have no tree: their children are entered
     * nearest ball first ({@link #nearestInSmallLevel}), tested against balls, which need none
     * of the box tests' set-up (three divisions per level entered).
     */
    static final int LINEAR_LEVEL = 16;
    /**
     * A query enters at most this many child instances (and the {@link #DIVE_AFTER} of one
     * best-first start that found nothing). Copies that a ray cannot tell apart — 2^k of them
     * placed within rounding of each other, or all overlapping — would otherwise make one
     * ray's search exponential in the nesting. A cloud of 10²⁴ distinct copies (`rt generate
     * nested 24 10 sphere` and `triangle`, 512², 1 and 4 samples) takes at most 301 best first
     * (380 when the search went depth first until its first hit, about 2 300 depth first all
     * the way, whose pictures were the same with a bound of 4096): this one changes no
     * picture of copies that can be told apart, and bounds the others' time.
     */
    public static final long LEVEL_BUDGET = 1 << 13;
    /** A best-first search that has entered this many child instances with nothing hit starts again depth first ({@link #nearestBestFirst}). */
    static final long DIVE_AFTER = 1 << 10;
    /** Child instances entered by the current query; queries that ran out of {@link #LEVEL_BUDGET}. */
    private long entered, abandoned;
    /** Whether the current query's next second start ({@link #nearestBestFirst}) still leaves its first start uncounted. */
    private boolean freeStartAgain;

    // the current ray and its precomputed forms, each made when first needed: the slab tests'
    // reciprocals and near-child signs (boxReady), the watertight test's shear (shearReady)
    private double ox, oy, oz, dx, dy, dz, dd, ix, iy, iz;
    private int nearSigns;
    private int kx, ky, kz;
    private double okx, oky, okz, shx, shy, shz;
    private boolean boxReady, shearReady;
    // the world ray's, kept while the current ray is in an instance's space
    private double sox, soy, soz, sdx, sdy, sdz, sdd, six, siy, siz, sokx, soky, sokz, sshx, sshy, sshz;
    private int snearSigns, skx, sky, skz;
    private boolean sboxReady, sshearReady;
    // barycentrics of the last triangle hit by triangle(); whether sphere() last returned its far root
    private double ua, ub, uc;
    private boolean farRoot;
    /** A sphere the queries skip (−1: none); see {@link #ignoreSphere}. */
    private int ignoredSphere = -1;
    // the nearest search in progress
    private double best;
    private boolean found;
    private Hit out;

    public Intersector(SceneGeometry g, Bvh acc) { this(g, acc, true); }

    /** With small levels searched best first, or (tests, benchmarks) depth first all the way. */
    Intersector(SceneGeometry g, Bvh acc, boolean bestFirst) {
        this.bestFirst = bestFirst;
        this.g = world = g;
        this.top = worldTop = acc == null ? null : acc.top;
        this.levelTop = acc == null ? new BvhTree[g.levelCount() + 1] : acc.levels;
        this.meshBvh = acc == null ? new BvhTree[g.meshes.length] : acc.meshes;
        int h = g.levelHeight();
        int stack = 4 * BvhTree.MAX_DEPTH + 16 + h * (2 * BvhTree.MAX_DEPTH + 8);
        stackNode = new int[stack];
        stackCount = new int[stack];
        stackEntry = new double[stack];
        path = new int[h];
        savedRay = new double[SAVED * h];
        savedSetUp = new int[6 * h];
        savedLevel = new SceneGeometry[h];
        candidateEntry = new double[LINEAR_LEVEL * (h + 1)];
        candidateChild = new int[LINEAR_LEVEL * (h + 1)];
    }

    /** The BVHs to use for {@code g}: a tree for each level with at least {@link #BVH_THRESHOLD} primitives. */
    public static Bvh accelerate(SceneGeometry g) { return accelerate(g, BVH_THRESHOLD); }

    /** Trees for the levels with at least {@code threshold} primitives. */
    static Bvh accelerate(SceneGeometry g, int threshold) {
        BvhTree[] meshes = new BvhTree[g.meshes.length];
        for (int i = 0; i < meshes.length; i++) {
            Mesh m = g.meshes[i];
            if (m.count >= threshold) meshes[i] = m.tree; // made with the mesh, which is in its leaves' order
        }
        BvhTree[] levels = new BvhTree[g.levelCount() + 1];
        for (int id = 1; id < levels.length; id++) levels[id] = levelTree(g.levels[id], Math.max(threshold, LINEAR_LEVEL + 1));
        return new Bvh(levelTree(g, threshold), meshes, levels);
    }

    /** The tree over a level's bounded primitives, or null below {@code threshold} of them. */
    private static BvhTree levelTree(SceneGeometry g, int threshold) {
        int n = g.boundedCount();
        if (n < threshold) return null;
        float[] bounds = new float[6 * n];
        for (int i = 0; i < n; i++) g.bounds(i, bounds, 6 * i);
        return BvhTree.build(bounds, n);
    }

    /** Makes (o, d) the current ray with all its set-up made; package-private for the micro-benchmarks of the single tests. */
    void setRay(double ox, double oy, double oz, double dx, double dy, double dz) {
        begin(ox, oy, oz, dx, dy, dz);
        boxSetUp();
        shearSetUp();
    }

    /**
     * Makes (o, d) the current ray. Its set-up for box and triangle tests waits until a test
     * needs it: a ray that meets no box (or only spheres and planes) never pays for it.
     */
    private void begin(double ox, double oy, double oz, double dx, double dy, double dz) {
        this.ox = ox;
        this.oy = oy;
        this.oz = oz;
        this.dx = dx;
        this.dy = dy;
        this.dz = dz;
        dd = dx * dx + dy * dy + dz * dz;
        boxReady = shearReady = false;
    }

    /** The slab tests' reciprocals, and per axis whether the ray runs towards −∞ on it (bit a of {@link #nearSigns}). */
    private void boxSetUp() {
        ix = 1 / dx;
        iy = 1 / dy;
        iz = 1 / dz;
        nearSigns = negative(dx) | negative(dy) << 1 | negative(dz) << 2;
        boxReady = true;
    }

    /**
     * 1 if x &lt; 0, else 0, from the sign bit rather than a compare (a branch the JIT saw go one
     * way only in the first rays costs a recompilation when it goes the other): x + 0.0 turns
     * −0 into +0, so its sign bit is x &lt; 0 for every x but NaN (a ray with a NaN direction
     * meets nothing, in whatever order it is searched).
     */
    private static int negative(double x) { return (int) (Double.doubleToRawLongBits(x + 0.0) >>> 63); }

    /** The watertight triangle set-up (Woop, Benthin, Wald, JCGT 2013): shear so the ray is +z. */
    private void shearSetUp() {
        double ax = Math.abs(dx), ay = Math.abs(dy), az = Math.abs(dz);
        kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
        kx = kz == 2 ? 0 : kz + 1;
        ky = kx == 2 ? 0 : kx + 1;
        double dkz = comp(kz, dx, dy, dz);
        if (dkz < 0) {
            int swap = kx;
            kx = ky;
            ky = swap;
        }
        shx = comp(kx, dx, dy, dz) / dkz;
        shy = comp(ky, dx, dy, dz) / dkz;
        shz = 1 / dkz;
        okx = comp(kx, ox, oy, oz);
        oky = comp(ky, ox, oy, oz);
        okz = comp(kz, ox, oy, oz);
        shearReady = true;
    }

    private static double comp(int k, double x, double y, double z) {
        return k == 0 ? x : k == 1 ? y : z;
    }

    /** Takes the ray into instance {@code inst}'s space, keeping the world ray for {@link #leaveInstance()}. */
    private void enterInstance(int inst) {
        sox = ox; soy = oy; soz = oz; sdx = dx; sdy = dy; sdz = dz; sdd = dd; six = ix; siy = iy; siz = iz;
        skx = kx; sky = ky; skz = kz; sokx = okx; soky = oky; sokz = okz; sshx = shx; sshy = shy; sshz = shz;
        snearSigns = nearSigns; sboxReady = boxReady; sshearReady = shearReady;
        beginMapped(g.worldToInstance, 12 * inst);
    }

    /** Makes the current ray's image under the affine map w[o..o+11] the current ray. */
    private void beginMapped(double[] w, int o) {
        begin(w[o] * ox + w[o + 1] * oy + w[o + 2] * oz + w[o + 3],
                w[o + 4] * ox + w[o + 5] * oy + w[o + 6] * oz + w[o + 7],
                w[o + 8] * ox + w[o + 9] * oy + w[o + 10] * oz + w[o + 11],
                w[o] * dx + w[o + 1] * dy + w[o + 2] * dz,
                w[o + 4] * dx + w[o + 5] * dy + w[o + 6] * dz,
                w[o + 8] * dx + w[o + 9] * dy + w[o + 10] * dz);
    }

    private void leaveInstance() {
        ox = sox; oy = soy; oz = soz; dx = sdx; dy = sdy; dz = sdz; dd = sdd; ix = six; iy = siy; iz = siz;
        kx = skx; ky = sky; kz = skz; okx = sokx; oky = soky; okz = sokz; shx = sshx; shy = sshy; shz = sshz;
        nearSigns = snearSigns; boxReady = sboxReady; shearReady = sshearReady;
    }

    /**
     * Takes the ray into child instance c of the current level: keeps the ray and its set-up
     * as they are for {@link #leaveLevel}, and makes the child's level the current one.
     */
    private void enterLevel(int c) {
        final double[] s = savedRay;
        int o = SAVED * depth;
        s[o] = ox; s[o + 1] = oy; s[o + 2] = oz; s[o + 3] = dx; s[o + 4] = dy; s[o + 5] = dz; s[o + 6] = dd;
        s[o + 7] = ix; s[o + 8] = iy; s[o + 9] = iz; s[o + 10] = okx; s[o + 11] = oky; s[o + 12] = okz;
        s[o + 13] = shx; s[o + 14] = shy; s[o + 15] = shz;
        final int[] u = savedSetUp;
        int q = 6 * depth;
        u[q] = nearSigns; u[q + 1] = kx; u[q + 2] = ky; u[q + 3] = kz;
        u[q + 4] = (boxReady ? 1 : 0) | (shearReady ? 2 : 0);
        savedLevel[depth] = g;
        intoChild(c);
    }

    /** Makes child instance c of the current level the current level, the ray mapped into its space; counts it as entered. */
    private void intoChild(int c) {
        entered++;
        SceneGeometry parent = g;
        path[depth++] = c;
        if (!parent.childIdentity[c]) beginMapped(parent.parentToChild, 12 * c);
        g = parent.childLevel[c];
        top = levelTop[g.levelId];
    }

    /**
     * Whether the ray may pass through child instance c's ball within (tMin, tMax): false
     * only where it clearly does not. With f = o − centre, the ray meets the ball where
     * dd·t² + 2(f·d)t + (f·f − r²) = 0; the discriminant is taken as dd·r² − ‖f × d‖²
     * (no cancellation between two large terms), with margins of 1e-9 far above its rounding.
     */
    private boolean meetsChildBall(int c, double tMin, double tMax) { return childBallEntry(c, tMin, tMax) <= tMax; }

    /**
     * Where the ray enters child c's ball, at least tMin; NaN where it clearly misses it in
     * (tMin, tMax) (NaN, not +∞, which an unbounded search's tMax would let through).
     */
    private double childBallEntry(int c, double tMin, double tMax) {
        final double[] b = g.childBall;
        double fx = ox - b[4 * c], fy = oy - b[4 * c + 1], fz = oz - b[4 * c + 2], r2 = b[4 * c + 3];
        double cx = fy * dz - fz * dy, cy = fz * dx - fx * dz, cz = fx * dy - fy * dx;
        double disc = dd * r2 - (cx * cx + cy * cy + cz * cz);
        if (disc < -1e-9 * dd * r2) return Double.NaN; // the line passes outside the ball
        double fd = fx * dx + fy * dy + fz * dz, root = Math.sqrt(Math.max(disc, 0));
        double slack = 1e-9 * (Math.abs(fd) + root) + 1e-9 * Math.sqrt(dd * r2);
        // the ball spans t in [(−fd − root)/dd, (−fd + root)/dd]
        if (!(-fd + root + slack >= tMin * dd && -fd - root - slack <= tMax * dd)) return Double.NaN;
        return Math.max(tMin, (-fd - root - slack) / dd);
    }

    /**
     * The nearest search over a level without a tree that places at most {@link #LINEAR_LEVEL}
     * child instances: best first from here down ({@link #nearestBestFirst}), or, inside a
     * level with a tree that such a search entered, depth first.
     */
    private void nearestInSmallLevel(double tMin, int base) {
        if (searching || !bestFirst) nearestInSmallLevelDepthFirst(tMin, base);
        else nearestBestFirst(tMin, base);
    }

    /**
     * The nearest search from a small level down, best first. The child instances whose
     * balls the ray meets wait in one list, whatever level they are in, a queue by where the
     * ray enters each ball, and the search ends when the nearest waiting entry lies beyond
     * the nearest hit: no ball that begins beyond the final hit is entered, which is the
     * fewest a search by balls can enter. In the 24-deep cloud of `rt generate nested 24 10
     * sphere` at 512², nearest queries entered 5.48 M child instances this way, 7.33 M when
     * the search went depth first until its first hit, and 15.2 M depth first all the way
     * (which enters every ball that begins before the nearest hit found so far).
     *
     * <p>Where copies' balls coincide (2^k copies a ray cannot tell apart), ordering by entry
     * alone takes all the shallow big balls before any deep one, and {@link #LEVEL_BUDGET}
     * would run out with nothing found. So a search that has entered {@link #DIVE_AFTER}
     * with nothing hit starts again from its first level, with what it entered not counted:
     * the list is then a stack until the first hit, each level's children pushed nearest
     * last, so it runs down to a leaf at once as a depth-first search does, and from that hit
     * on a queue again. No query of the 24-deep clouds (1 and 4 samples) starts again; the
     * query through the 30-deep doubling in NestedLevelsTest does, and finds what the
     * depth-first start found (a dive from where best first had got to found a farther copy). A level with a tree is searched depth first.
     */
    private void nearestBestFirst(double tMin, int base) {
        searching = true;
        searchDepth = depth;
        searchNode = 0;
        nodeCount = 0;
        queueSize = 0;
        queued = 0;
        byEntry = true;
        final long enteredBefore = entered;
        int c = expand(tMin, base, newNode(-1, -1), -1, -1);
        while (true) {
            if (c < 0) { // nothing to go down into at once: the list's next child, if any may lie before the nearest hit
                if (!byEntry && found) {
                    byEntry = true;
                    heapify();
                } else if (byEntry && !found && entered - enteredBefore >= DIVE_AFTER) {
                    // nothing hit yet: start again, depth first until the first hit, and count
                    // only what this second start enters against the budget (once a query: a
                    // query through many such levels counts the later ones' first starts too)
                    if (freeStartAgain) entered = enteredBefore;
                    freeStartAgain = false;
                    nodeCount = 1;
                    queueSize = 0;
                    queued = 0;
                    byEntry = false;
                    loadNode(0);
                    searchNode = 0;
                    c = expand(tMin, base, 0, -1, -1);
                    continue;
                }
                if (queueSize == 0) break;
                int from;
                if (byEntry) {
                    if (!(entryOf(queue[0]) <= best)) break;
                    from = nodeOf(queue[1]);
                    c = childOf(queue[1]);
                    popQueue();
                } else {
                    int k = --queueSize;
                    if (!(entryOf(queue[2 * k]) <= best)) continue;
                    from = nodeOf(queue[2 * k + 1]);
                    c = childOf(queue[2 * k + 1]);
                }
                // the next child taken starts from its own node; the path above the node is
                // filled in from the links when a hit needs it
                loadNode(from);
                searchNode = from;
            }
            if (entered >= LEVEL_BUDGET) {
                entered = LEVEL_BUDGET + 1;
                break;
            }
            intoChild(c);
            if (top == null && g.childCount > 0 && g.childCount <= LINEAR_LEVEL) {
                c = expand(tMin, base, -1, searchNode, c);
            } else {
                nearestInLevel(tMin, base);
                c = -1;
            }
        }
        loadNode(0);
        searching = false;
    }

    /** In a search of {@link #nearestBestFirst}: the node the current child was entered from, and the search's first depth. */
    private int searchNode, searchDepth;
    /** Whether that search's list is a heap by entry, or (a second start before its first hit) a stack. */
    private boolean byEntry;

    /** Makes node n's ray, level and depth the current ones (its set-up made again when needed). */
    private void loadNode(int n) {
        final double[] r = nodeRay;
        int o = 7 * n;
        ox = r[o]; oy = r[o + 1]; oz = r[o + 2]; dx = r[o + 3]; dy = r[o + 4]; dz = r[o + 5]; dd = r[o + 6];
        boxReady = shearReady = false;
        g = nodeLevel[n];
        depth = nodeDepth[n];
        top = depth == 0 ? worldTop : levelTop[g.levelId];
    }

    /**
     * The current small level in a search of {@link #nearestBestFirst}: its own primitives
     * tested, and its children whose balls the ray meets added to the list: to the heap, or
     * in a second start before its first hit on top of the stack, nearest last. Its node is {@code me}, or
     * (−1) made when it has a child to add, entered from node {@code parent} by child
     * {@code child}. Returns the child the search takes next where that is one of these
     * (−1: the list decides), which then never goes into the list: the list's next child is
     * most often the nearest one just found, and its push, pop and node load are saved. The
     * order of the children taken is the list's all the same: the one taken at once is the
     * one the list would give next, and the others keep their order among themselves.
     */
    private int expand(double tMin, int base, int me, int parent, int child) {
        final SceneGeometry lv = g;
        for (int i = 0, first = lv.sphereCount + lv.instanceCount; i < first; i++) nearestPrimitive(i, tMin, base);
        final double[] entry = candidateEntry;
        final int[] children = candidateChild;
        final int at = LINEAR_LEVEL * depth, n = childEntries(tMin, at, false);
        if (n == 0) return -1;
        if (me < 0) me = newNode(parent, child);
        searchNode = me;
        if (found && !byEntry) { // the first hit of a second start: a queue again
            byEntry = true;
            heapify();
        }
        if (byEntry) {
            // the nearest new entry, the first of equal ones (the heap's ties go by the order queued)
            int m = at;
            for (int k = at + 1; k < at + n; k++) if (entry[k] < entry[m]) m = k;
            double e = entry[m];
            boolean next = e <= best && (queueSize == 0 || key(e) < queue[0]);
            for (int k = at; k < at + n; k++) if (k != m || !next) pushQueue(entry[k], me, children[k]);
            return next ? children[m] : -1;
        }
        sortByEntry(at, at + n);
        for (int k = at + n - 1; k > at; k--) pushStack(entry[k], me, children[k]);
        return entry[at] <= best ? children[at] : -1; // the stack's top, which it would drop beyond best
    }

    /** Sorts candidates [from, to) by their key (entry distance, or negated chord), equal ones kept in child order (insertion sort: a few). */
    private void sortByEntry(int from, int to) {
        final double[] entry = candidateEntry;
        final int[] child = candidateChild;
        for (int j = from + 1; j < to; j++) {
            double e = entry[j];
            int c = child[j], k = j;
            for (; k > from && entry[k - 1] > e; k--) {
                entry[k] = entry[k - 1];
                child[k] = child[k - 1];
            }
            entry[k] = e;
            child[k] = c;
        }
    }

    /** A node for the current level, its ray and depth as they are now. */
    private int newNode(int parent, int child) {
        int n = nodeCount++;
        if (n == nodeLevel.length) {
            int cap = 2 * n;
            nodeRay = Arrays.copyOf(nodeRay, 7 * cap);
            nodeLevel = Arrays.copyOf(nodeLevel, cap);
            nodeDepth = Arrays.copyOf(nodeDepth, cap);
            nodeParent = Arrays.copyOf(nodeParent, cap);
            nodeChild = Arrays.copyOf(nodeChild, cap);
        }
        final double[] r = nodeRay;
        int o = 7 * n;
        r[o] = ox; r[o + 1] = oy; r[o + 2] = oz; r[o + 3] = dx; r[o + 4] = dy; r[o + 5] = dz; r[o + 6] = dd;
        nodeLevel[n] = g;
        nodeDepth[n] = depth;
        nodeParent[n] = parent;
        nodeChild[n] = child;
        return n;
    }

    /**
     * A heap key for entry distance e: its bits, the negative ones' turned around, so that
     * keys compare as longs as the distances do as doubles (−0 taken as +0, which equals it;
     * NaN never queued: entries come from the ball test's comparisons).
     */
    private static long key(double e) {
        long b = Double.doubleToRawLongBits(e + 0.0);
        return b ^ ((b >> 63) >>> 1);
    }

    private static double entryOf(long key) { return Double.longBitsToDouble(key ^ ((key >> 63) >>> 1)); }

    private static int nodeOf(long v) { return (int) v >>> 4; }

    private static int childOf(long v) { return (int) v & 15; }

    private void put(int i, double e, int node, int c) {
        if (i == queue.length >> 1) queue = Arrays.copyOf(queue, 2 * queue.length);
        queue[2 * i] = key(e);
        queue[2 * i + 1] = queued++ << 32 | (long) node << 4 | c;
    }

    /** Onto the list as a stack (a second start before its first hit). */
    private void pushStack(double e, int node, int c) { put(queueSize++, e, node, c); }

    /** Makes the stack a heap by entry (Floyd's bottom-up construction), for a second start's search after its first hit. */
    private void heapify() {
        for (int i = (queueSize >>> 1) - 1; i >= 0; i--) siftDown(i, queueSize);
    }

    private void pushQueue(double e, int node, int c) {
        int i = queueSize++;
        put(i, e, node, c);
        final long[] q = queue;
        long k = q[2 * i], v = q[2 * i + 1];
        while (i > 0) {
            int up = (i - 1) >>> 1;
            if (!before(k, v, q[2 * up], q[2 * up + 1])) break;
            q[2 * i] = q[2 * up];
            q[2 * i + 1] = q[2 * up + 1];
            i = up;
        }
        q[2 * i] = k;
        q[2 * i + 1] = v;
    }

    /** Takes the heap's first entry away. */
    private void popQueue() {
        int last = --queueSize;
        if (last == 0) return;
        queue[0] = queue[2 * last];
        queue[1] = queue[2 * last + 1];
        siftDown(0, last);
    }

    /** Moves entry i of the heap [0, size) down to where it belongs. */
    private void siftDown(int i, int size) {
        final long[] q = queue;
        long k = q[2 * i], v = q[2 * i + 1];
        while (true) {
            int l = 2 * i + 1;
            if (l >= size) break;
            int m = l + 1 < size && before(q[2 * l + 2], q[2 * l + 3], q[2 * l], q[2 * l + 1]) ? l + 1 : l;
            if (!before(q[2 * m], q[2 * m + 1], k, v)) break;
            q[2 * i] = q[2 * m];
            q[2 * i + 1] = q[2 * m + 1];
            i = m;
        }
        q[2 * i] = k;
        q[2 * i + 1] = v;
    }

    /** Whether entry (k1, v1) comes before (k2, v2): the nearer entry, or of equal ones the one queued first. */
    private static boolean before(long k1, long v1, long k2, long v2) { return k1 < k2 || k1 == k2 && v1 < v2; }

    /**
     * {@link #nearestInSmallLevel} inside a level with a tree that a best-first search
     * entered: its spheres and meshes, then the children whose balls the ray meets, nearest
     * entry first, each skipped once the nearest hit lies before its ball.
     */
    private void nearestInSmallLevelDepthFirst(double tMin, int base) {
        final SceneGeometry lv = g;
        for (int i = 0, first = lv.sphereCount + lv.instanceCount; i < first; i++) nearestPrimitive(i, tMin, base);
        final double[] entry = candidateEntry;
        final int[] child = candidateChild;
        final int at = LINEAR_LEVEL * depth, end = at + childEntries(tMin, at, false);
        sortByEntry(at, end);
        for (int k = at; k < end && entry[k] <= best; k++) {
            if (entered >= LEVEL_BUDGET) {
                entered = LEVEL_BUDGET + 1;
                return;
            }
            enterLevel(child[k]);
            nearestInLevel(tMin, base);
            leaveLevel();
        }
    }

    /**
     * The current level's child instances whose balls the ray may pass through within
     * (tMin, best), in child order, with where it enters each ball ({@link #childBallEntry}'s
     * test, written out: this loop is most of a deep nested scene's work), or with
     * {@code chords} that entry minus where it leaves the ball (the chord's length, negated),
     * into candidateEntry and candidateChild from {@code at} on; returns how many.
     */
    private int childEntries(double tMin, int at, boolean chords) {
        final double[] entry = candidateEntry, b = g.childBall;
        final int[] child = candidateChild;
        final double ox = this.ox, oy = this.oy, oz = this.oz, dx = this.dx, dy = this.dy, dz = this.dz, dd = this.dd;
        int n = 0;
        for (int c = 0, children = g.childCount; c < children; c++) {
            double fx = ox - b[4 * c], fy = oy - b[4 * c + 1], fz = oz - b[4 * c + 2], r2 = b[4 * c + 3];
            double cx = fy * dz - fz * dy, cy = fz * dx - fx * dz, cz = fx * dy - fy * dx;
            double ddr2 = dd * r2, disc = ddr2 - (cx * cx + cy * cy + cz * cz);
            if (disc < -1e-9 * ddr2) continue;
            double fd = fx * dx + fy * dy + fz * dz, root = Math.sqrt(Math.max(disc, 0));
            double slack = 1e-9 * (Math.abs(fd) + root) + 1e-9 * Math.sqrt(ddr2);
            if (!(-fd + root + slack >= tMin * dd && -fd - root - slack <= best * dd)) continue;
            double e = Math.max(tMin, (-fd - root - slack) / dd);
            entry[at + n] = chords ? e - (-fd + root + slack) / dd : e;
            child[at + n++] = c;
        }
        return n;
    }

    /** Back to the level above, with its ray as it was. */
    private void leaveLevel() {
        depth--;
        final double[] s = savedRay;
        int o = SAVED * depth;
        ox = s[o]; oy = s[o + 1]; oz = s[o + 2]; dx = s[o + 3]; dy = s[o + 4]; dz = s[o + 5]; dd = s[o + 6];
        ix = s[o + 7]; iy = s[o + 8]; iz = s[o + 9]; okx = s[o + 10]; oky = s[o + 11]; okz = s[o + 12];
        shx = s[o + 13]; shy = s[o + 14]; shz = s[o + 15];
        final int[] u = savedSetUp;
        int q = 6 * depth;
        nearSigns = u[q]; kx = u[q + 1]; ky = u[q + 2]; kz = u[q + 3];
        boxReady = (u[q + 4] & 1) != 0;
        shearReady = (u[q + 4] & 2) != 0;
        g = savedLevel[depth];
        top = depth == 0 ? worldTop : levelTop[g.levelId];
    }

    /** Records where a hit just found lies: its depth and, below the world, the path and level. */
    private void recordLevel() {
        out.depth = depth;
        if (searching) { // the path from the search's first level to the node the current child was entered from
            for (int n = searchNode; nodeDepth[n] > searchDepth; n = nodeParent[n]) path[nodeDepth[n] - 1] = nodeChild[n];
        }
        if (depth > 0) {
            if (out.path.length < depth) out.path = new int[path.length];
            System.arraycopy(path, 0, out.path, 0, depth);
            out.level = g;
        }
    }

    /**
     * From now on, queries skip sphere {@code i} (−1: none). For rays that leave the outside
     * of sphere i, which cannot meet it again at t > 0 (a convex surface), so testing it is
     * wasted work.
     */
    public void ignoreSphere(int i) { ignoredSphere = i; }

    /** Finds the nearest hit in (tMin, tMax); fills {@code hit} and returns true if there is one. */
    public boolean nearest(double ox, double oy, double oz, double dx, double dy, double dz,
            double tMin, double tMax, Hit hit) {
        begin(ox, oy, oz, dx, dy, dz);
        // Planes first: the nearest one bounds the search of the levels, which then skips
        // whatever lies beyond it (the floor under a scene hides half of it from most rays).
        // A surface at the plane's very t still wins, as when the planes came last (searched
        // up to nextUp(t), and taken over a plane only when strictly nearer).
        double planeT = tMax;
        int plane = -1;
        for (int i = 0; i < g.planeCount; i++) {
            double t = plane(i, tMin, planeT);
            if (t < planeT) {
                planeT = t;
                plane = i;
            }
        }
        best = plane < 0 ? tMax : Math.nextUp(planeT);
        found = false;
        out = hit;
        entered = 0;
        freeStartAgain = true;
        nearestInLevel(tMin, 0);
        if (!found && plane >= 0) {
            hit.t = planeT;
            hit.kind = Hit.PLANE;
            hit.index = plane;
            hit.depth = 0;
            found = true;
        }
        out = null;
        if (entered > LEVEL_BUDGET) abandoned++;
        if (found && hit.depth > 0) world.completeNested(hit);
        return found;
    }

    /** The nearest search over the current level (the world or a nested one), its stack above {@code base}. */
    private void nearestInLevel(double tMin, int base) {
        final BvhTree b = top;
        if (b == null) {
            if (g.childCount > 0 && g.childCount <= LINEAR_LEVEL) {
                nearestInSmallLevel(tMin, base);
                return;
            }
            for (int i = 0, n = g.boundedCount(); i < n; i++) nearestPrimitive(i, tMin, base);
        } else if (b.nodeCount > 0 && rootEntry(b, tMin, best) <= best) {
            if (b.rootCount > 0) {
                nearestInTopLeaf(0, b.rootCount, tMin, base);
            } else {
                nearestInTop(tMin, base);
            }
        }
    }

    // The nearest searches below visit the leaves in the order of a depth-first walk that
    // takes the child nearer the ray's origin (by the sign of d on the split axis) first, and
    // skip a subtree whose box the ray enters beyond the nearest hit so far. Both children's
    // boxes are tested when their parent is visited; a deferred child keeps its entry
    // distance on the stack and is skipped when popped if the nearest hit has come closer.
    // Which hit wins between equal t is decided by that order alone.

    private void nearestInTop(double tMin, int base) {
        final BvhTree b = top;
        final int[] n = b.nodes;
        int sp = base, node = 0;
        while (true) {
            int o = node << 4;
            int info = n[o + 14];
            int near = (nearSigns >>> (info & 3)) & 1; // the child nearer the ray's origin first
            double e0 = boxEntry(n, o + 6 * near, tMin, best), e1 = boxEntry(n, o + 6 - 6 * near, tMin, best);
            int next = -1;
            if (e0 <= best) {
                int count = near == 0 ? info >>> 2 : n[o + 15], ref = n[o + 12 + near];
                if (count > 0) nearestInTopLeaf(ref, count, tMin, sp);
                else next = ref;
            }
            if (e1 <= best) {
                int count = near == 0 ? n[o + 15] : info >>> 2, ref = n[o + 13 - near];
                if (next >= 0) {
                    push(sp++, ref, count, e1);
                } else if (count > 0) {
                    nearestInTopLeaf(ref, count, tMin, sp);
                } else {
                    next = ref;
                }
            }
            while (next < 0) {
                if (sp == base) return;
                sp--;
                if (!(stackEntry[sp] <= best)) continue;
                if (stackCount[sp] > 0) nearestInTopLeaf(stackNode[sp], stackCount[sp], tMin, sp);
                else next = stackNode[sp];
            }
            node = next;
        }
    }

    private void nearestInTopLeaf(int first, int count, double tMin, int sp) {
        for (int k = first, end = first + count; k < end; k++) nearestPrimitive(top.primitives[k], tMin, sp);
    }

    private void push(int sp, int node, int count, double entry) {
        stackNode[sp] = node;
        stackCount[sp] = count;
        stackEntry[sp] = entry;
    }

    private void nearestPrimitive(int p, double tMin, int sp) {
        if (p < g.sphereCount) {
            if (p == ignoredSphere && depth == 0) return;
            double t = sphere(p, tMin, best);
            if (t < best) {
                best = t;
                out.t = t;
                out.kind = Hit.SPHERE;
                out.index = p;
                out.inside = farRoot;
                found = true;
                recordLevel();
            }
        } else if ((p -= g.sphereCount) < g.instanceCount) {
            nearestInInstance(p, tMin, sp);
        } else if (entered >= LEVEL_BUDGET) {
            entered = LEVEL_BUDGET + 1; // gave up: counted once the query ends
        } else if (meetsChildBall(p -= g.instanceCount, tMin, best)) {
            enterLevel(p);
            nearestInLevel(tMin, sp);
            leaveLevel();
        }
    }

    /** The nearest search over one instance's mesh, its stack above {@code base}. */
    private void nearestInInstance(int inst, double tMin, int base) {
        boolean moved = !g.instanceIdentity[inst];
        if (moved) enterInstance(inst);
        int meshIndex = g.instanceMesh[inst];
        Mesh mesh = g.meshes[meshIndex];
        BvhTree b = meshBvh[meshIndex];
        if (b == null) {
            if (!shearReady) shearSetUp();
            for (int i = 0; i < mesh.count; i++) nearestTriangle(mesh, inst, i, tMin);
        } else if (b.nodeCount > 0 && rootEntry(b, tMin, best) <= best) {
            if (!shearReady) shearSetUp();
            if (b.rootCount > 0) nearestInMeshLeaf(b, mesh, inst, 0, b.rootCount, tMin);
            else nearestInMesh(b, mesh, inst, tMin, base);
        }
        if (moved) leaveInstance();
    }

    private void nearestInMesh(BvhTree b, Mesh mesh, int inst, double tMin, int base) {
        final int[] n = b.nodes;
        int sp = base, node = 0;
        while (true) {
            int o = node << 4;
            int info = n[o + 14];
            int near = (nearSigns >>> (info & 3)) & 1; // the child nearer the ray's origin first
            double e0 = boxEntry(n, o + 6 * near, tMin, best), e1 = boxEntry(n, o + 6 - 6 * near, tMin, best);
            int next = -1;
            if (e0 <= best) {
                int count = near == 0 ? info >>> 2 : n[o + 15], ref = n[o + 12 + near];
                if (count > 0) nearestInMeshLeaf(b, mesh, inst, ref, count, tMin);
                else next = ref;
            }
            if (e1 <= best) {
                int count = near == 0 ? n[o + 15] : info >>> 2, ref = n[o + 13 - near];
                if (next >= 0) {
                    push(sp++, ref, count, e1);
                } else if (count > 0) {
                    nearestInMeshLeaf(b, mesh, inst, ref, count, tMin);
                } else {
                    next = ref;
                }
            }
            while (next < 0) {
                if (sp == base) return;
                sp--;
                if (!(stackEntry[sp] <= best)) continue;
                if (stackCount[sp] > 0) nearestInMeshLeaf(b, mesh, inst, stackNode[sp], stackCount[sp], tMin);
                else next = stackNode[sp];
            }
            node = next;
        }
    }

    private void nearestInMeshLeaf(BvhTree b, Mesh mesh, int inst, int first, int count, double tMin) {
        for (int k = first, end = first + count; k < end; k++) nearestTriangle(mesh, inst, k, tMin);
    }

    private void nearestTriangle(Mesh mesh, int inst, int i, double tMin) {
        double t = triangle(mesh, i, tMin, best);
        if (t < best) {
            best = t;
            out.t = t;
            out.kind = Hit.TRIANGLE;
            out.instance = inst;
            out.index = i;
            out.wa = ua;
            out.wb = ub;
            out.wc = uc;
            found = true;
            recordLevel();
        }
    }

    /** Whether any surface lies at t in (tMin, tMax) along the ray. */
    public boolean occluded(double ox, double oy, double oz, double dx, double dy, double dz,
            double tMin, double tMax) {
        begin(ox, oy, oz, dx, dy, dz);
        for (int i = 0; i < g.planeCount; i++) if (plane(i, tMin, tMax) < tMax) return true;
        entered = 0;
        boolean occluded = search(tMin, tMax, 0);
        if (entered > LEVEL_BUDGET) abandoned++;
        return occluded;
    }

    /**
     * Queries so far that gave up after {@link #LEVEL_BUDGET} child instances: they kept the
     * nearest hit (or the occluder) found by then. None in a scene whose copies a ray can
     * tell apart; the renderer says so where there are any.
     */
    public long abandonedQueries() { return abandoned; }

    /** The search for any occluder of the current ray in (tMin, tMax) in the current level, planes aside, its stack above base. */
    private boolean search(double tMin, double tMax, int base) {
        if (top == null) {
            if (g.childCount > 0 && g.childCount <= LINEAR_LEVEL) return occludedInSmallLevel(tMin, tMax, base);
            for (int i = 0, n = g.boundedCount(); i < n; i++) if (occludedBy(i, tMin, tMax, base)) return true;
            return false;
        }
        if (top.nodeCount == 0 || tMax < Double.POSITIVE_INFINITY && segmentMisses(top.rootBox, tMin, tMax)
                || !(rootEntry(top, tMin, tMax) <= tMax)) return false;
        if (top.rootCount > 0) return occludedInTopLeaf(0, top.rootCount, tMin, tMax, base);
        // any hit will do, so no order: the left child first
        final int[] n = top.nodes;
        int sp = base, node = 0;
        while (true) {
            int o = node << 4;
            int next = -1;
            if (boxEntry(n, o, tMin, tMax) <= tMax) {
                int count = n[o + 14] >>> 2, ref = n[o + 12];
                if (count == 0) next = ref;
                else if (occludedInTopLeaf(ref, count, tMin, tMax, sp)) return true;
            }
            if (boxEntry(n, o + 6, tMin, tMax) <= tMax) {
                int count = n[o + 15], ref = n[o + 13];
                if (next >= 0) push(sp++, ref, count, 0);
                else if (count == 0) next = ref;
                else if (occludedInTopLeaf(ref, count, tMin, tMax, sp)) return true;
            }
            while (next < 0) {
                if (sp == base) return false;
                sp--;
                if (stackCount[sp] == 0) next = stackNode[sp];
                else if (occludedInTopLeaf(stackNode[sp], stackCount[sp], tMin, tMax, sp)) return true;
            }
            node = next;
        }
    }

    /**
     * {@link #search} in a level without a tree that places at most {@link #LINEAR_LEVEL}
     * child instances: its spheres and meshes, then the children whose balls the segment
     * meets, the longest chord through its ball first. Any occluder ends the search, and a
     * ray that crosses a ball near its middle is the likeliest to meet what is inside: in
     * the 24-deep cloud of `rt generate nested 24 10 sphere` at 512², the occluded shadow
     * rays entered 1.39 M child instances this way, 2.17 M nearest ball first and 2.40 M in
     * the order the children are placed. The answer does not depend on the order.
     */
    private boolean occludedInSmallLevel(double tMin, double tMax, int base) {
        for (int i = 0, first = g.sphereCount + g.instanceCount; i < first; i++) if (occludedBy(i, tMin, tMax, base)) return true;
        best = tMax; // childEntries' bound
        final int at = LINEAR_LEVEL * depth, end = at + childEntries(tMin, at, true);
        sortByEntry(at, end);
        for (int k = at; k < end; k++) {
            if (entered >= LEVEL_BUDGET) {
                entered = LEVEL_BUDGET + 1; // gave up: counted once the query ends
                return false;
            }
            enterLevel(candidateChild[k]);
            boolean hit = search(tMin, tMax, base);
            leaveLevel();
            if (hit) return true;
        }
        return false;
    }

    private boolean occludedInTopLeaf(int first, int count, double tMin, double tMax, int sp) {
        for (int k = first, end = first + count; k < end; k++) if (occludedBy(top.primitives[k], tMin, tMax, sp)) return true;
        return false;
    }

    private boolean occludedBy(int p, double tMin, double tMax, int sp) {
        if (p < g.sphereCount) return (p != ignoredSphere || depth != 0) && sphere(p, tMin, tMax) < tMax;
        int inst = p - g.sphereCount;
        if (inst >= g.instanceCount) {
            int c = inst - g.instanceCount;
            if (entered >= LEVEL_BUDGET) {
                entered = LEVEL_BUDGET + 1; // gave up: counted once the query ends
                return false;
            }
            if (!meetsChildBall(c, tMin, tMax)) return false;
            enterLevel(c);
            boolean hit = search(tMin, tMax, sp);
            leaveLevel();
            return hit;
        }
        boolean moved = !g.instanceIdentity[inst];
        if (moved) enterInstance(inst);
        boolean hit = occludedInMesh(g.instanceMesh[inst], tMin, tMax, sp);
        if (moved) leaveInstance();
        return hit;
    }

    private boolean occludedInMesh(int meshIndex, double tMin, double tMax, int base) {
        Mesh mesh = g.meshes[meshIndex];
        BvhTree b = meshBvh[meshIndex];
        if (b == null) {
            if (!shearReady) shearSetUp();
            for (int i = 0; i < mesh.count; i++) if (triangle(mesh, i, tMin, tMax) < tMax) return true;
            return false;
        }
        if (b.nodeCount == 0 || tMax < Double.POSITIVE_INFINITY && segmentMisses(b.rootBox, tMin, tMax)
                || !(rootEntry(b, tMin, tMax) <= tMax)) return false;
        if (!shearReady) shearSetUp();
        if (b.rootCount > 0) return occludedInMeshLeaf(b, mesh, 0, b.rootCount, tMin, tMax);
        final int[] n = b.nodes;
        int sp = base, node = 0;
        while (true) {
            int o = node << 4;
            int next = -1;
            if (boxEntry(n, o, tMin, tMax) <= tMax) {
                int count = n[o + 14] >>> 2, ref = n[o + 12];
                if (count == 0) next = ref;
                else if (occludedInMeshLeaf(b, mesh, ref, count, tMin, tMax)) return true;
            }
            if (boxEntry(n, o + 6, tMin, tMax) <= tMax) {
                int count = n[o + 15], ref = n[o + 13];
                if (next >= 0) push(sp++, ref, count, 0);
                else if (count == 0) next = ref;
                else if (occludedInMeshLeaf(b, mesh, ref, count, tMin, tMax)) return true;
            }
            while (next < 0) {
                if (sp == base) return false;
                sp--;
                if (stackCount[sp] == 0) next = stackNode[sp];
                else if (occludedInMeshLeaf(b, mesh, stackNode[sp], stackCount[sp], tMin, tMax)) return true;
            }
            node = next;
        }
    }

    private boolean occludedInMeshLeaf(BvhTree b, Mesh mesh, int first, int count, double tMin, double tMax) {
        for (int k = first, end = first + count; k < end; k++) if (triangle(mesh, k, tMin, tMax) < tMax) return true;
        return false;
    }

    /**
     * Whether the segment o + t·d, t in [tMin, tMax] (tMax finite), lies outside box b[0..5]
     * on some axis by a clear margin, found without the slab test's reciprocals: then the slab
     * test fails too. Per axis the segment spans [o + tMin·d, o + tMax·d] (either order); the
     * margin, 1e-9 of the coordinates' magnitude, is millions of times the few ulps by which
     * those ends and the slab test's distances (b − o)·(1/d) can be off. An axis where d is 0
     * is outside exactly where the slab test's ±∞ distances say so; NaN never culls.
     */
    private boolean segmentMisses(float[] b, double tMin, double tMax) {
        // one axis after the other, written out: C1 would call a helper per axis
        double lo = b[0], hi = b[3], a = ox + tMin * dx, e = ox + tMax * dx;
        double slack = 1e-9 * (Math.abs(ox) + Math.abs(e) + Math.abs(lo) + Math.abs(hi));
        if (a < lo - slack && e < lo - slack || a > hi + slack && e > hi + slack) return true;
        lo = b[1];
        hi = b[4];
        a = oy + tMin * dy;
        e = oy + tMax * dy;
        slack = 1e-9 * (Math.abs(oy) + Math.abs(e) + Math.abs(lo) + Math.abs(hi));
        if (a < lo - slack && e < lo - slack || a > hi + slack && e > hi + slack) return true;
        lo = b[2];
        hi = b[5];
        a = oz + tMin * dz;
        e = oz + tMax * dz;
        slack = 1e-9 * (Math.abs(oz) + Math.abs(e) + Math.abs(lo) + Math.abs(hi));
        return a < lo - slack && e < lo - slack || a > hi + slack && e > hi + slack;
    }

    /** {@link #boxEntry} for a tree's root box, making the ray's box set-up first if it has none yet. */
    private double rootEntry(BvhTree b, double tMin, double tMax) {
        if (!boxReady) boxSetUp();
        return boxEntry(b.rootBox, 0, tMin, tMax);
    }

    /**
     * Slab test of the box at b[o..o+5] (min x y z, max x y z, as float bits): the distance
     * at which the ray enters it within (tMin, tMax), or NaN if it misses it. A NaN from
     * 0·∞ (a ray in a slab's plane) fails both comparisons and is ignored.
     */
    double boxEntry(int[] b, int o, double tMin, double tMax) {
        double t0 = (Float.intBitsToFloat(b[o]) - ox) * ix, t1 = (Float.intBitsToFloat(b[o + 3]) - ox) * ix;
        if (t0 > t1) { double s = t0; t0 = t1; t1 = s; }
        t1 *= BOX_ROBUST;
        if (t0 > tMin) tMin = t0;
        if (t1 < tMax) tMax = t1;
        t0 = (Float.intBitsToFloat(b[o + 1]) - oy) * iy;
        t1 = (Float.intBitsToFloat(b[o + 4]) - oy) * iy;
        if (t0 > t1) { double s = t0; t0 = t1; t1 = s; }
        t1 *= BOX_ROBUST;
        if (t0 > tMin) tMin = t0;
        if (t1 < tMax) tMax = t1;
        t0 = (Float.intBitsToFloat(b[o + 2]) - oz) * iz;
        t1 = (Float.intBitsToFloat(b[o + 5]) - oz) * iz;
        if (t0 > t1) { double s = t0; t0 = t1; t1 = s; }
        t1 *= BOX_ROBUST;
        if (t0 > tMin) tMin = t0;
        if (t1 < tMax) tMax = t1;
        return tMin <= tMax ? tMin : Double.NaN;
    }

    /** {@link #boxEntry(int[], int, double, double)} for a box of plain floats. */
    double boxEntry(float[] b, int o, double tMin, double tMax) {
        double t0 = (b[o] - ox) * ix, t1 = (b[o + 3] - ox) * ix;
        if (t0 > t1) { double s = t0; t0 = t1; t1 = s; }
        t1 *= BOX_ROBUST;
        if (t0 > tMin) tMin = t0;
        if (t1 < tMax) tMax = t1;
        t0 = (b[o + 1] - oy) * iy;
        t1 = (b[o + 4] - oy) * iy;
        if (t0 > t1) { double s = t0; t0 = t1; t1 = s; }
        t1 *= BOX_ROBUST;
        if (t0 > tMin) tMin = t0;
        if (t1 < tMax) tMax = t1;
        t0 = (b[o + 2] - oz) * iz;
        t1 = (b[o + 5] - oz) * iz;
        if (t0 > t1) { double s = t0; t0 = t1; t1 = s; }
        t1 *= BOX_ROBUST;
        if (t0 > tMin) tMin = t0;
        if (t1 < tMax) tMax = t1;
        return tMin <= tMax ? tMin : Double.NaN;
    }
    /**
     * Ray against sphere i, in the space where it is the unit sphere at the origin. With
     * f the origin there and u the unit direction, the roots of s² + 2(f·u)s + (f·f − 1) = 0
     * are found without cancellation (Haines et al., Ray Tracing Gems ch. 7): the
     * discriminant as 1 − ‖f − (f·u)u‖², the far root by the sign-matched sum, the near root
     * as c/q, and a discriminant within rounding of 0 taken as a tangent hit. Returns t, or +∞ if no root lies in (tMin, tMax).
     */
    double sphere(int i, double tMin, double tMax) {
        final double[] w = g.sphereBall;
        final double r2 = w[4 * i + 3];
        if (r2 > 0) {
            // a round sphere: the cheap rejections below in world space (the same tests
            // scaled by r⁴), without taking the ray into the sphere's space first
            double cx = ox - w[4 * i], cy = oy - w[4 * i + 1], cz = oz - w[4 * i + 2];
            double b = cx * dx + cy * dy + cz * dz, oc2 = cx * cx + cy * cy + cz * cz, cc = oc2 - r2;
            if (b * b - dd * cc < -1e-9 * (b * b + dd * (oc2 + r2))) return Double.POSITIVE_INFINITY;
            if (b > 0 && cc > 1e-9 * oc2 && tMin >= 0) return Double.POSITIVE_INFINITY;
        }
        return sphereRoots(i, r2, tMin, tMax);
    }

    // Split from sphere() so that the rejection above, which ends most sphere tests (92 % of
    // 3s-with-checks'), is small enough (under C2's 325 bytes for hot calls) to be inlined
    // where spheres are tested: the call is made only where a root may lie.

    /** The rest of {@link #sphere}: the robust roots, in the unit sphere's space. */
    private double sphereRoots(int i, double r2, double tMin, double tMax) {
        final double[] a = g.sphereToUnit;
        int o = 12 * i;
        double fx = a[o] * ox + a[o + 1] * oy + a[o + 2] * oz + a[o + 3];
        double fy = a[o + 4] * ox + a[o + 5] * oy + a[o + 6] * oz + a[o + 7];
        double fz = a[o + 8] * ox + a[o + 9] * oy + a[o + 10] * oz + a[o + 11];
        double gx = a[o] * dx + a[o + 1] * dy + a[o + 2] * dz;
        double gy = a[o + 4] * dx + a[o + 5] * dy + a[o + 6] * dz;
        double gz = a[o + 8] * dx + a[o + 9] * dy + a[o + 10] * dz;
        // Cheap rejections before the robust roots, each far outside their rounding: the
        // classic discriminant (f·g)² − (g·g)(f·f − 1) clearly negative (a miss; the robust
        // test below decides every case within 1e-9 of tangent), or the origin clearly
        // outside and moving away (both roots negative, and tMin ≥ 0).
        double gg = gx * gx + gy * gy + gz * gz, fg = fx * gx + fy * gy + fz * gz, f2 = fx * fx + fy * fy + fz * fz;
        double c2 = f2 - 1;
        if (!(r2 > 0)) {
            if (fg * fg - gg * c2 < -1e-9 * (fg * fg + gg * (f2 + 1))) return Double.POSITIVE_INFINITY;
            if (fg > 0 && c2 > 1e-9 * f2 && tMin >= 0) return Double.POSITIVE_INFINITY;
        }
        double len = Math.sqrt(gx * gx + gy * gy + gz * gz);
        double ux = gx / len, uy = gy / len, uz = gz / len;
        double b = fx * ux + fy * uy + fz * uz;
        double px = fx - b * ux, py = fy - b * uy, pz = fz - b * uz;
        double disc = 1 - (px * px + py * py + pz * pz);
        double ff = fx * fx + fy * fy + fz * fz;
        if (!(disc >= 0)) {
            // A tangent ray (discriminant exactly 0, which counts as a hit) computes as a few
            // ulps either side of 0: the error of ‖f − (f·u)u‖² is about 2ε‖f‖.
            if (!(disc >= -0x1p-50 * (1 + Math.sqrt(ff)))) return Double.POSITIVE_INFINITY;
            disc = 0;
        }
        double q = -(b + Math.copySign(Math.sqrt(disc), b));
        double c = ff - 1;
        double r = q != 0 ? c / q : 0;
        // min/max rather than a compare-and-swap: which root is nearer depends on the ray, and
        // a branch the JIT saw go one way only in the first tiles costs a deoptimisation later
        double s0 = Math.min(q, r), s1 = Math.max(q, r);
        double t0 = s0 / len, t1 = s1 / len;
        if (t0 > tMin && t0 < tMax) {
            farRoot = false;
            return t0;
        }
        if (t1 > tMin && t1 < tMax) {
            farRoot = true;
            return t1;
        }
        return Double.POSITIVE_INFINITY;
    }

    /**
     * Watertight ray/triangle test (Woop, Benthin, Wald 2013): the triangle is sheared into
     * the ray's frame and the three edge functions are evaluated there; a point on an edge or
     * vertex shared by two triangles is inside at least one of them. The distance t is then
     * taken from the plane equation, t = (a − o)·n / (d·n), with n the facet normal scaled to
     * a largest component of ±1, rather than from the sheared coordinates: it is exact for
     * axis-aligned triangles and a few ulps closer in general, which matters where a shadow
     * ray's crossing lies right at the reference's 0.001 cut-off (the course's checkerboard).
     * Returns t (and sets the barycentrics) or +∞.
     */
    double triangle(Mesh mesh, int i, double tMin, double tMax) {
        final double[] p = mesh.positions;
        final int[] c = mesh.corners;
        final int kx = this.kx, ky = this.ky, kz = this.kz;
        final double ox = okx, oy = oky, oz = okz, sx = shx, sy = shy;
        int a = c[3 * i], b = c[3 * i + 1], e = c[3 * i + 2];
        double az = p[a + kz] - oz, bz = p[b + kz] - oz, cz = p[e + kz] - oz;
        double ax = p[a + kx] - ox - sx * az, ay = p[a + ky] - oy - sy * az;
        double bx = p[b + kx] - ox - sx * bz, by = p[b + ky] - oy - sy * bz;
        double cx = p[e + kx] - ox - sx * cz, cy = p[e + ky] - oy - sy * cz;
        double u = cx * by - cy * bx;
        double v = ax * cy - ay * cx;
        double w = bx * ay - by * ax;
        if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return Double.POSITIVE_INFINITY;
        return triangleDistance(p, a, b, e, u, v, w, az, bz, cz, tMin, tMax);
    }

    // Split from triangle() so that the edge test, which rejects most of the triangles a ray
    // is tested against, is small enough for the JIT to inline into the traversal loops.

    /** The rest of {@link #triangle}, once the ray is known to pass inside the edges (u, v, w). */
    private double triangleDistance(double[] p, int a, int b, int e, double u, double v, double w,
            double az, double bz, double cz, double tMin, double tMax) {
        double det = u + v + w;
        if (det == 0) return Double.POSITIVE_INFINITY;
        if (!inRange((u * az + v * bz + w * cz) * shz / det, tMin, tMax)) return Double.POSITIVE_INFINITY;
        double t = planeDistance(p, a, b, e);
        if (!(t > tMin && t < tMax)) return Double.POSITIVE_INFINITY;
        ua = u / det;
        ub = v / det;
        uc = w / det;
        return t;
    }

    /** A margin around the range for the sheared-space t, which is only a filter before the exact one. */
    private static boolean inRange(double t, double tMin, double tMax) {
        double slack = 1e-9 * Math.abs(t);
        return t > tMin - slack && t < tMax + slack;
    }

    /** t where the ray meets the plane of corners a, b, c (offsets into p): (a − o)·n / (d·n). */
    private double planeDistance(double[] p, int a, int b, int c) {
        double e1x = p[b] - p[a], e1y = p[b + 1] - p[a + 1], e1z = p[b + 2] - p[a + 2];
        double e2x = p[c] - p[a], e2y = p[c + 1] - p[a + 1], e2z = p[c + 2] - p[a + 2];
        double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
        double scale = 1 / Math.max(Math.abs(nx), Math.max(Math.abs(ny), Math.abs(nz)));
        nx *= scale;
        ny *= scale;
        nz *= scale;
        return ((p[a] - ox) * nx + (p[a + 1] - oy) * ny + (p[a + 2] - oz) * nz) / (dx * nx + dy * ny + dz * nz);
    }

    /**
     * Ray against plane i: t = (q − o)·n / (d·n); a ray parallel to the plane misses it. The
     * division is skipped where its operands already decide (for tMin ≥ 0): opposite signs
     * (t ≤ 0, a ray leaving the plane), or |num| below half of tMin·|d·n| (t is then below
     * tMin even after three roundings: the shadow rays of points on the plane itself), or
     * above twice tMax·|d·n|. The test's answer is the division's, bit for bit.
     */
    double plane(int i, double tMin, double tMax) {
        final double[] p = g.planes;
        int o = 6 * i;
        double dn = dx * p[o + 3] + dy * p[o + 4] + dz * p[o + 5];
        if (dn == 0) return Double.POSITIVE_INFINITY;
        double num = (p[o] - ox) * p[o + 3] + (p[o + 1] - oy) * p[o + 4] + (p[o + 2] - oz) * p[o + 5];
        if (tMin >= 0) { // decided without the division? (NaN operands are left to it, and miss there too)
            if (num > 0 ? dn < 0 : num < 0 ? dn > 0 : num == 0) return Double.POSITIVE_INFINITY; // t ≤ 0 (±0 for num ±0)
            double an = Math.abs(num), ad = Math.abs(dn);
            if (an < 0.5 * tMin * ad || an > 2 * tMax * ad) return Double.POSITIVE_INFINITY;
        }
        double t = num / dn;
        return t > tMin && t < tMax ? t : Double.POSITIVE_INFINITY;
    }
}
