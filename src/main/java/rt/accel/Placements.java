package rt.accel;

import java.util.Arrays;
import rt.math.Affine;

/**
 * What a level's builder places by reference while it collects: mesh instances, or child
 * instances of nested levels. Per placement, what it places (a mesh or a level, by index),
 * its map into the level and the inverse (which carries a ray into the placed geometry's
 * space), and whether the map is the identity (a ray then needs no mapping at all). The
 * arrays grow by doubling and are trimmed once, by the level that keeps them.
 */
final class Placements {
    private int[] target = new int[4];
    private double[] toLevel = new double[48], fromLevel = new double[48];
    private boolean[] identity = new boolean[4];
    private int count;

    /** Places {@code what} under {@code map} (its space → the level's); the map must not be singular. */
    void add(int what, Affine map) {
        if (count == target.length) {
            int cap = 2 * count;
            target = Arrays.copyOf(target, cap);
            toLevel = Arrays.copyOf(toLevel, 12 * cap);
            fromLevel = Arrays.copyOf(fromLevel, 12 * cap);
            identity = Arrays.copyOf(identity, cap);
        }
        boolean id = map.isIdentity();
        map.copyInto(toLevel, 12 * count);
        (id ? map : map.inverse()).copyInto(fromLevel, 12 * count);
        identity[count] = id;
        target[count++] = what;
    }

    int count() { return count; }

    /** What placement k places. */
    int target(int k) { return target[k]; }

    int[] targets() { return Arrays.copyOf(target, count); }

    /** The maps into the level, 12 doubles each (rows of the 3×4 matrix). */
    double[] toLevel() { return Arrays.copyOf(toLevel, 12 * count); }

    /** The inverse maps, 12 doubles each. */
    double[] fromLevel() { return Arrays.copyOf(fromLevel, 12 * count); }

    boolean[] identities() { return Arrays.copyOf(identity, count); }
}
