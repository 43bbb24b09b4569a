package rt.render;

/**
 * How to render: image size, samples per pixel, mode and thread count.
 *
 * @param samples samples per pixel (1 = the spec's single ray through the pixel point)
 * @param threads worker threads; the output does not depend on it
 */
public record RenderOptions(int width, int height, int samples, Mode mode, int threads) {
    public RenderOptions {
        if (width < 1 || height < 1) throw new IllegalArgumentException("image size must be at least 1x1");
        if (samples < 1) throw new IllegalArgumentException("samples per pixel must be at least 1");
        if (threads < 1) throw new IllegalArgumentException("threads must be at least 1");
    }

    public static RenderOptions defaults() {
        return new RenderOptions(512, 512, 1, Mode.REFERENCE, Runtime.getRuntime().availableProcessors());
    }

    public RenderOptions withSize(int w, int h) { return new RenderOptions(w, h, samples, mode, threads); }
    public RenderOptions withSamples(int n) { return new RenderOptions(width, height, n, mode, threads); }
    public RenderOptions withMode(Mode m) { return new RenderOptions(width, height, samples, m, threads); }
    public RenderOptions withThreads(int n) { return new RenderOptions(width, height, samples, mode, n); }
}
