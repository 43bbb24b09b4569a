package rt.compare;

import java.awt.image.BufferedImage;
import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import rt.output.PngWriter;
import rt.render.Image;

/** Reading any image ImageIO knows (PNG first of all) as 8-bit RGB, and writing PNGs. */
public final class ImageFiles {
    static {
        ImageIO.setUseCache(false); // decode in memory, not through a temporary file
    }

    private ImageFiles() {}

    /**
     * The image's red, green and blue channels, converted to 8 bits sRGB as ImageIO does (an
     * alpha channel is ignored).
     *
     * @throws IOException when the file cannot be read or is not an image
     */
    public static Image read(Path file) throws IOException {
        BufferedImage b;
        try {
            b = ImageIO.read(file.toFile());
        } catch (IOException | RuntimeException e) { // ImageIO throws both on damaged files
            throw new IOException("cannot read " + file + ": " + (e.getMessage() == null ? e : e.getMessage()), e);
        }
        if (b == null) throw new IOException("cannot read " + file + ": not an image (PNG) file");
        int w = b.getWidth(), h = b.getHeight();
        int[] rgb = b.getRGB(0, 0, w, h, null, 0, w);
        for (int i = 0; i < rgb.length; i++) rgb[i] &= 0xffffff;
        return new Image(w, h, rgb);
    }

    static void write(Image image, Path file) throws IOException {
        Path parent = file.toAbsolutePath().getParent();
        if (parent != null) Files.createDirectories(parent);
        try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(file), 1 << 16)) {
            PngWriter.write(image, out);
        }
    }
}
