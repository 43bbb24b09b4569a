package rt.render;

import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.BooleanSupplier;
import java.util.function.IntConsumer;
import rt.accel.SceneGeometry;
import rt.math.Vec3;
import rt.scene.Camera;
import rt.scene.Scene;

/**
 * Renders a scene: the image is cut into square tiles that worker threads take in turn; each
 * pixel depends only on the scene and its own coordinates, so the bytes are the same for
 * any number of threads.
 *
 * <p>Camera mapping (RTS-SPEC §2): image position (x, y) maps to the camera-frame point
 * (x/W − ½, −(H/W)(y/H − ½), −√3/2); one sample per pixel uses the integer pixel position
 * itself. With N samples they are stratified over the unit square centred there, each cell
 * jittered by a hash of (x, y, sample), and averaged with a box filter.
 */
public final class Renderer {
    /**
     * The hard bound on a mirror chain (RTS-SPEC §5). A chain is followed to depth m, or
     * until the rest of it cannot change an output byte ({@link MirrorChain}); one still open
     * after this many bounces stops here, as if m were this. Only a chain whose weight (the
     * product of its k_s) stays near 1 while it gathers almost no light gets here, such as
     * one between black perfect mirrors. In the view between two facing mirrors, the n-th
     * reflection of anything within their spacing of the axis lies within 1/(2n) rad of the
     * vanishing point: at n = 4096, under half a pixel of a picture 4096 pixels wide. And no
     * input, m = 10⁹ between facing mirrors included, makes a render take more than 4096
     * bounces per sample.
     */
    public static final long MAX_MIRROR_DEPTH = 4096;
    static final int TILE = 32;

    private final SceneData data;
    private final RenderOptions options;
    private volatile RayStats lastStats = new RayStats(0, 0, 0);

    public Renderer(Scene scene, RenderOptions options) { this(scene, options, true, false); }

    /** {@code skipWork = false}: the brute-force path that tests compare the skips against. */
    Renderer(Scene scene, RenderOptions options, boolean skipWork) { this(scene, options, skipWork, false); }

    private Renderer(Scene scene, RenderOptions options, boolean skipWork, boolean provenance) {
        this(scene, options, skipWork, provenance, SceneGeometry.FLATTEN_ALL, SceneGeometry.FLATTEN_SMALL);
    }

    /**
     * With the levels chosen as {@link SceneGeometry#of(Scene, long, long)} does (tests: the
     * same scene nested and flattened renders the same picture).
     */
    Renderer(Scene scene, RenderOptions options, boolean skipWork, boolean provenance, long flattenAll, long flattenSmall) {
        this.data = new SceneData(scene, options.mode(), skipWork, provenance, flattenAll, flattenSmall);
        this.options = options;
    }

    /**
     * A renderer for explaining pixels ({@link #replay}): it renders the same bytes, and its
     * {@link #geometry()} also records where each primitive came from.
     */
    public static Renderer explaining(Scene scene, RenderOptions options) {
        return new Renderer(scene, options, true, true);
    }

    /** The geometry as rendered; its {@link SceneGeometry#provenance()} is null unless {@link #explaining}. */
    public SceneGeometry geometry() { return data.geometry; }

    /**
     * Re-traces single pixels of a render with this camera, size and sample count (and this
     * renderer's sampling strategy), reporting every step of their shading to a probe.
     */
    public PixelReplay replay(Camera camera, int width, int height, int samples) {
        return new PixelReplay(data, options, camera, width, height, samples);
    }

    /** The system property that turns the shading probes on (see {@link #enableProbes}). */
    public static final String PROBES_PROPERTY = "rt.probes";

    /**
     * Makes this process able to explain pixels ({@link #replay}): the tracer's probe hooks
     * are compiled in. Call before the first render: a process that renders without it has
     * the hooks compiled out (it costs the render nothing) and cannot explain.
     */
    public static void enableProbes() { System.setProperty(PROBES_PROPERTY, "true"); }

    public RenderOptions options() { return options; }
    /** Spheres, placed triangles (every instance's copies, in every level) and planes; held at Long.MAX_VALUE. */
    public long primitiveCount() {
        SceneGeometry g = data.geometry;
        long n = g.placedSphereCount() + g.planeCount();
        n = n < 0 ? Long.MAX_VALUE : n + g.placedTriangleCount();
        return n < 0 ? Long.MAX_VALUE : n;
    }
    /** Triangles stored once per mesh, however often placed. */
    public long storedTriangleCount() { return data.geometry.storedTriangleCount(); }
    /** Mesh instances placed, in every copy of every level (held at Long.MAX_VALUE). */
    public long meshInstanceCount() { return data.geometry.placedMeshInstanceCount(); }
    /** Models kept as levels of their own (0 where the scene is flattened). */
    public int levelCount() { return data.geometry.levelCount(); }
    /** How deep those levels nest. */
    public int levelHeight() { return data.geometry.levelHeight(); }
    /** Level instances placed, counting every copy (held at Long.MAX_VALUE). */
    public long levelInstanceCount() { return data.geometry.placedLevelInstanceCount(); }
    public int bvhNodeCount() { return data.acceleration().nodeCount(); }
    /** The mesh BVHs' SAH cost (see {@link rt.accel.Bvh#meshSahCost}), for --stats. */
    public double bvhSahCost() { return data.acceleration().meshSahCost(); }
    public long bvhBuildNanos() { prepare(); return data.bvhBuildNanos(); }

    /**
     * Builds the BVHs now (the first render does it otherwise). Callers with a big scene can
     * drop their references to the {@link Scene} first: the renderer keeps none.
     */
    public void prepare() { data.acceleration(); }
    /** The number of tiles a render of this size has: the total that {@code tileDone} counts up to. */
    public static int tileCount(int width, int height) {
        return ((width + TILE - 1) / TILE) * ((height + TILE - 1) / TILE);
    }

    /** The rays cast by the last completed render. */
    public RayStats lastStats() { return lastStats; }

    public Image render(Camera camera) { return render(camera, options.width(), options.height(), options.samples(), NEVER, NO_PROGRESS); }

    // classes, not lambdas: the first lambda's bootstrap costs tens of ms at start-up
    private static final BooleanSupplier NEVER = new BooleanSupplier() {
        @Override public boolean getAsBoolean() { return false; }
    };
    private static final IntConsumer NO_PROGRESS = new IntConsumer() {
        @Override public void accept(int tiles) {}
    };

    /**
     * Renders with the given camera and size; returns null if {@code cancelled} turned true
     * first. {@code tileDone} is called (from worker threads) with the count of finished tiles.
     * The calling thread renders too, beside threads − 1 workers.
     */
    public Image render(Camera camera, int width, int height, int samples, BooleanSupplier cancelled, IntConsumer tileDone) {
        if (nothingToHit()) return black(width, height, samples, cancelled, tileDone);
        if (options.adaptive()) return renderAdaptive(camera, width, height, samples, cancelled);
        int[] rgb = new int[width * height];
        int tilesX = (width + TILE - 1) / TILE, tilesY = (height + TILE - 1) / TILE, tiles = tilesX * tilesY;
        int threads = Math.max(1, Math.min(options.threads(), tiles));
        TileQueue queue = new TileQueue(data, camera, width, height, samples, tilesX, tiles, rgb, cancelled, tileDone);
        Tracer[] tracers = new Tracer[threads];
        Runnable[] jobs = new Runnable[threads];
        for (int w = 0; w < threads; w++) jobs[w] = queue.job(tracers, w);
        data.acceleration(); // built once, before the threads start
        if (!Workers.run(jobs, "rt-render-")) return null;
        AtomicInteger done = queue.done;
        if (cancelled.getAsBoolean() && done.get() < tiles) return null;
        RayStats stats = new RayStats(0, 0, 0);
        for (Tracer t : tracers) stats = stats.plus(new RayStats(t.primaryRays, t.shadowRays, t.reflectionRays, t.isect.abandonedQueries()));
        lastStats = stats;
        return new Image(width, height, rgb);
    }

    /**
     * Whether the scene has nothing a ray can hit (no sphere, plane or placed triangle): then
     * every ray misses, and a miss is black (RTS-SPEC §3: no hit, no colour), so the picture is
     * known without casting a ray.
     */
    public boolean nothingToHit() {
        SceneGeometry g = data.geometry;
        return data.skipWork && g.placedSphereCount() == 0 && g.planeCount() == 0 && g.placedTriangleCount() == 0;
    }

    /**
     * The render of a scene with {@link #nothingToHit}: a black image, and the rays the render
     * would have counted (one per sample, each its pixel's only ray: with nothing to reflect or
     * shadow, no sample is retraced, and the adaptive sampler, every pixel equal to its
     * neighbours, refines none). WorkSkippingTest renders such scenes both ways.
     */
    private Image black(int width, int height, int samples, BooleanSupplier cancelled, IntConsumer tileDone) {
        if (cancelled.getAsBoolean()) return null;
        long pixels = (long) width * height;
        lastStats = new RayStats(options.adaptive() ? pixels : pixels * samples, 0, 0);
        if (!options.adaptive()) tileDone.accept(tileCount(width, height)); // as the tiles would have
        return new Image(width, height, new int[width * height]);
    }

    private Image renderAdaptive(Camera camera, int width, int height, int samples, BooleanSupplier cancelled) {
        AdaptiveSampler sampler = new AdaptiveSampler(data, camera, width, height, samples, options.threshold(), options.threads());
        Image image = sampler.render(cancelled);
        if (image != null) lastStats = sampler.stats();
        return image;
    }

    /** The tiles of one render, handed out to the threads that ask for work. */
    private static final class TileQueue {
        final SceneData data;
        final Camera camera;
        final int width, height, samples, tilesX, tiles, stride;
        final int[] rgb;
        final BooleanSupplier cancelled;
        final IntConsumer tileDone;
        final AtomicInteger next = new AtomicInteger(), done = new AtomicInteger();

        TileQueue(SceneData data, Camera camera, int width, int height, int samples, int tilesX, int tiles, int[] rgb,
                BooleanSupplier cancelled, IntConsumer tileDone) {
            this.data = data;
            this.camera = camera;
            this.width = width;
            this.height = height;
            this.samples = samples;
            this.tilesX = tilesX;
            this.tiles = tiles;
            this.stride = scatterStride(tiles);
            this.rgb = rgb;
            this.cancelled = cancelled;
            this.tileDone = tileDone;
        }

        /**
         * Worker w: makes its own tracer, so that its hot fields are allocated by (and lie
         * near) the thread that writes them, not beside another thread's.
         */
        Runnable job(Tracer[] tracers, int w) {
            return new Runnable() {
                @Override public void run() { work(tracers[w] = new Tracer(data)); }
            };
        }

        void work(Tracer tracer) {
            PixelSampler sampler = new PixelSampler(camera, width, height, samples, tracer);
            for (int k; (k = next.getAndIncrement()) < tiles && !cancelled.getAsBoolean(); ) {
                int tile = (int) ((long) k * stride % tiles);
                int x0 = (tile % tilesX) * TILE, y0 = (tile / tilesX) * TILE;
                for (int y = y0; y < Math.min(y0 + TILE, height); y++) {
                    // checked per row too, so an abandoned frame (the preview window) frees its
                    // core within a row even at high --spp; a cut tile is never counted as done
                    if (cancelled.getAsBoolean()) return;
                    for (int x = x0; x < Math.min(x0 + TILE, width); x++) rgb[y * width + x] = sampler.pixel(x, y);
                }
                tileDone.accept(done.incrementAndGet());
            }
        }
    }

    /**
     * Tiles are taken in the order k·stride mod tiles, a stride near tiles/φ and coprime with
     * it, so the first tiles rendered are spread over the whole image. The JIT compiles the
     * hot loops from the profile of the first few thousand rays; a profile taken from the
     * sky alone would omit the branches that hits take and cost a deoptimisation later.
     */
    static int scatterStride(int tiles) {
        int s = Math.max(1, (int) Math.round(tiles * 0.6180339887));
        while (gcd(s, tiles) != 1) s++;
        return s;
    }

    private static int gcd(int a, int b) { return b == 0 ? a : gcd(b, a % b); }

    /** Casts the rays of one pixel and averages them. */
    static final class PixelSampler {
        private final Tracer tracer;
        private final int width, height, samples, cols, rows;
        private final double ex, ey, ez, ux, uy, uz, vx, vy, vz, fx, fy, fz;
        /** A sample's colour, and (several samples) how much more the rest of its mirror chain could add. */
        final double[] colour = new double[6];
        /**
         * How close to exact each sample of a pixel of several is traced first: about what the
         * old cut-off (a chain's weight below 10⁻⁶) cost, and 2.6·10⁻⁴ of a level.
         */
        static final double SAMPLE_TOLERANCE = 1e-6;
        private final double firstTolerance;

        PixelSampler(Camera c, int width, int height, int samples, Tracer tracer) {
            this(c, width, height, samples, tracer, SAMPLE_TOLERANCE);
        }

        /** {@code firstTolerance}: instead of {@link #SAMPLE_TOLERANCE}, for tests of the second pass. */
        PixelSampler(Camera c, int width, int height, int samples, Tracer tracer, double firstTolerance) {
            this.firstTolerance = firstTolerance;
            this.tracer = tracer;
            this.width = width;
            this.height = height;
            this.samples = samples;
            int cols = (int) Math.sqrt(samples);
            while (samples % cols != 0) cols--; // the squarest grid of exactly N cells
            this.cols = samples / cols;
            this.rows = cols;
            Vec3 e = c.eye(), u = c.u(), v = c.v(), w = c.w();
            ex = e.x();
            ey = e.y();
            ez = e.z();
            ux = u.x();
            uy = u.y();
            uz = u.z();
            vx = v.x();
            vy = v.y();
            vz = v.z();
            // the −√3/2 w part of every ray direction
            fx = -Camera.FOCAL_DISTANCE * w.x();
            fy = -Camera.FOCAL_DISTANCE * w.y();
            fz = -Camera.FOCAL_DISTANCE * w.z();
        }

        /**
         * The pixel's colour. One sample: its mirror chain is followed until the rest cannot
         * change the bytes. Several: each sample's chain until its colour is within
         * {@link #SAMPLE_TOLERANCE} of exact; should the mean's bounds then straddle a
         * rounding boundary (a chance of about 255·10⁻⁶ per mirror pixel), the samples are
         * traced again to the arithmetic's {@link MirrorChain#RESOLUTION}. Either way the
         * bytes are those of the mirror chains followed to depth m.
         */
        int pixel(int x, int y) {
            if (samples == 1) {
                sample(x, y);
                return (Image.level(colour[0]) << 16) | (Image.level(colour[1]) << 8) | Image.level(colour[2]);
            }
            double r, g, b;
            for (double tolerance = firstTolerance; ; tolerance = MirrorChain.RESOLUTION) {
                if (Tracer.PROBES) tracer.probePass(tolerance);
                r = g = b = 0;
                double sr = 0, sg = 0, sb = 0; // how much more the chains' unfollowed rests could add
                for (int k = 0; k < samples; k++) {
                    long h = mix(((long) y << 32) ^ ((long) x << 12) ^ k);
                    double jx = (h >>> 40) * 0x1p-24, jy = ((h >>> 16) & 0xFFFFFF) * 0x1p-24;
                    sample(x - 0.5 + (k % cols + jx) / cols, y - 0.5 + (k / cols + jy) / rows, tolerance);
                    r += colour[0];
                    g += colour[1];
                    b += colour[2];
                    sr += colour[3];
                    sg += colour[4];
                    sb += colour[5];
                }
                if (tolerance == MirrorChain.RESOLUTION || MirrorChain.sameLevel(r / samples, (r + sr) / samples)
                        && MirrorChain.sameLevel(g / samples, (g + sg) / samples)
                        && MirrorChain.sameLevel(b / samples, (b + sb) / samples)) break;
            }
            return (Image.level(r / samples) << 16) | (Image.level(g / samples) << 8) | Image.level(b / samples);
        }

        /** The colour of the ray through image position (sx, sy) as a pixel's one sample, into {@link #colour}. */
        void sample(double sx, double sy) {
            if (Tracer.PROBES) tracer.probeSample(sx, sy);
            double px = sx / width - 0.5;
            double py = -((double) height / width) * (sy / height - 0.5);
            tracer.tracePrimary(ex, ey, ez,
                    px * ux + py * vx + fx, px * uy + py * vy + fy, px * uz + py * vz + fz, colour);
        }

        /**
         * The colour of the ray through image position (sx, sy) as one of several samples, into
         * colour[0..2], within {@code tolerance} of exact; colour[3..5] how much more it could be.
         */
        void sample(double sx, double sy, double tolerance) {
            if (Tracer.PROBES) tracer.probeSample(sx, sy);
            double px = sx / width - 0.5;
            double py = -((double) height / width) * (sy / height - 0.5);
            tracer.tracePrimary(ex, ey, ez,
                    px * ux + py * vx + fx, px * uy + py * vy + fy, px * uz + py * vz + fz, tolerance, colour);
        }

        /** SplitMix64's finaliser: a well-mixed deterministic hash. */
        static long mix(long z) {
            z = (z ^ (z >>> 30)) * 0xbf58476d1ce4e5b9L;
            z = (z ^ (z >>> 27)) * 0x94d049bb133111ebL;
            return z ^ (z >>> 31);
        }
    }
}
