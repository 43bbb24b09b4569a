package rt.render;

import rt.math.Vec3;
import rt.scene.Camera;
import rt.scene.Scene;

/**
 * Test access to the colours the {@link Tracer} computes before they are quantised: traces
 * the spec's one ray per pixel (RTS-SPEC §2, the integer pixel position) and counts every
 * colour that was NaN or infinite before clamping, anywhere in the ray tree, and every
 * clamped pixel colour outside [0, 1].
 */
public final class ColourProbe {
    /** What one probe found. */
    public record Result(long nonFiniteColours, long outOfRangePixels, long rays) {
        public boolean clean() { return nonFiniteColours == 0 && outOfRangePixels == 0; }
    }

    private ColourProbe() {}

    public static Result probe(Scene scene, Mode mode, int width, int height) {
        SceneData data = new SceneData(scene, mode);
        Tracer tracer = new Tracer(data);
        Camera c = scene.camera();
        Vec3 e = c.eye(), u = c.u(), v = c.v(), w = c.w();
        double f = -Camera.FOCAL_DISTANCE;
        double[] out = new double[3];
        long outOfRange = 0;
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                double px = (double) x / width - 0.5, py = -((double) height / width) * ((double) y / height - 0.5);
                tracer.tracePrimary(e.x(), e.y(), e.z(),
                        px * u.x() + py * v.x() + f * w.x(), px * u.y() + py * v.y() + f * w.y(),
                        px * u.z() + py * v.z() + f * w.z(), out);
                for (double k : out) if (!(k >= 0 && k <= 1)) outOfRange++;
            }
        }
        return new Result(tracer.nonFiniteColours, outOfRange,
                tracer.primaryRays + tracer.shadowRays + tracer.reflectionRays);
    }
}
