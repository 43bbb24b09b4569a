package rt.scene;

import java.util.List;

/**
 * A set of surfaces and of instances of other groups: the scene's top level, or the body of
 * a model. Spheres and planes are records in {@link #surfaces()}; triangles, which a mesh has
 * by the million, are flat arrays in {@link #triangles()}, one {@link Triangles} per CMT. A
 * model placed many times is one {@code Group} referenced by many {@link Instance}s, so its
 * surfaces are stored once.
 */
public record Group(List<Surface> surfaces, List<Triangles> triangles, List<Instance> instances) {
    public Group {
        surfaces = List.copyOf(surfaces);
        triangles = List.copyOf(triangles);
        instances = List.copyOf(instances);
    }

    /** Triangles in this group itself, in all its {@link Triangles}. */
    public long triangleCount() {
        long n = 0;
        for (Triangles t : triangles) n += t.count();
        return n;
    }

    /**
     * Surfaces (spheres, planes and triangles) placed by this group, counting every
     * instance's copies, held at Long.MAX_VALUE; each model counted once, however often it is
     * placed, so nesting cannot make this walk long. An instance placed without its planes
     * counts its model's other surfaces.
     */
    public long placedSurfaceCount() {
        long[] c = placed(this, new java.util.IdentityHashMap<>());
        return saturated(c[0] + c[1]);
    }

    /** Planes placed by this group, counting every instance's copies, held at Long.MAX_VALUE. */
    public long placedPlaneCount() { return placed(this, new java.util.IdentityHashMap<>())[1]; }

    /** Spheres and triangles, and planes, that g places, each held at Long.MAX_VALUE; each model walked once. */
    private static long[] placed(Group g, java.util.Map<Group, long[]> known) {
        long[] k = known.get(g);
        if (k != null) return k;
        long bounded = g.triangleCount(), planes = 0;
        for (Surface s : g.surfaces) {
            if (s instanceof Plane) planes++;
            else bounded++;
        }
        for (Instance i : g.instances) {
            long[] m = placed(i.model(), known);
            bounded = saturated(bounded + m[0]);
            if (i.planes()) planes = saturated(planes + m[1]);
        }
        long[] c = {bounded, planes};
        known.put(g, c);
        return c;
    }

    /** A sum of two counts at most Long.MAX_VALUE each, held there rather than wrapping. */
    private static long saturated(long sum) { return sum < 0 ? Long.MAX_VALUE : sum; }
}
