package rt.scene;

/**
 * Where element i of an {@link IntChunks} or {@link DoubleChunks} lies: chunk 0 and chunk 1
 * hold 256 elements, each further chunk twice as many as the one before, up to
 * {@link #LARGEST}; from there on every chunk holds {@code LARGEST}. So chunk k ≥ 1 starts
 * at 2^(7+k) while that is at most {@code LARGEST}.
 */
final class Chunks {
    static final int LARGEST_SHIFT = 20, LARGEST = 1 << LARGEST_SHIFT;
    /** The first index of the chunks that all hold {@link #LARGEST}. */
    private static final int FIXED = 2 * LARGEST;
    /** Chunks before the fixed-size ones: 0, then 1 … LARGEST_SHIFT − 7. */
    private static final int GROWING = LARGEST_SHIFT - 6;

    private Chunks() {}

    static int chunk(int i) {
        if (i >= FIXED) return GROWING + ((i - FIXED) >>> LARGEST_SHIFT);
        return i < 256 ? 0 : 24 - Integer.numberOfLeadingZeros(i);
    }

    static int offset(int i) {
        if (i >= FIXED) return (i - FIXED) & (LARGEST - 1);
        return i < 256 ? i : i - Integer.highestOneBit(i);
    }

    static int length(int chunk) {
        return chunk == 0 ? 256 : chunk < GROWING ? 1 << (7 + chunk) : LARGEST;
    }
}
