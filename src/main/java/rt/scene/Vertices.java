package rt.scene;

import rt.math.Vec3;

/**
 * All vertices of the input, in input order, as one flat array of six doubles each
 * (x y z dx dy dz), so a million-vertex scene is one array and not a million objects.
 */
public final class Vertices {
    private final double[] data;
    private final int count;

    public Vertices(double[] data, int count) {
        if (data.length < count * 6) throw new IllegalArgumentException("vertex data too short");
        this.data = data;
        this.count = count;
    }

    public int count() { return count; }

    public Vec3 position(int i) { return new Vec3(data[6 * i], data[6 * i + 1], data[6 * i + 2]); }

    public Vec3 direction(int i) { return new Vec3(data[6 * i + 3], data[6 * i + 4], data[6 * i + 5]); }

    /**
     * The backing array itself, six doubles a vertex (x y z dx dy dz), shared rather than
     * copied so that the renderer's meshes need no second copy of a million vertices. Read
     * it; never write to it.
     */
    public double[] sharedArray() { return data; }

    /** Component k (0–5: x y z dx dy dz) of vertex i, without allocating. */
    public double component(int i, int k) { return data[6 * i + k]; }
}
