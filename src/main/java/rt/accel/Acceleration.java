package rt.accel;

/**
 * The bounding volume hierarchies of a {@link SceneGeometry}: one per mesh with at least
 * {@link Intersector#BVH_THRESHOLD} triangles, in the mesh's own space, and one over the
 * top-level primitives (spheres and mesh instances) when there are that many. A null tree
 * means that level is searched linearly. Immutable, shared by all threads.
 */
public final class Acceleration {
    final Bvh top;
    final Bvh[] meshes;

    Acceleration(Bvh top, Bvh[] meshes) {
        this.top = top;
        this.meshes = meshes;
    }

    /** Nodes in all the trees. */
    public int nodeCount() {
        int n = top == null ? 0 : top.nodeCount;
        for (Bvh b : meshes) if (b != null) n += b.nodeCount;
        return n;
    }
}
