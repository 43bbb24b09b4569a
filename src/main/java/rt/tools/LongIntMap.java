package rt.tools;

import java.util.Arrays;

/**
 * A map from long keys to non-negative ints in two flat arrays (open addressing, linear
 * probing): the converter looks up one key per face corner, millions for a big model, and a
 * {@code HashMap<Long, Integer>} would box every one of them.
 */
final class LongIntMap {
    private long[] keys = new long[1024];
    private int[] values = new int[1024];
    private int size;

    LongIntMap() { Arrays.fill(values, -1); }

    /** The value of {@code key}, or −1. */
    int get(long key) {
        int mask = keys.length - 1;
        for (int i = slot(key, mask); ; i = (i + 1) & mask) {
            if (values[i] < 0) return -1;
            if (keys[i] == key) return values[i];
        }
    }

    /** Maps {@code key} to {@code value} (≥ 0); the key must not be present. */
    void put(long key, int value) {
        if (2 * (size + 1) > keys.length) rehash();
        int mask = keys.length - 1, i = slot(key, mask);
        while (values[i] >= 0) i = (i + 1) & mask;
        keys[i] = key;
        values[i] = value;
        size++;
    }

    private void rehash() {
        long[] oldKeys = keys;
        int[] oldValues = values;
        keys = new long[2 * oldKeys.length];
        values = new int[2 * oldKeys.length];
        Arrays.fill(values, -1);
        size = 0;
        for (int i = 0; i < oldKeys.length; i++) if (oldValues[i] >= 0) put(oldKeys[i], oldValues[i]);
    }

    /** A well-mixed slot (the finaliser of SplitMix64): keys are dense position indices in the high word. */
    private static int slot(long key, int mask) {
        long z = key;
        z = (z ^ (z >>> 30)) * 0xbf58476d1ce4e5b9L;
        z = (z ^ (z >>> 27)) * 0x94d049bb133111ebL;
        return (int) (z ^ (z >>> 31)) & mask;
    }
}
