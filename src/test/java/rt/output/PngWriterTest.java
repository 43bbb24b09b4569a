package rt.output;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.SplittableRandom;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import rt.render.Image;

/** The PNG encoder's files decode (by ImageIO, an independent reader) to exactly its pixels. */
class PngWriterTest {
    static int[] decode(byte[] png, int w, int h) throws IOException {
        BufferedImage b = ImageIO.read(new ByteArrayInputStream(png));
        assertThat(b.getWidth()).isEqualTo(w);
        assertThat(b.getHeight()).isEqualTo(h);
        int[] out = new int[w * h];
        b.getRGB(0, 0, w, h, out, 0, w);
        for (int i = 0; i < out.length; i++) out[i] &= 0xFFFFFF;
        return out;
    }

    static byte[] encode(Image image) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        PngWriter.write(image, out);
        return out.toByteArray();
    }

    @Test
    void randomImagesOfAwkwardSizesRoundTrip() throws IOException {
        SplittableRandom r = new SplittableRandom(7);
        // widths about multiples of PngWriter.RUN, the pixels filtered a call
        int[][] sizes = {{1, 1}, {3, 2}, {15, 3}, {16, 2}, {17, 4}, {32, 1}, {33, 5}, {37, 19}, {256, 1}, {1, 300}, {300, 200}};
        for (int[] s : sizes) {
            int[] rgb = new int[s[0] * s[1]];
            for (int i = 0; i < rgb.length; i++) rgb[i] = r.nextInt(1 << 24);
            assertThat(decode(encode(new Image(s[0], s[1], rgb)), s[0], s[1])).as("%dx%d", s[0], s[1]).isEqualTo(rgb);
        }
    }

    @Test
    void smoothImagesCompress() throws IOException {
        int w = 512, h = 512;
        int[] rgb = new int[w * h];
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) rgb[y * w + x] = (x / 2) << 16 | (y / 2) << 8 | 128;
        byte[] png = encode(new Image(w, h, rgb));
        assertThat(decode(png, w, h)).isEqualTo(rgb);
        assertThat(png.length).isLessThan(w * h * 3 / 20); // the Sub filter makes gradients nearly constant
    }
}
