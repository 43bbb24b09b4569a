package rt.render;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import rt.scene.Scene;

/** The lattice-first, scattered-tile order renders every pixel once, the same for any thread count. */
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
}
