package rt.accel;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import rt.scene.Instance;
import rt.scene.Surface;
import rt.scene.Triangle;

/**
 * Where each primitive of a {@link SceneGeometry} came from: the surface line it was read
 * from and the chain of model instances ({@code io} lines) that placed that copy. Recorded
 * only for geometry built with {@link SceneGeometry#withProvenance} (explaining a pixel): a
 * render keeps none of it, so a 10⁶-triangle scene costs nothing more to render.
 */
public final class Provenance {
    /** One copy's source: the surface, and the instances that placed it, outermost first (empty at the top level). */
    public record Source(Surface surface, List<Instance> placedBy) {}

    /** A placement chain, innermost instance first, sharing its outer part with its siblings. */
    record Chain(Instance instance, Chain outer) {
        static List<Instance> list(Chain c) {
            List<Instance> out = new ArrayList<>();
            for (; c != null; c = c.outer) out.add(c.instance);
            Collections.reverse(out);
            return List.copyOf(out);
        }
    }

    final List<Surface> spheres = new ArrayList<>(), planes = new ArrayList<>();
    final List<Chain> sphereChains = new ArrayList<>(), planeChains = new ArrayList<>(), instanceChains = new ArrayList<>();
    /** Per mesh: its triangles in mesh order; per instance: its mesh's. */
    final List<Triangle[]> meshTriangles = new ArrayList<>(), instanceTriangles = new ArrayList<>();

    Provenance() {}

    /** The source of sphere {@code i}. */
    public Source sphere(int i) { return new Source(spheres.get(i), Chain.list(sphereChains.get(i))); }

    /** The source of plane {@code i}. */
    public Source plane(int i) { return new Source(planes.get(i), Chain.list(planeChains.get(i))); }

    /** The source of triangle {@code tri} of mesh instance {@code inst} (as a {@link Hit} names it). */
    public Source triangle(int inst, int tri) {
        return new Source(instanceTriangles.get(inst)[tri], Chain.list(instanceChains.get(inst)));
    }

    /** The source of the primitive a hit names: {@link Hit#kind}, {@link Hit#index}, {@link Hit#instance}. */
    public Source of(int kind, int index, int instance) {
        return switch (kind) {
            case Hit.SPHERE -> sphere(index);
            case Hit.PLANE -> plane(index);
            default -> triangle(instance, index);
        };
    }
}
