package rt.scene;

/**
 * A growing sequence of ints that mostly comes in runs v, v + s, v + 2s, … for a fixed step
 * s: a triangle's material (s = 0: the same for a whole mesh) or its input line (s = 1: one
 * {@code ts} line after another). Stored as those runs, a million triangles of one material
 * on consecutive lines take a few bytes rather than 8 MB; a sequence whose runs turn out
 * short (a checkerboard's alternating materials) is kept value by value, in an
 * {@link IntChunks}, from then on.
 */
public final class IntRuns {
    private final int step;
    private IntChunks runStart = new IntChunks(), runValue = new IntChunks();
    /** Once runs are short: every value. */
    private IntChunks plain;
    private int size, last;

    public IntRuns(int step) { this.step = step; }

    public int size() { return size; }

    public void add(int v) {
        if (plain != null) {
            plain.add(v);
        } else if (size == 0 || v != last + step) {
            if (runStart.size() > 64 && runStart.size() > size / 4) {
                toPlain();
                plain.add(v);
            } else {
                runStart.add(size);
                runValue.add(v);
            }
        }
        last = v;
        size++;
    }

    private void toPlain() {
        IntChunks all = new IntChunks();
        for (int i = 0; i < size; i++) all.add(get(i));
        plain = all;
        runStart = runValue = null;
    }

    public int get(int i) {
        if (i < 0 || i >= size) throw new IndexOutOfBoundsException(i);
        if (plain != null) return plain.get(i);
        // the last run starting at or before i
        int lo = 0, hi = runStart.size() - 1;
        while (lo < hi) {
            int mid = (lo + hi + 1) >>> 1;
            if (runStart.get(mid) <= i) lo = mid;
            else hi = mid - 1;
        }
        return runValue.get(lo) + step * (i - runStart.get(lo));
    }
}
