package rt.output;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.OutputStream;
import javax.imageio.ImageIO;
import rt.render.Image;

/** Writes an {@link Image} as an 8-bit RGB PNG. */
public final class PngWriter {
    private PngWriter() {}

    public static BufferedImage toBufferedImage(Image image) {
        BufferedImage out = new BufferedImage(image.width(), image.height(), BufferedImage.TYPE_INT_RGB);
        out.setRGB(0, 0, image.width(), image.height(), image.rgb(), 0, image.width());
        return out;
    }

    public static void write(Image image, OutputStream out) throws IOException {
        if (!ImageIO.write(toBufferedImage(image), "png", out)) throw new IOException("no PNG writer available");
        out.flush();
    }
}
