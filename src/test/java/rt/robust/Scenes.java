package rt.robust;

import java.util.Locale;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.render.Image;
import rt.render.Mode;
import rt.render.RenderOptions;
import rt.render.Renderer;
import rt.scene.Scene;

/** Helpers shared by the robustness tests: scene text from numbers, rendering. */
final class Scenes {
    private Scenes() {}

    /** A number as RTS text that reads back as exactly this double. */
    static String num(double v) { return Double.toString(v); }

    /** "vv" line for position p and direction d. */
    static String vv(double[] p, double[] d) {
        return String.format(Locale.ROOT, "vv %s %s %s %s %s %s%n", num(p[0]), num(p[1]), num(p[2]), num(d[0]), num(d[1]), num(d[2]));
    }

    static Scene read(String text) {
        ReadResult r = SceneReader.read(text);
        if (!r.diagnostics().isEmpty()) throw new AssertionError("unexpected diagnostics: " + r.diagnostics() + "\n" + text);
        return r.scene();
    }

    static Image render(Scene s, Mode mode, int size) {
        return render(s, mode, size, 1);
    }

    static Image render(Scene s, Mode mode, int size, int threads) {
        return new Renderer(s, new RenderOptions(size, size, 1, mode, threads)).render(s.camera());
    }

    static double[] add(double[] a, double s, double[] b) { return new double[] {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]}; }

    static double[] unit(double[] a) {
        double l = Math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        return new double[] {a[0] / l, a[1] / l, a[2] / l};
    }

    static double[] cross(double[] a, double[] b) {
        return new double[] {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }

    static double dot(double[] a, double[] b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

    /** The spec's primary-ray direction for pixel (x, y) of a W×W image (RTS-SPEC §2), as the renderer forms it. */
    static double[] pixelDirection(rt.scene.Camera c, int x, int y, int w, int h) {
        double px = (double) x / w - 0.5, py = -((double) h / w) * ((double) y / h - 0.5), f = -rt.scene.Camera.FOCAL_DISTANCE;
        return new double[] {px * c.u().x() + py * c.v().x() + f * c.w().x(), px * c.u().y() + py * c.v().y() + f * c.w().y(),
            px * c.u().z() + py * c.v().z() + f * c.w().z()};
    }
}
