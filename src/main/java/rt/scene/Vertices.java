package rt.scene;

import rt.math.Vec3;

/**
 * All vertices of the input, in input order, six doubles each (x y z dx dy dz) in one
 * {@link DoubleChunks}, so a million-vertex scene is a few dozen arrays rather than a million
 * objects, and reading it never copies it.
 */
public final class Vertices {
    private final DoubleChunks data;
    private final int count;

    public Vertices(DoubleChunks data, int count) {
        if (data.size() < count * 6) throw new IllegalArgumentException("vertex data too short");
        this.data = data;
        this.count = count;
    }

    public int count() { return count; }

    public Vec3 position(int i) { return new Vec3(component(i, 0), component(i, 1), component(i, 2)); }

    public Vec3 direction(int i) { return new Vec3(component(i, 3), component(i, 4), component(i, 5)); }

    /** Component k (0–5: x y z dx dy dz) of vertex i, without allocating. */
    public double component(int i, int k) { return data.get(6 * i + k); }
}
