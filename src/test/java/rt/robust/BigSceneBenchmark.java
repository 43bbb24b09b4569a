package rt.robust;

import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import rt.parse.ReadResult;
import rt.parse.SceneReader;

/**
 * Harness (not a test): reads a generated 10^7-line scene from a file and prints lines per
 * second and the heap the scene holds afterwards, next to the size of the text.
 *
 * <pre>
 * mvn -q -B test-compile
 * java -Xmx4g -cp target/classes:target/test-classes rt.robust.BigSceneBenchmark [lines]
 * </pre>
 */
public final class BigSceneBenchmark {
    private BigSceneBenchmark() {}

    public static void main(String[] args) throws IOException {
        long lines = args.length > 0 ? Long.parseLong(args[0]) : 10_000_000L;
        Path file = Files.createTempFile("rt-big-", ".rts");
        try {
            try (InputStream gen = new SceneTextStream(lines, false)) {
                Files.copy(gen, file, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
            }
            long size = Files.size(file);
            // warm-up on the first tenth, so the JIT has compiled the reader
            try (InputStream in = new BoundedStream(Files.newInputStream(file), size / 10)) {
                SceneReader.read(in);
            }
            long base = heapAfterGc();
            long t0 = System.nanoTime();
            ReadResult r;
            try (InputStream in = Files.newInputStream(file)) {
                r = SceneReader.read(in);
            }
            double s = (System.nanoTime() - t0) / 1e9;
            long held = heapAfterGc() - base;
            System.out.printf("read %,d lines (%,d bytes) in %.2f s: %.2f M lines/s, %.0f MB/s%n", r.lines(), size, s,
                    r.lines() / s / 1e6, size / s / 1e6);
            System.out.printf("scene: %,d vertices, %,d surfaces, %,d diagnostics; heap held %,d MB for %,d MB of text%n",
                    r.scene().vertices().count(), r.scene().root().placedSurfaceCount(), r.diagnostics().size(), held >> 20,
                    size >> 20);
        } finally {
            Files.deleteIfExists(file);
        }
    }

    private static long heapAfterGc() {
        Runtime rt = Runtime.getRuntime();
        for (int i = 0; i < 3; i++) System.gc();
        return rt.totalMemory() - rt.freeMemory();
    }

    /** The first n bytes of a stream. */
    private static final class BoundedStream extends BufferedInputStream {
        private long left;

        BoundedStream(InputStream in, long n) {
            super(in, 1 << 16);
            left = n;
        }

        @Override
        public synchronized int read(byte[] b, int off, int len) throws IOException {
            if (left <= 0) return -1;
            int k = super.read(b, off, (int) Math.min(len, left));
            if (k > 0) left -= k;
            return k;
        }
    }
}
