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

    /** Surfaces (spheres, planes and triangles) placed by this group, counting every instance's copies. */
    public long placedSurfaceCount() {
        long n = surfaces.size() + triangleCount();
        for (Instance i : instances) n += i.model().placedSurfaceCount();
        return n;
    }
}
