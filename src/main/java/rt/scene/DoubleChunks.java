package rt.scene;

import java.util.Arrays;

/**
 * A growing sequence of doubles stored in chunks, so that growing it never copies what it holds:
 * a doubling array would leave a garbage copy behind at every step, and a reader of a million
 * vertices would make the heap grow into that garbage. Chunks double in size from 256 up to
 * {@link Chunks#LARGEST}, so a small sequence stays small and a big one is a few large arrays.
 *
 * <p>The reader fills it ({@link #add}, {@link #set}, {@link #truncate}); the scene model then
 * keeps it behind read-only accessors.
 */
public final class DoubleChunks {
    private double[][] chunks = new double[8][];
    private int size;

    public int size() { return size; }

    public double get(int i) { return chunks[Chunks.chunk(i)][Chunks.offset(i)]; }

    public void set(int i, double v) { chunks[Chunks.chunk(i)][Chunks.offset(i)] = v; }

    public void add(double v) {
        int c = Chunks.chunk(size);
        if (c == chunks.length) chunks = Arrays.copyOf(chunks, 2 * c);
        if (chunks[c] == null) chunks[c] = new double[Chunks.length(c)];
        chunks[c][Chunks.offset(size)] = v;
        size++;
    }

    /** Adds src[from, from + n) in order: {@link #add} for each, a chunk's stretch at a time. */
    public void addAll(double[] src, int from, int n) {
        while (n > 0) {
            int c = Chunks.chunk(size);
            if (c == chunks.length) chunks = Arrays.copyOf(chunks, 2 * c);
            if (chunks[c] == null) chunks[c] = new double[Chunks.length(c)];
            int at = Chunks.offset(size), k = Math.min(n, Chunks.length(c) - at);
            System.arraycopy(src, from, chunks[c], at, k);
            size += k;
            from += k;
            n -= k;
        }
    }

    /** Drops the values from index n on. */
    public void truncate(int n) {
        if (n < 0 || n > size) throw new IndexOutOfBoundsException(n);
        size = n;
    }
}
