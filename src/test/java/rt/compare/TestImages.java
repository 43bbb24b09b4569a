package rt.compare;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import rt.output.PngWriter;
import rt.render.Image;

/** Small images for the compare tests, written as PNG files. */
public final class TestImages {
    private TestImages() {}

    public static Image solid(int w, int h, int rgb) {
        int[] p = new int[w * h];
        Arrays.fill(p, rgb);
        return new Image(w, h, p);
    }

    /** {@code base} with the rectangle [x0, x1) × [y0, y1) painted {@code rgb}. */
    public static Image painted(Image base, int x0, int y0, int x1, int y1, int rgb) {
        int[] p = base.rgb().clone();
        for (int y = y0; y < y1; y++) for (int x = x0; x < x1; x++) p[y * base.width() + x] = rgb;
        return new Image(base.width(), base.height(), p);
    }

    public static Path write(Image image, Path file) throws IOException {
        Files.createDirectories(file.toAbsolutePath().getParent());
        try (OutputStream out = Files.newOutputStream(file)) {
            PngWriter.write(image, out);
        }
        return file;
    }
}
