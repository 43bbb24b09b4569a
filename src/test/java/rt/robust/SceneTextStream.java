package rt.robust;

import java.io.InputStream;
import java.util.SplittableRandom;

/**
 * A large RTS scene generated on the fly, never held in memory: a mix of vertices,
 * triangles, spheres, materials, transforms and comments, {@code lines} lines in all
 * (or only comment lines). Used to show that reading streams.
 */
final class SceneTextStream extends InputStream {
    private final long lines;
    private final boolean commentsOnly;
    private final SplittableRandom rnd = new SplittableRandom(42);
    private final byte[] buf = new byte[1 << 16];
    private int pos, len;
    private long produced, vertices;
    private long bytes;

    SceneTextStream(long lines, boolean commentsOnly) {
        this.lines = lines;
        this.commentsOnly = commentsOnly;
    }

    long bytes() { return bytes; }

    @Override
    public int read() {
        if (pos == len && !refill()) return -1;
        return buf[pos++] & 0xff;
    }

    @Override
    public int read(byte[] b, int off, int n) {
        if (n == 0) return 0;
        if (pos == len && !refill()) return -1;
        int k = Math.min(n, len - pos);
        System.arraycopy(buf, pos, b, off, k);
        pos += k;
        return k;
    }

    private boolean refill() {
        pos = len = 0;
        while (produced < lines && len < buf.length - 128) {
            line();
            produced++;
        }
        bytes += len;
        return len > 0;
    }

    private void line() {
        if (commentsOnly) {
            put("## a comment line that the reader must skip without keeping it, number ");
            putLong(produced);
        } else if (vertices < 3 || rnd.nextInt(10) < 5) {
            put("vv ");
            putFixed(rnd.nextInt(-99999999, 100000000));
            put(" ");
            putFixed(rnd.nextInt(-99999999, 100000000));
            put(" ");
            putFixed(rnd.nextInt(-99999999, 100000000));
            put(rnd.nextInt(4) == 0 ? " 0.5774 0.5774 0.5774" : " 0.0125 0 0"); // non-zero: a sphere's radius
            vertices++;
        } else {
            int k = rnd.nextInt(20);
            if (k < 16) {
                long a = rnd.nextLong(vertices), b = (a + 1 + rnd.nextLong(vertices - 1)) % vertices, c;
                do c = rnd.nextLong(vertices); while (c == a || c == b); // three distinct corners
                put("ts ");
                putLong(a);
                put(" ");
                putLong(b);
                put(" ");
                putLong(c);
            } else if (k < 17) {
                put("ss ");
                putLong(rnd.nextLong(vertices));
            } else if (k < 18) {
                put("dm 0.5 0.25 0.125");
            } else if (k < 19) {
                put(rnd.nextBoolean() ? "tx 1.5 -2.25 3.125" : "ux");
            } else {
                put("## comment");
            }
        }
        buf[len++] = '\n';
    }

    private void put(String s) {
        for (int i = 0; i < s.length(); i++) buf[len++] = (byte) s.charAt(i);
    }

    /** v / 10^4 with four decimals, as the seed's number format writes it. */
    private void putFixed(int v) {
        if (v < 0) {
            buf[len++] = '-';
            v = -v;
        }
        putLong(v / 10000);
        buf[len++] = '.';
        int f = v % 10000;
        for (int d = 1000; d > 0; d /= 10) buf[len++] = (byte) ('0' + f / d % 10);
    }

    private void putLong(long v) {
        if (v >= 10) putLong(v / 10);
        buf[len++] = (byte) ('0' + v % 10);
    }
}
