package rt.window;

import java.io.IOException;
import java.io.OutputStream;
import java.math.BigDecimal;
import java.math.RoundingMode;
import java.nio.file.Files;
import java.nio.file.Path;
import rt.math.Vec3;
import rt.render.Image;
import rt.scene.Camera;

/** Turns the current view into things a user keeps: a PNG file and the scene lines that put the view back. */
final class ViewExport {
    private ViewExport() {}

    /**
     * Lines that, appended to the end of a scene, make it render from {@code camera}. The
     * {@code rv 0} lets them refer to their own vertex as 0 whatever the scene's vertex
     * count or earlier {@code rv} shift (RTS-SPEC §4).
     */
    static String sceneLines(Camera camera) {
        Vec3 e = camera.eye(), d = camera.direction();
        return "rv 0\nvv " + number(e.x()) + " " + number(e.y()) + " " + number(e.z()) + " "
                + number(d.x()) + " " + number(d.y()) + " " + number(d.z()) + "\ncc 0\n";
    }

    /** Six decimals, no exponent, no trailing zeros: a number any RTS reader takes. */
    static String number(double v) {
        String s = BigDecimal.valueOf(v).setScale(6, RoundingMode.HALF_EVEN).stripTrailingZeros().toPlainString();
        return s.equals("-0") ? "0" : s;
    }

    /** {@code dir/rt-view-N.png} for the smallest N ≥ 1 not taken. */
    static Path nextFreeFile(Path dir) {
        for (int n = 1; ; n++) {
            Path p = dir.resolve("rt-view-" + n + ".png");
            if (!Files.exists(p)) return p;
        }
    }

    /** Nearest-neighbour enlargement (or reduction) of {@code src} to w×h: what a coarse frame looks like on screen. */
    static Image resize(Image src, int w, int h) {
        if (src.width() == w && src.height() == h) return src;
        int[] out = new int[w * h];
        for (int y = 0; y < h; y++) {
            int sy = (int) ((long) y * src.height() / h);
            for (int x = 0; x < w; x++) out[y * w + x] = src.get((int) ((long) x * src.width() / w), sy);
        }
        return new Image(w, h, out);
    }

    static void writePng(Image image, Path file) throws IOException {
        try (OutputStream out = Files.newOutputStream(file, java.nio.file.StandardOpenOption.CREATE_NEW,
                java.nio.file.StandardOpenOption.WRITE)) {
            rt.output.PngWriter.write(image, out);
        }
    }
}
