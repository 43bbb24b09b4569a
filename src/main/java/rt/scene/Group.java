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
        return placed(this, new java.util.IdentityHashMap<>(), new java.util.IdentityHashMap<>());
    }

    /** Planes placed by this group, counting every instance's copies, held at Long.MAX_VALUE. */
    public long placedPlaneCount() { return planes(this, new java.util.IdentityHashMap<>()); }

    private static long placed(Group g, java.util.Map<Group, Long> known, java.util.Map<Group, Long> knownPlanes) {
        Long k = known.get(g);
        if (k != null) return k;
        long n = g.surfaces.size() + g.triangleCount();
        for (Instance i : g.instances) {
            long m = placed(i.model(), known, knownPlanes);
            if (!i.planes() && m != Long.MAX_VALUE) m -= planes(i.model(), knownPlanes);
            n += m;
            if (n < 0) n = Long.MAX_VALUE;
        }
        known.put(g, n);
        return n;
    }

    private static long planes(Group g, java.util.Map<Group, Long> known) {
        Long k = known.get(g);
        if (k != null) return k;
        long n = 0;
        for (Surface s : g.surfaces) if (s instanceof Plane) n++;
        for (Instance i : g.instances) {
            if (i.planes()) n += planes(i.model(), known);
            if (n < 0) n = Long.MAX_VALUE;
        }
        known.put(g, n);
        return n;
    }
}
