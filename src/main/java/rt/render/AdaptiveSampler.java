package rt.render;

import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.BooleanSupplier;
import rt.scene.Camera;

/**
 * Adaptive anti-aliasing: spends rays only where a pixel's colour is uncertain.
 *
 * <ol>
 *   <li>Pass 0 casts the reference ray through every pixel point (so a pixel that is never
 *       refined is exactly the 1-spp reference).
 *   <li>After a barrier over the whole image, a pixel still at 1 sample is refined if its
 *       contrast with its 8 neighbours' current estimates exceeds the threshold (a contrast
 *       test as in Mitchell 1987, "Generating antialiased images at low sampling densities",
 *       but on second differences, see {@link #contrast}); a refined pixel is refined again
 *       while the estimated error of its mean exceeds the threshold in some channel, or, at
 *       4 samples, while the contrast test still fails (4 samples that agree often all miss
 *       a thin feature). Every round is followed by a barrier, and the decisions are taken
 *       on one thread from the finished round's data, so the image does not depend on the
 *       thread count.
 *   <li>A pixel at level L has 4^L samples, one in each cell of a 2^L × 2^L grid over the
 *       pixel's unit square: going to level L+1 keeps each old sample and adds one jittered
 *       sample in each of the three empty sub-cells of its cell (the level-0 sample is the
 *       pixel point, the square's centre). The union is stratified at every level, as
 *       uniform {@code --spp 4^L} is. Levels stop at the largest 4^L ≤ the sample budget.
 * </ol>
 *
 * <p>As neighbours' estimates improve, the contrast test runs again on unrefined pixels,
 * so refinement spreads along an edge or a thin line that the pixel points missed in part.
 *
 * <p>Mirror chains: every sample is traced to within {@link Renderer.PixelSampler#SAMPLE_TOLERANCE}
 * of its exact colour (so the decisions above are taken on colours within 2.6·10⁻⁴ of a
 * level of exact), and the few pixels whose mean could still round either way are traced
 * again to {@link MirrorChain#RESOLUTION} at the end: the bytes are those of the samples'
 * chains followed to depth m.
 * Memory: about 90 bytes per pixel (sums, squares, spreads, level, work lists, the image).
 */
final class AdaptiveSampler {
    private static final double SAMPLE_TOLERANCE = Renderer.PixelSampler.SAMPLE_TOLERANCE;
    /** Pixels a worker takes at a time from a round's work list. */
    private static final int CHUNK = 64;
    /** Pixels a worker takes at a time in the passes that decide (and that write the bytes). */
    private static final int BLOCK = 4096;
    /** 4^−L, exact, for the levels a pixel can reach. */
    private static final double[] INVERSE_SAMPLES = new double[16];
    static {
        for (int l = 0; l < 16; l++) INVERSE_SAMPLES[l] = 1.0 / (1L << (2 * l));
    }

    private final Camera camera;
    private final int width, height, maxLevel, threads;
    private final double threshold;
    /**
     * Per pixel and channel: Σc and Σc² over its samples, and Σ of how much more the rest of
     * each sample's mirror chain could add, in 8-bit levels (c·255).
     */
    private final double[] sum, sumSq, spread;
    /** Per pixel: the level L (4^L samples taken). */
    private final byte[] level;
    private final SceneData data;
    /** Per worker, made by the worker's own thread on first use (see {@link #tracer}). */
    private final Tracer[] tracers;

    AdaptiveSampler(SceneData data, Camera camera, int width, int height, int maxSamples, double threshold, int threads) {
        this.camera = camera;
        this.width = width;
        this.height = height;
        this.threshold = threshold;
        int l = 0;
        while (l < 15 && (1L << (2 * (l + 1))) <= maxSamples) l++;
        this.maxLevel = l;
        int n = width * height;
        this.threads = Math.max(1, Math.min(threads, (n + CHUNK - 1) / CHUNK));
        sum = new double[3 * n];
        sumSq = new double[3 * n];
        spread = new double[3 * n];
        level = new byte[n];
        this.data = data;
        tracers = new Tracer[this.threads];
    }

    /** Renders the image, or returns null if {@code cancelled} turned true first. */
    Image render(BooleanSupplier cancelled) {
        int n = width * height;
        int[] work = new int[n], next = new int[n], stamp = new int[n];
        if (!runRound(null, n, cancelled)) return null;
        // round 1 asks every pixel; each later round, the neighbourhoods of the pixels the last one refined
        for (int round = 1, count; (count = nextRound(next, stamp, round, cancelled)) != 0; round++) {
            if (count < 0) return null;
            int[] t = work;
            work = next;
            next = t;
            if (!runRound(work, count, cancelled)) return null;
            markNeighbours(work, count, stamp, round + 1);
        }
        int[] rgb = new int[n];
        if (!finish(rgb, cancelled)) return null;
        return new Image(width, height, rgb);
    }

    /** Pixel p's 0xRRGGBB: the mean of its samples. */
    private int rgb(int p) {
        double inv = INVERSE_SAMPLES[level[p]];
        return (level(sum[3 * p] * inv) << 16) | (level(sum[3 * p + 1] * inv) << 8) | level(sum[3 * p + 2] * inv);
    }

    /**
     * After {@link #render}: pixel (x, y)'s final level and the measures the refinement
     * tests read, as they stand at the end (where no pixel below the top level wants more);
     * the standard error is NaN at level 0, where one sample has none.
     */
    PixelReplay.Adaptive decision(int x, int y) {
        int p = y * width + x;
        return new PixelReplay.Adaptive(level[p], maxLevel, contrast(x, y), level[p] == 0 ? Double.NaN : standardError(p), threshold);
    }

    /**
     * After {@link #render}: casts pixel (x, y)'s samples again with {@code tracer}, level by
     * level as the render cast them (the same positions, order, tolerances and sums, and the
     * second pass where the render made one), and returns the 0xRRGGBB the render wrote there.
     */
    int replay(int x, int y, Tracer tracer) {
        int p = y * width + x, top = level[p];
        double[] kept = {sum[3 * p], sum[3 * p + 1], sum[3 * p + 2], sumSq[3 * p], sumSq[3 * p + 1], sumSq[3 * p + 2]};
        for (int c = 0; c < 3; c++) sum[3 * p + c] = sumSq[3 * p + c] = spread[3 * p + c] = 0;
        level[p] = 0;
        Renderer.PixelSampler sampler = new Renderer.PixelSampler(camera, width, height, 1, tracer);
        double[] cell = new double[2];
        if (Tracer.PROBES) tracer.probePass(SAMPLE_TOLERANCE);
        firstSample(p, sampler);
        for (int l = 1; l <= top; l++) refine(p, sampler, cell);
        if (unsettled(p)) {
            if (Tracer.PROBES) tracer.probePass(MirrorChain.RESOLUTION);
            retrace(p, sampler, cell);
        }
        for (int c = 0; c < 3; c++) {
            if (sum[3 * p + c] != kept[c] || sumSq[3 * p + c] != kept[3 + c]) {
                throw new IllegalStateException("pixel (" + x + ", " + y + "): the replay's samples differ from the render's");
            }
        }
        return rgb(p);
    }

    /** The rays cast so far. */
    RayStats stats() {
        RayStats s = new RayStats(0, 0, 0);
        for (Tracer t : tracers) if (t != null) s = s.plus(new RayStats(t.primaryRays, t.shadowRays, t.reflectionRays, t.isect.abandonedQueries()));
        return s;
    }

    /** The mean of 255·c over the samples, per channel, as 8-bit levels rounded like {@link Image#level}. */
    private static int level(double levels) { return (int) (levels + 0.5); }

    /**
     * Stamps with {@code round} the 3×3 neighbourhood of each pixel the last round refined:
     * only those pixels can have changed their minds, so only they are asked in that round.
     */
    private void markNeighbours(int[] last, int count, int[] stamp, int round) {
        for (int k = 0; k < count; k++) {
            int p = last[k], x = p % width, y = p / width;
            for (int qy = Math.max(0, y - 1); qy <= Math.min(height - 1, y + 1); qy++) {
                for (int qx = Math.max(0, x - 1); qx <= Math.min(width - 1, x + 1); qx++) stamp[qy * width + qx] = round;
            }
        }
    }

    /**
     * Fills {@code next} with the pixels to refine in this round, in raster order, and returns
     * how many (−1 if cancelled): of the pixels stamped for the round (every pixel in round 1),
     * those that want their next level. The decisions read only the finished round's data, so
     * blocks of the image are decided in parallel, each into its own stretch of {@code next},
     * and the stretches are then moved together in block order.
     */
    private int nextRound(int[] next, int[] stamp, int round, BooleanSupplier cancelled) {
        int blocks = (width * height + BLOCK - 1) / BLOCK;
        int[] found = new int[blocks];
        if (!inBlocks(new Block() {
            @Override void run(int worker, int b, int from, int to) {
                int c = from;
                for (int p = from; p < to; p++) {
                    if ((round == 1 || stamp[p] == round) && wantsMore(p, p % width, p / width)) next[c++] = p;
                }
                found[b] = c - from;
            }
        }, cancelled)) return -1;
        int count = 0;
        for (int b = 0; b < blocks; b++) {
            System.arraycopy(next, b * BLOCK, next, count, found[b]);
            count += found[b];
        }
        return count;
    }

    /** Whether pixel p = (x, y) needs its next level. */
    private boolean wantsMore(int p, int x, int y) {
        int l = level[p];
        if (l >= maxLevel) return false;
        return l == 0 ? contrasted(p, x, y) : standardError(p) > threshold || (l == 1 && contrasted(p, x, y));
    }

    /**
     * Whether the {@link #contrast} of pixel p = (x, y) exceeds the threshold: the same test,
     * stopping at the first line that exceeds it, and for a pixel off the image's border without
     * the border checks (the one test every pixel takes after the first pass).
     */
    private boolean contrasted(int p, int x, int y) {
        if (x == 0 || y == 0 || x == width - 1 || y == height - 1) return contrast(x, y) > threshold;
        int w = width;
        return exceeds(p, p - 1, p + 1) || exceeds(p, p - w, p + w) || exceeds(p, p - w - 1, p + w + 1)
                || exceeds(p, p + w - 1, p - w + 1);
    }

    /** Whether |c_p − (c_a + c_b)/2| exceeds the threshold in some channel, as {@link #contrast} computes it. */
    private boolean exceeds(int p, int a, int b) {
        double ip = INVERSE_SAMPLES[level[p]], ia = INVERSE_SAMPLES[level[a]], ib = INVERSE_SAMPLES[level[b]];
        for (int c = 0; c < 3; c++) {
            if (Math.abs(sum[3 * p + c] * ip - (sum[3 * a + c] * ia + sum[3 * b + c] * ib) / 2) > threshold) return true;
        }
        return false;
    }

    /**
     * Contrast of pixel (x, y) in levels: the largest, over channels and the 4 lines through
     * it (row, column, diagonals), of |c − (c_a + c_b)/2|, the deviation from the straight
     * line through its two neighbours a, b (half the difference where one is off the image).
     * A second difference, so a smooth gradient does not count and a step or a line does.
     */
    private double contrast(int x, int y) {
        int p = y * width + x;
        double worst = 0;
        for (int d = 0; d < 4; d++) {
            int dx = d == 1 ? 0 : 1, dy = d == 0 ? 0 : d == 3 ? -1 : 1;
            int a = index(x - dx, y - dy), b = index(x + dx, y + dy);
            if (a < 0 && b < 0) continue;
            for (int c = 0; c < 3; c++) {
                double ca = a < 0 ? mean(b, c) : mean(a, c), cb = b < 0 ? ca : mean(b, c);
                worst = Math.max(worst, Math.abs(mean(p, c) - (ca + cb) / 2));
            }
        }
        return worst;
    }

    private int index(int x, int y) { return x < 0 || y < 0 || x >= width || y >= height ? -1 : y * width + x; }

    /** Σc·4^−L: the same double as Σc / 4^L (a power of two), without a division. */
    private double mean(int p, int c) { return sum[3 * p + c] * INVERSE_SAMPLES[level[p]]; }

    /**
     * Estimated error of the pixel's mean, in levels: the largest channel's iid standard error
     * √(s²/n) times n^(−1/4). Stratifying n samples over a pixel cut by an edge leaves about √n
     * of its cells straddling the edge, so the estimator's variance falls as n^(−3/2), not n^(−1)
     * (Mitchell 1996, "Consequences of stratified sampling in graphics").
     */
    private double standardError(int p) {
        double n = 1L << (2 * level[p]), worst = 0;
        for (int c = 0; c < 3; c++) {
            double s = sum[3 * p + c], variance = (sumSq[3 * p + c] - s * s / n) / (n - 1);
            worst = Math.max(worst, variance / n);
        }
        return Math.sqrt(Math.max(0, worst) / Math.sqrt(n));
    }

    /**
     * Takes every pixel of {@code work[0..count)} to its next level, or, with {@code work}
     * null (the first pass), casts the reference ray through every pixel point, exactly as
     * uniform 1 spp does; on the worker threads, false if cancelled. The first pass takes its
     * chunks in a scattered order, as the uniform renderer takes its tiles, so the code the
     * JIT compiles from the first rays' profile has seen hits, not only sky.
     */
    private boolean runRound(int[] work, int count, BooleanSupplier cancelled) {
        AtomicInteger next = new AtomicInteger();
        int chunks = (count + CHUNK - 1) / CHUNK, stride = work == null ? Renderer.scatterStride(chunks) : 1;
        Runnable[] jobs = new Runnable[Math.max(1, Math.min(threads, chunks))];
        for (int w = 0; w < jobs.length; w++) {
            int worker = w;
            jobs[w] = new Runnable() {
                @Override public void run() {
                    Renderer.PixelSampler sampler = sampler(worker);
                    double[] cell = new double[2];
                    for (int k; (k = next.getAndIncrement()) < chunks && !cancelled.getAsBoolean(); ) {
                        int from = (int) ((long) k * stride % chunks) * CHUNK, to = Math.min(count, from + CHUNK);
                        for (int i = from; i < to; i++) {
                            if (work == null) firstSample(i, sampler);
                            else refine(work[i], sampler, cell);
                        }
                    }
                }
            };
        }
        if (!Workers.run(jobs, "rt-adaptive-")) return false;
        return !cancelled.getAsBoolean();
    }

    /**
     * The last pass, over blocks in parallel: traces again the few pixels whose mean could
     * still round either way ({@link #retrace}), and writes every pixel's bytes.
     */
    private boolean finish(int[] rgb, BooleanSupplier cancelled) {
        return inBlocks(new Block() {
            @Override void run(int worker, int b, int from, int to) {
                double[] cell = new double[2];
                Renderer.PixelSampler sampler = null;
                for (int p = from; p < to; p++) {
                    if (unsettled(p)) retrace(p, sampler != null ? sampler : (sampler = sampler(worker)), cell);
                    rgb[p] = rgb(p);
                }
            }
        }, cancelled);
    }

    /**
     * A sampler on worker w's tracer. The tracer is made by the worker's thread the first
     * time, as the uniform renderer's are, so that the fields it writes for every ray lie
     * in that thread's allocation buffer, not in a cache line beside another worker's.
     */
    private Renderer.PixelSampler sampler(int w) {
        if (tracers[w] == null) tracers[w] = new Tracer(data);
        return new Renderer.PixelSampler(camera, width, height, 1, tracers[w]);
    }

    /** Work on the pixels [from, to) of block b, by worker {@code worker}, which alone uses {@code tracers[worker]}. */
    private abstract static class Block {
        abstract void run(int worker, int b, int from, int to);
    }

    /** Runs {@code task} over every block of {@link #BLOCK} pixels, the blocks handed out to the threads; false if cancelled. */
    private boolean inBlocks(Block task, BooleanSupplier cancelled) {
        int n = width * height, blocks = (n + BLOCK - 1) / BLOCK;
        AtomicInteger next = new AtomicInteger();
        Runnable[] jobs = new Runnable[Math.max(1, Math.min(threads, blocks))];
        for (int w = 0; w < jobs.length; w++) {
            int worker = w;
            jobs[w] = new Runnable() {
                @Override public void run() {
                    for (int b; (b = next.getAndIncrement()) < blocks && !cancelled.getAsBoolean(); ) {
                        task.run(worker, b, b * BLOCK, Math.min(n, (b + 1) * BLOCK));
                    }
                }
            };
        }
        if (!Workers.run(jobs, "rt-adaptive-")) return false;
        return !cancelled.getAsBoolean();
    }

    /** Whether pixel p's mean could round to another byte, given how much more its samples' mirror chains could add. */
    private boolean unsettled(int p) {
        double n = 1L << (2 * level[p]), margin = 255 * MirrorChain.RESOLUTION;
        for (int c = 0; c < 3; c++) {
            double mean = sum[3 * p + c] / n, more = spread[3 * p + c] / n;
            if (more > margin && level(mean - margin) != level(mean + more + margin)) return true;
        }
        return false;
    }

    /** Traces all of pixel p's samples again, in the order they were first taken, to the arithmetic's resolution. */
    private void retrace(int p, Renderer.PixelSampler sampler, double[] cell) {
        int x = p % width, y = p / width;
        for (int c = 0; c < 3; c++) sum[3 * p + c] = sumSq[3 * p + c] = spread[3 * p + c] = 0;
        add(p, sampler, x, y, MirrorChain.RESOLUTION);
        for (int l = 1; l <= level[p]; l++) {
            int side = 1 << l;
            for (int j = 0; j < side; j++) {
                for (int i = 0; i < side; i++) {
                    if (!samplePosition(x, y, l, i, j, cell)) add(p, sampler, x - 0.5 + cell[0], y - 0.5 + cell[1], MirrorChain.RESOLUTION);
                }
            }
        }
    }

    /** Casts pixel p's level-0 sample: the reference ray, exactly as uniform 1 spp casts it. */
    private void firstSample(int p, Renderer.PixelSampler sampler) {
        add(p, sampler, p % width, p / width, SAMPLE_TOLERANCE);
    }

    /** Adds the samples that take pixel p from its level L to L+1. */
    private void refine(int p, Renderer.PixelSampler sampler, double[] cell) {
        int x = p % width, y = p / width;
        int l = level[p] + 1, side = 1 << l;
        for (int j = 0; j < side; j++) {
            for (int i = 0; i < side; i++) {
                if (samplePosition(x, y, l, i, j, cell)) continue; // this sub-cell holds an older sample
                add(p, sampler, x - 0.5 + cell[0], y - 0.5 + cell[1], SAMPLE_TOLERANCE);
            }
        }
        level[p] = (byte) l;
    }

    private void add(int p, Renderer.PixelSampler sampler, double sx, double sy, double tolerance) {
        sampler.sample(sx, sy, tolerance);
        for (int c = 0; c < 3; c++) {
            double v = 255 * sampler.colour[c];
            sum[3 * p + c] += v;
            sumSq[3 * p + c] += v * v;
            spread[3 * p + c] += 255 * sampler.colour[3 + c];
        }
    }

    /**
     * The position in the pixel's unit square of the sample in cell (i, j) of the 2^l grid,
     * into {@code out}; true if that sample was inherited from level l − 1 (already cast).
     */
    static boolean samplePosition(int x, int y, int l, int i, int j, double[] out) {
        if (l == 0) {
            out[0] = out[1] = 0.5;
            return false;
        }
        samplePosition(x, y, l - 1, i >> 1, j >> 1, out);
        double side = 1 << l;
        if ((int) (out[0] * side) == i && (int) (out[1] * side) == j) return true;
        long h = Renderer.PixelSampler.mix(Renderer.PixelSampler.mix(((long) y << 32) ^ x) ^ ((long) l << 48) ^ ((long) j << 24) ^ i);
        out[0] = (i + (h >>> 40) * 0x1p-24) / side;
        out[1] = (j + ((h >>> 16) & 0xFFFFFF) * 0x1p-24) / side;
        return false;
    }
}
