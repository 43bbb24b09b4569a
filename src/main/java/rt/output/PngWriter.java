package rt.output;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.zip.CRC32;
import java.util.zip.Deflater;
import rt.render.Image;

/**
 * Writes an {@link Image} as an 8-bit RGB PNG (ISO/IEC 15948): IHDR, one IDAT of the
 * zlib-compressed scanlines, IEND. Written directly rather than through ImageIO, whose
 * class loading and set-up alone cost about 0.1 s of a 0.3 s run.
 *
 * <p>Each scanline uses filter 1 (Sub: each byte minus the byte one pixel to its left),
 * which suits the smooth gradients of rendered images, and deflate level 1, zlib's fastest:
 * on the course renders and staged models (bench/png-cold.py) its files are 10–25 % larger
 * than level 4's, and its deflate 2–4 times as fast (512²: 1.5–3 ms against 3–6 ms).
 *
 * <p>A cold process pays mostly for the filter loop while it is interpreted, about 150 ns a
 * pixel: a loop is compiled on stack only after some 60,000 iterations. So the loop over a
 * row hands {@link #RUN} pixels at a time to a method of their own, which is compiled after
 * its first 200 calls: filtering a 512² render takes 3 ms of CPU instead of 7.5.
 */
public final class PngWriter {
    private static final byte[] SIGNATURE = {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    static final int DEFLATE_LEVEL = 1;
    /** Pixels filtered by one call of {@link #subRun}. */
    static final int RUN = 16;

    private PngWriter() {}

    public static BufferedImage toBufferedImage(Image image) {
        BufferedImage out = new BufferedImage(image.width(), image.height(), BufferedImage.TYPE_INT_RGB);
        out.setRGB(0, 0, image.width(), image.height(), image.rgb(), 0, image.width());
        return out;
    }

    public static void write(Image image, OutputStream out) throws IOException {
        int w = image.width(), h = image.height();
        out.write(SIGNATURE);
        byte[] ihdr = new byte[13];
        putInt(ihdr, 0, w);
        putInt(ihdr, 4, h);
        ihdr[8] = 8; // bit depth
        ihdr[9] = 2; // colour type: RGB
        // compression 0, filter 0, interlace 0
        chunk(out, "IHDR", ihdr, ihdr.length);

        Deflater deflater = new Deflater(DEFLATE_LEVEL);
        try {
            int[] rgb = image.rgb();
            byte[] line = new byte[1 + 3 * w];
            line[0] = 1; // Sub
            byte[] idat = new byte[Math.max(1 << 16, w * h / 4)];
            int idatLength = 0;
            for (int y = 0; y < h; y++) {
                int p = y * w, x = 0, o = 1, prev = 0;
                for (; x + RUN <= w; x += RUN, o += 3 * RUN) prev = subRun(rgb, p + x, RUN, prev, line, o);
                subRun(rgb, p + x, w - x, prev, line, o);
                deflater.setInput(line);
                boolean last = y == h - 1;
                if (last) deflater.finish();
                do {
                    if (idatLength == idat.length) idat = Arrays.copyOf(idat, 2 * idat.length);
                    idatLength += deflater.deflate(idat, idatLength, idat.length - idatLength);
                } while (last ? !deflater.finished() : !deflater.needsInput());
            }
            chunk(out, "IDAT", idat, idatLength);
        } finally {
            deflater.end();
        }
        chunk(out, "IEND", new byte[0], 0);
        out.flush();
    }

    /**
     * Sub-filters the n pixels from rgb[p] into line[o...], pixel p − 1 being {@code prev};
     * returns the last pixel.
     */
    private static int subRun(int[] rgb, int p, int n, int prev, byte[] line, int o) {
        for (int k = 0; k < n; k++, o += 3) {
            int c = rgb[p + k];
            line[o] = (byte) ((c >>> 16) - (prev >>> 16));
            line[o + 1] = (byte) ((c >>> 8) - (prev >>> 8));
            line[o + 2] = (byte) (c - prev);
            prev = c;
        }
        return prev;
    }

    private static void chunk(OutputStream out, String type, byte[] data, int length) throws IOException {
        byte[] head = new byte[8];
        putInt(head, 0, length);
        byte[] t = type.getBytes(StandardCharsets.US_ASCII);
        System.arraycopy(t, 0, head, 4, 4);
        out.write(head);
        out.write(data, 0, length);
        CRC32 crc = new CRC32();
        crc.update(t);
        crc.update(data, 0, length);
        byte[] tail = new byte[4];
        putInt(tail, 0, (int) crc.getValue());
        out.write(tail);
    }

    private static void putInt(byte[] b, int o, int v) {
        b[o] = (byte) (v >>> 24);
        b[o + 1] = (byte) (v >>> 16);
        b[o + 2] = (byte) (v >>> 8);
        b[o + 3] = (byte) v;
    }
}
