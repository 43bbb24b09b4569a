package rt.render;

import rt.scene.Camera;

/**
 * Traces single pixels again exactly as a render with the same camera, size and sampling
 * traced them — the same sample positions, the same shading code through a
 * {@link ProbedTracer} — reporting each step to a {@link ShadingProbe}, and gives the byte
 * value the render wrote. With adaptive sampling the whole image is rendered once first
 * (a pixel's refinement depends on its neighbours'), then the pixel's samples are replayed.
 * Not thread-safe: one thread explains at a time.
 */
public final class PixelReplay {
    /**
     * How adaptive sampling treated a pixel: 4^level samples, at most 4^maxLevel; the contrast
     * with its neighbours and the estimated error of its mean (NaN with one sample), both in
     * 8-bit levels as they stand at the end of the render, and the threshold they are held to.
     */
    public record Adaptive(int level, int maxLevel, double contrast, double standardError, double threshold) {
        public int sampleCount() { return 1 << (2 * level); }
    }

    private final SceneData data;
    private final RenderOptions options;
    private final Camera camera;
    private final int width, height, samples;
    private AdaptiveSampler adaptive; // rendered on first use

    PixelReplay(SceneData data, RenderOptions options, Camera camera, int width, int height, int samples) {
        this.data = data;
        this.options = options;
        this.camera = camera;
        this.width = width;
        this.height = height;
        this.samples = samples;
    }

    public int width() { return width; }
    public int height() { return height; }
    /** Samples per pixel: uniform sampling's count, or adaptive sampling's most. */
    public int samples() { return samples; }
    public boolean adaptive() { return options.adaptive(); }

    /** Traces pixel (x, y), reporting to {@code probe}; returns the 0xRRGGBB a render writes there. */
    public int trace(int x, int y, ShadingProbe probe) {
        if (x < 0 || y < 0 || x >= width || y >= height) {
            throw new IllegalArgumentException("pixel (" + x + ", " + y + ") is outside the " + width + "x" + height + " image");
        }
        if (options.adaptive()) {
            AdaptiveSampler rendered = sampler(); // first, so that it renders before the probed tracer is loaded
            return rendered.replay(x, y, new ProbedTracer(data, probe));
        }
        return new Renderer.PixelSampler(camera, width, height, samples, new ProbedTracer(data, probe)).pixel(x, y);
    }

    /** With adaptive sampling, how it treated pixel (x, y); null with uniform sampling. */
    public Adaptive adaptiveDecision(int x, int y) {
        if (!options.adaptive()) return null;
        return sampler().decision(x, y);
    }

    private AdaptiveSampler sampler() {
        if (adaptive == null) {
            AdaptiveSampler a = new AdaptiveSampler(data, camera, width, height, samples, options.threshold(), options.threads());
            a.render(() -> false);
            adaptive = a;
        }
        return adaptive;
    }
}
