package rt.window;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import rt.render.Image;
import rt.render.Renderer;
import rt.scene.Camera;

/**
 * Renders the latest requested view in stages of rising quality — coarse blocks first, then
 * full resolution, then more samples per pixel — and hands each finished stage to a sink.
 * A new request abandons the current one at once: every render checks a generation number
 * between tiles, and the new request starts on its own thread without waiting for the old
 * one to wind down, so there is never a queue of stale frames. Each request names the
 * compiled scene to render, so a reloaded scene abandons the old one's frames just as a new
 * camera does. Independent of Swing.
 */
public final class ProgressiveRenderer implements AutoCloseable {
    /** One refinement step: render at 1/{@code divisor} of the size with {@code samples} per pixel. */
    public record Stage(int divisor, int samples) {
        public String label() {
            if (divisor > 1) return divisor >= 8 ? "coarse" : "1/" + divisor;
            return samples == 1 ? "full" : samples + " spp";
        }

        public boolean fullSize() { return divisor == 1; }
    }

    /**
     * What to render: {@code camera} at {@code width}×{@code height} in the scene {@code renderer}
     * holds, which is the window's scene version {@code scene} (carried into the frames).
     */
    public record View(Renderer renderer, long scene, Camera camera, int width, int height) {}

    /**
     * A finished stage of the request numbered {@code generation}, to be shown at the view's size.
     *
     * @param requestNanos {@link System#nanoTime()} of the request, for latency figures
     * @param renderNanos time spent rendering this stage alone
     */
    public record Frame(Image image, Stage stage, View view, long generation, long requestNanos, long renderNanos,
            boolean last) {
        public Camera camera() { return view.camera(); }
        public int width() { return view.width(); }
        public int height() { return view.height(); }
        /** The scene version it was rendered from. */
        public long scene() { return view.scene(); }
    }

    private final List<Stage> stages;
    private final Consumer<Frame> sink;
    private final AtomicLong generation = new AtomicLong();
    private volatile boolean closed;

    public ProgressiveRenderer(List<Stage> stages, Consumer<Frame> sink) {
        if (stages.isEmpty()) throw new IllegalArgumentException("no stages");
        this.stages = List.copyOf(stages);
        this.sink = sink;
    }

    /**
     * 1/8 and 1/4 size at one sample (the 1/4 stage costs 1/16 of a full one, so it hardly delays it), full size at one, then 4, 16, … samples up to
     * max(16, {@code maxSamples}).
     */
    public static List<Stage> defaultStages(int maxSamples) {
        List<Stage> s = new ArrayList<>(List.of(new Stage(8, 1), new Stage(4, 1), new Stage(1, 1)));
        int top = Math.max(16, maxSamples);
        for (int n = 4; n < top; n *= 4) s.add(new Stage(1, n));
        s.add(new Stage(1, top));
        return s;
    }

    public List<Stage> stages() { return stages; }

    /** Asks for {@code view}; whatever was being rendered is dropped. */
    public void request(View view) {
        if (closed || view.width() < 1 || view.height() < 1) return;
        long gen = generation.incrementAndGet();
        long requested = System.nanoTime();
        Thread t = new Thread(() -> run(gen, view, requested), "rt-view-" + gen);
        t.setDaemon(true);
        t.start();
    }

    /** Whether {@code frame} is still the latest view asked for. */
    public boolean isCurrent(Frame frame) { return !closed && frame.generation() == generation.get(); }

    @Override
    public void close() {
        closed = true;
        generation.incrementAndGet();
    }

    private void run(long gen, View view, long requested) {
        BooleanSupplier stale = () -> generation.get() != gen;
        for (int i = 0; i < stages.size() && !stale.getAsBoolean(); i++) {
            Stage st = stages.get(i);
            int w = Math.max(1, (view.width() + st.divisor() - 1) / st.divisor());
            int h = Math.max(1, (view.height() + st.divisor() - 1) / st.divisor());
            long start = System.nanoTime();
            Image image = view.renderer().render(view.camera(), w, h, st.samples(), stale, tiles -> {});
            if (image == null || stale.getAsBoolean()) return;
            sink.accept(new Frame(image, st, view, gen, requested, System.nanoTime() - start, i == stages.size() - 1));
        }
    }
}
