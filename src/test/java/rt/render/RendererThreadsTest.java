package rt.render;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import rt.scene.Scene;

/** The scattered tile order renders every pixel once, the same for any thread count. */
class RendererThreadsTest {
    @Test
    void anyThreadCountGivesTheSameBytesAndOneRayPerPixel() {
        Scene s = WorkSkippingTest.scene("se d s a 2 0.4", "0.3 0.3 0.3", "");
        int[][] sizes = {{77, 45}, {1, 1}, {16, 33}, {100, 64}};
        for (int[] wh : sizes) {
            int[] first = null;
            for (int threads : new int[] {1, 2, 3}) {
                Renderer r = new Renderer(s, RenderOptions.defaults().withSize(wh[0], wh[1]).withThreads(threads));
                Image image = r.render(s.camera());
                assertThat(r.lastStats().primary()).isEqualTo((long) wh[0] * wh[1]);
                if (first == null) first = image.rgb();
                else assertThat(image.rgb()).as("%dx%d, %d threads", wh[0], wh[1], threads).isEqualTo(first);
            }
        }
    }

    @Test
    void aCancelledRenderIsNullOrComplete() {
        Scene s = WorkSkippingTest.scene("se d s a 2 0.4", "0.3 0.3 0.3", "");
        RenderOptions o = RenderOptions.defaults().withSize(200, 150).withThreads(2);
        int[] full = new Renderer(s, o).render(s.camera()).rgb();
        int tiles = Renderer.tileCount(200, 150);
        for (int stopAt = 0; stopAt <= tiles; stopAt += 7) {
            java.util.concurrent.atomic.AtomicInteger seen = new java.util.concurrent.atomic.AtomicInteger();
            int at = stopAt;
            Image image = new Renderer(s, o).render(s.camera(), 200, 150, 1, () -> seen.get() >= at, seen::set);
            if (image != null) assertThat(image.rgb()).as("stopped at %d tiles", at).isEqualTo(full);
        }
        assertThat(new Renderer(s, o).render(s.camera(), 200, 150, 1, () -> true, t -> {})).isNull();
    }
}
