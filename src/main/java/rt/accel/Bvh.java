package rt.accel;

/**
 * The bounding volume hierarchies of a {@link SceneGeometry}: a {@link BvhTree} per mesh, in
 * the mesh's own space, and one over the top-level primitives (spheres and mesh instances).
 * A null tree means that level is searched linearly ({@link Intersector#accelerate} leaves
 * levels below {@link Intersector#BVH_THRESHOLD} primitives without one). Immutable, shared
 * by all threads.
 */
public final class Bvh {
    final BvhTree top;
    final BvhTree[] meshes;

    Bvh(BvhTree top, BvhTree[] meshes) {
        this.top = top;
        this.meshes = meshes;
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
        return n;
    }
}
