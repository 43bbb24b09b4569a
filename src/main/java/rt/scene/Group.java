package rt.scene;

import java.util.List;

/**
 * A set of surfaces and of instances of other groups: the scene's top level, or the body of
 * a model. A model placed many times is one {@code Group} referenced by many
 * {@link Instance}s, so its surfaces are stored once.
 */
public record Group(List<Surface> surfaces, List<Instance> instances) {
    public Group {
        surfaces = List.copyOf(surfaces);
        instances = List.copyOf(instances);
    }

    /** Surfaces placed by this group, counting every instance's copies. */
    public long placedSurfaceCount() {
        long n = surfaces.size();
        for (Instance i : instances) n += i.model().placedSurfaceCount();
        return n;
    }
}
