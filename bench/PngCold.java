import java.awt.image.BufferedImage;
import java.io.BufferedOutputStream;
import java.io.DataInputStream;
import java.io.DataOutputStream;
import java.io.FileInputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.util.Arrays;
import java.util.zip.CRC32;
import java.util.zip.Deflater;
import javax.imageio.ImageIO;

/**
 * PNG encoding choices (scanline filter, deflate level and strategy) timed as a cold process
 * pays them: each run of {@code time} is a fresh JVM that encodes one image once. Driven by
 * bench/png-cold.py; run by hand as
 *
 * <pre>
 *   javac -d bench-out/pngcold bench/PngCold.java
 *   java -cp bench-out/pngcold PngCold raw IMAGE.png IMAGE.raw      # once: the pixels, decoded by ImageIO
 *   java -cp bench-out/pngcold PngCold time FILTER LEVEL STRATEGY IMAGE.raw OUT.png
 * </pre>
 *
 * FILTER: none, sub, up, paeth, adaptive (the PNG book's heuristic: per row the filter with
 * the least sum of |signed bytes|), subrepeat (Sub, but a row equal to the one above is
 * written with Up: all zeros, found by comparing ints). LEVEL 0–9; STRATEGY default, filtered,
 * huffman. Prints: the encode's CPU time on the main thread in nanoseconds, bytes written. The encoder is the structure of
 * rt.output.PngWriter with the choice made per row.
 */
public final class PngCold {
    public static void main(String[] a) throws IOException {
        if (a[0].equals("raw")) {
            BufferedImage b = ImageIO.read(new java.io.File(a[1]));
            int w = b.getWidth(), h = b.getHeight();
            int[] rgb = b.getRGB(0, 0, w, h, null, 0, w);
            try (DataOutputStream out = new DataOutputStream(new BufferedOutputStream(new FileOutputStream(a[2])))) {
                out.writeInt(w);
                out.writeInt(h);
                for (int c : rgb) out.writeInt(c & 0xFFFFFF);
            }
            return;
        }
        String filter = a[1];
        int level = Integer.parseInt(a[2]);
        int strategy = switch (a[3]) {
            case "filtered" -> Deflater.FILTERED;
            case "huffman" -> Deflater.HUFFMAN_ONLY;
            default -> Deflater.DEFAULT_STRATEGY;
        };
        int w, h;
        int[] rgb;
        try (DataInputStream in = new DataInputStream(new FileInputStream(a[4]))) {
            w = in.readInt();
            h = in.readInt();
            byte[] bytes = in.readAllBytes();
            rgb = new int[w * h];
            for (int i = 0, o = 0; i < rgb.length; i++, o += 4) {
                rgb[i] = (bytes[o] & 0xFF) << 24 | (bytes[o + 1] & 0xFF) << 16 | (bytes[o + 2] & 0xFF) << 8 | (bytes[o + 3] & 0xFF);
            }
        }
        // the main thread's CPU time, not the wall clock: other users of the machine do not count
        java.lang.management.ThreadMXBean cpu = java.lang.management.ManagementFactory.getThreadMXBean();
        long start = cpu.getCurrentThreadCpuTime();
        long n;
        try (OutputStream out = new BufferedOutputStream(new FileOutputStream(a[5]), 1 << 16)) {
            n = write(rgb, w, h, filter, level, strategy, out);
        }
        long t = cpu.getCurrentThreadCpuTime() - start;
        System.out.println(t + " " + n);
    }

    static long write(int[] rgb, int w, int h, String filter, int level, int strategy, OutputStream out) throws IOException {
        out.write(new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
        byte[] ihdr = new byte[13];
        putInt(ihdr, 0, w);
        putInt(ihdr, 4, h);
        ihdr[8] = 8;
        ihdr[9] = 2;
        long n = 8 + chunk(out, "IHDR", ihdr, 13);
        Deflater deflater = new Deflater(level);
        deflater.setStrategy(strategy);
        byte[] line = new byte[1 + 3 * w], best = new byte[1 + 3 * w];
        byte[] buf = new byte[1 << 16];
        byte[] idat = new byte[Math.max(1 << 16, w * h / 4)];
        int idatLength = 0;
        for (int y = 0; y < h; y++) {
            int p = y * w;
            byte[] row = line;
            switch (filter) {
                case "none" -> none(rgb, p, w, line);
                case "sub" -> sub(rgb, p, w, line);
                case "up" -> up(rgb, p, w, line);
                case "paeth" -> paeth(rgb, p, w, line);
                case "subcall" -> subCall(rgb, p, w, line);
                case "sub4" -> sub4(rgb, p, w, line);
                case "sub16" -> sub16(rgb, p, w, line);
                case "noop" -> line[0] = 0;
                case "subrepeat" -> {
                    if (y > 0 && Arrays.equals(rgb, p, p + w, rgb, p - w, p)) {
                        Arrays.fill(line, (byte) 0);
                        line[0] = 2;
                    } else {
                        sub(rgb, p, w, line);
                    }
                }
                case "adaptive" -> {
                    long least = Long.MAX_VALUE;
                    for (int f = 0; f < 4; f++) {
                        switch (f) {
                            case 0 -> none(rgb, p, w, line);
                            case 1 -> sub(rgb, p, w, line);
                            case 2 -> up(rgb, p, w, line);
                            default -> paeth(rgb, p, w, line);
                        }
                        long s = 0;
                        for (int i = 1; i < line.length; i++) s += Math.abs(line[i]);
                        if (s < least) {
                            least = s;
                            System.arraycopy(line, 0, best, 0, line.length);
                        }
                    }
                    row = best;
                }
                default -> throw new IllegalArgumentException(filter);
            }
            deflater.setInput(row);
            boolean last = y == h - 1;
            if (last) deflater.finish();
            do {
                int k = deflater.deflate(buf);
                if (idatLength + k > idat.length) idat = Arrays.copyOf(idat, Math.max(2 * idat.length, idatLength + k));
                System.arraycopy(buf, 0, idat, idatLength, k);
                idatLength += k;
            } while (last ? !deflater.finished() : !deflater.needsInput());
        }
        deflater.end();
        n += chunk(out, "IDAT", idat, idatLength);
        n += chunk(out, "IEND", new byte[0], 0);
        return n;
    }

    static void none(int[] rgb, int p, int w, byte[] line) {
        line[0] = 0;
        for (int x = 0, o = 1; x < w; x++, o += 3) {
            int c = rgb[p + x];
            line[o] = (byte) (c >>> 16);
            line[o + 1] = (byte) (c >>> 8);
            line[o + 2] = (byte) c;
        }
    }

    static void sub(int[] rgb, int p, int w, byte[] line) {
        line[0] = 1;
        int prev = 0;
        for (int x = 0, o = 1; x < w; x++, o += 3) {
            int c = rgb[p + x];
            line[o] = (byte) ((c >>> 16) - (prev >>> 16));
            line[o + 1] = (byte) ((c >>> 8) - (prev >>> 8));
            line[o + 2] = (byte) (c - prev);
            prev = c;
        }
    }

    /** Sub with the per-pixel work in a method of its own: compiled after 200 calls, not 60,000 loop iterations. */
    static void subCall(int[] rgb, int p, int w, byte[] line) {
        line[0] = 1;
        int prev = 0;
        for (int x = 0, o = 1; x < w; x++, o += 3) prev = subPixel(line, o, rgb[p + x], prev);
    }

    static int subPixel(byte[] line, int o, int c, int prev) {
        line[o] = (byte) ((c >>> 16) - (prev >>> 16));
        line[o + 1] = (byte) ((c >>> 8) - (prev >>> 8));
        line[o + 2] = (byte) (c - prev);
        return c;
    }

    /** Sub with four pixels a call. */
    static void sub4(int[] rgb, int p, int w, byte[] line) {
        line[0] = 1;
        int x = 0, o = 1, prev = 0;
        for (; x + 4 <= w; x += 4, o += 12) prev = sub4Pixels(rgb, p + x, line, o, prev);
        for (; x < w; x++, o += 3) prev = subPixel(line, o, rgb[p + x], prev);
    }

    static int sub4Pixels(int[] rgb, int p, byte[] line, int o, int prev) {
        int c0 = rgb[p], c1 = rgb[p + 1], c2 = rgb[p + 2], c3 = rgb[p + 3];
        line[o] = (byte) ((c0 >>> 16) - (prev >>> 16));
        line[o + 1] = (byte) ((c0 >>> 8) - (prev >>> 8));
        line[o + 2] = (byte) (c0 - prev);
        line[o + 3] = (byte) ((c1 >>> 16) - (c0 >>> 16));
        line[o + 4] = (byte) ((c1 >>> 8) - (c0 >>> 8));
        line[o + 5] = (byte) (c1 - c0);
        line[o + 6] = (byte) ((c2 >>> 16) - (c1 >>> 16));
        line[o + 7] = (byte) ((c2 >>> 8) - (c1 >>> 8));
        line[o + 8] = (byte) (c2 - c1);
        line[o + 9] = (byte) ((c3 >>> 16) - (c2 >>> 16));
        line[o + 10] = (byte) ((c3 >>> 8) - (c2 >>> 8));
        line[o + 11] = (byte) (c3 - c2);
        return c3;
    }

    /** Sub with sixteen pixels a call (four calls of {@link #sub4Pixels} inlined by hand: one call). */
    static void sub16(int[] rgb, int p, int w, byte[] line) {
        line[0] = 1;
        int x = 0, o = 1, prev = 0;
        for (; x + 16 <= w; x += 16, o += 48) prev = sub16Pixels(rgb, p + x, line, o, prev);
        for (; x < w; x++, o += 3) prev = subPixel(line, o, rgb[p + x], prev);
    }

    static int sub16Pixels(int[] rgb, int p, byte[] line, int o, int prev) {
        for (int k = 0; k < 16; k++, o += 3) {
            int c = rgb[p + k];
            line[o] = (byte) ((c >>> 16) - (prev >>> 16));
            line[o + 1] = (byte) ((c >>> 8) - (prev >>> 8));
            line[o + 2] = (byte) (c - prev);
            prev = c;
        }
        return prev;
    }

    static void up(int[] rgb, int p, int w, byte[] line) {
        line[0] = 2;
        for (int x = 0, o = 1; x < w; x++, o += 3) {
            int c = rgb[p + x], u = p >= w ? rgb[p - w + x] : 0;
            line[o] = (byte) ((c >>> 16) - (u >>> 16));
            line[o + 1] = (byte) ((c >>> 8) - (u >>> 8));
            line[o + 2] = (byte) (c - u);
        }
    }

    static void paeth(int[] rgb, int p, int w, byte[] line) {
        line[0] = 4;
        for (int x = 0, o = 1; x < w; x++, o += 3) {
            int c = rgb[p + x], l = x > 0 ? rgb[p + x - 1] : 0, u = p >= w ? rgb[p - w + x] : 0;
            int ul = x > 0 && p >= w ? rgb[p - w + x - 1] : 0;
            for (int k = 0, shift = 16; k < 3; k++, shift -= 8) {
                int cv = c >>> shift & 0xFF, a = l >>> shift & 0xFF, b = u >>> shift & 0xFF, d = ul >>> shift & 0xFF;
                int pp = a + b - d, pa = Math.abs(pp - a), pb = Math.abs(pp - b), pc = Math.abs(pp - d);
                int pred = pa <= pb && pa <= pc ? a : pb <= pc ? b : d;
                line[o + k] = (byte) (cv - pred);
            }
        }
    }

    static int chunk(OutputStream out, String type, byte[] data, int length) throws IOException {
        byte[] head = new byte[8];
        putInt(head, 0, length);
        byte[] t = type.getBytes(java.nio.charset.StandardCharsets.US_ASCII);
        System.arraycopy(t, 0, head, 4, 4);
        out.write(head);
        out.write(data, 0, length);
        CRC32 crc = new CRC32();
        crc.update(t);
        crc.update(data, 0, length);
        byte[] tail = new byte[4];
        putInt(tail, 0, (int) crc.getValue());
        out.write(tail);
        return 12 + length;
    }

    static void putInt(byte[] b, int o, int v) {
        b[o] = (byte) (v >>> 24);
        b[o + 1] = (byte) (v >>> 16);
        b[o + 2] = (byte) (v >>> 8);
        b[o + 3] = (byte) v;
    }
}
