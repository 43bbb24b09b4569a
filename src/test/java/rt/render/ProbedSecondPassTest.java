package rt.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import rt.accel.Hit;
import rt.math.Vec3;
import rt.parse.SceneReader;
import rt.scene.Scene;

/**
 * A pixel of several samples whose mean could round either way after the first pass is
 * traced again (Renderer.PixelSampler): the probe must see that second pass replace the
 * first, and the samples it reports last must be those whose mean the pixel's bytes are.
 * A first pass to within 0.01 (not 1e-6) between two mirrors makes such pixels common.
 */
class ProbedSecondPassTest {
    /** Collects the root colour of every sample, per pass. */
    private static final class Roots implements ShadingProbe {
        final List<List<Vec3>> passes = new ArrayList<>();
        int open;

        @Override public void pass(double tolerance) { passes.add(new ArrayList<>()); }
        @Override public void sample(double sx, double sy) {}
        @Override public void ray(long depth, double weight, Vec3 origin, Vec3 direction) {
            assertThat(depth).isEqualTo(open);
            open++;
        }
        @Override public void hit(Hit hit, Vec3 point, Vec3 g, Vec3 n, boolean outside, int material, Vec3 ambient) {}
        @Override public void light(int light, Vec3 l, double nl) {}
        @Override public void shadowRay(Vec3 o, Vec3 d, double tMin, double tMax, boolean occluded, Hit occluder, List<Hit> excluded) {}
        @Override public void diffuse(Vec3 term) {}
        @Override public void specular(double nh, Vec3 term) {}
        @Override public void colour(Vec3 sum, Vec3 colour) {
            if (--open == 0) passes.get(passes.size() - 1).add(colour);
        }
    }

    @Test
    void theSecondPassReplacesTheFirstAndItsMeanIsThePixel() {
        Scene s = SceneReader.read(WorkSkippingTest.BETWEEN_MIRRORS).scene();
        int w = 24, h = 18, spp = 4, twice = 0;
        SceneData data = new SceneData(s, Mode.REFERENCE);
        Renderer.PixelSampler plain = new Renderer.PixelSampler(s.camera(), w, h, spp, new Tracer(data), 0.01);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                Roots roots = new Roots();
                int rgb = new Renderer.PixelSampler(s.camera(), w, h, spp, new ProbedTracer(data, roots), 0.01).pixel(x, y);
                assertThat(rgb).isEqualTo(plain.pixel(x, y));
                assertThat(roots.passes).hasSizeBetween(1, 2);
                if (roots.passes.size() == 2) twice++;
                List<Vec3> last = roots.passes.get(roots.passes.size() - 1);
                assertThat(last).hasSize(spp);
                double r = 0, g = 0, b = 0;
                for (Vec3 c : last) {
                    r += c.x();
                    g += c.y();
                    b += c.z();
                }
                int mean = (Image.level(r / spp) << 16) | (Image.level(g / spp) << 8) | Image.level(b / spp);
                assertThat(mean).as("pixel (%d, %d)", x, y).isEqualTo(rgb);
            }
        }
        assertThat(twice).as("pixels traced twice").isPositive();
    }
}
