package rt.accel;

/**
 * The bounding volume hierarchies of a {@link SceneGeometry}: a {@link BvhTree} per mesh, in
 * the mesh's own space, one over the world's primitives (spheres, mesh instances and child
 * instances), and one per nested level in its space.
 * A null tree means that level is searched linearly ({@link Intersector#accelerate} leaves
 * levels below {@link Intersector#BVH_THRESHOLD} primitives without one). Immutable, shared
 * by all threads.
 */
public final class Bvh {
    final BvhTree top;
    final BvhTree[] meshes;
    /** Per nested level (by its id; null at 0, the world's is {@link #top}): the tree over its primitives, or null. */
    final BvhTree[] levels;

    Bvh(BvhTree top, BvhTree[] meshes, BvhTree[] levels) {
        this.top = top;
        this.meshes = meshes;
        this.levels = levels;
    }

    /** Trees for every level that has a primitive, whatever its size (tests, benchmarks). */
    public static Bvh build(SceneGeometry g) { return Intersector.accelerate(g, 1); }

    /**
     * The SAH cost ({@link BvhTree#sahCost}) of the mesh trees, each weighted by its share of
     * the stored triangles (for one mesh: its tree's cost); NaN when no mesh has a tree.
     */
    public double meshSahCost() {
        double sum = 0;
        long triangles = 0;
        for (BvhTree b : meshes) {
            if (b == null) continue;
            sum += b.sahCost() * b.primitives.length;
            triangles += b.primitives.length;
        }
        return triangles == 0 ? Double.NaN : sum / triangles;
    }

    /** Nodes in all the trees. */
    public int nodeCount() {
        int n = top == null ? 0 : top.nodeCount;
        for (BvhTree b : meshes) if (b != null) n += b.nodeCount;
        for (BvhTree b : levels) if (b != null) n += b.nodeCount;
        return n;
    }
}
