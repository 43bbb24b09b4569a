package rt.render;

/**
 * How to render: image size, samples per pixel, mode, thread count and sampling strategy.
 *
 * @param samples samples per pixel (1 = the spec's single ray through the pixel point); with
 *     {@code adaptive} the most any pixel gets
 * @param threads worker threads; the output does not depend on it
 * @param adaptive refine only where the image needs it ({@link AdaptiveSampler}) instead of
 *     giving every pixel {@code samples} rays
 * @param threshold adaptive sampling's error threshold, in 8-bit levels
 */
public record RenderOptions(int width, int height, int samples, Mode mode, int threads, boolean adaptive, double threshold) {
    /** Adaptive sampling's default threshold: 2 of 255 levels. */
    public static final double DEFAULT_THRESHOLD = 2;

    public RenderOptions {
        if (width < 1 || height < 1) throw new IllegalArgumentException("image size must be at least 1x1");
        if (samples < 1) throw new IllegalArgumentException("samples per pixel must be at least 1");
        if (threads < 1) throw new IllegalArgumentException("threads must be at least 1");
        if (!(threshold >= 0)) throw new IllegalArgumentException("the adaptive threshold must be at least 0");
    }

    /** Uniform sampling. */
    public RenderOptions(int width, int height, int samples, Mode mode, int threads) {
        this(width, height, samples, mode, threads, false, DEFAULT_THRESHOLD);
    }

    public static RenderOptions defaults() {
        return new RenderOptions(512, 512, 1, Mode.REFERENCE, Runtime.getRuntime().availableProcessors());
    }

    public RenderOptions withSize(int w, int h) { return new RenderOptions(w, h, samples, mode, threads, adaptive, threshold); }
    public RenderOptions withSamples(int n) { return new RenderOptions(width, height, n, mode, threads, adaptive, threshold); }
    public RenderOptions withMode(Mode m) { return new RenderOptions(width, height, samples, m, threads, adaptive, threshold); }
    public RenderOptions withThreads(int n) { return new RenderOptions(width, height, samples, mode, n, adaptive, threshold); }
    /** Adaptive sampling with this threshold (8-bit levels), {@code samples} per pixel at most. */
    public RenderOptions withAdaptive(double t) { return new RenderOptions(width, height, samples, mode, threads, true, t); }
    public RenderOptions withUniform() { return new RenderOptions(width, height, samples, mode, threads, false, threshold); }
}
