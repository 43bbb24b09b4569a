package rt.accel;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import rt.scene.Instance;
import rt.scene.Material;
import rt.scene.Plane;
import rt.scene.Sphere;
import rt.scene.Surface;

/**
 * Where each primitive of a {@link SceneGeometry} came from: its line type and input line,
 * the material in force there (with the lines that set it), and the chain of model
 * instances ({@code io} lines) that placed that copy. Recorded only for geometry built with
 * {@link SceneGeometry#withProvenance} (explaining a pixel): a render keeps none of it.
 * Triangles need nothing recorded: their lines and materials stay in the scene model, which
 * the geometry reaches from a hit's mesh-order index (meshes are kept in BVH leaf order).
 */
public final class Provenance {
    /**
     * One copy's source: its line type ({@code ss}, {@code ps}, {@code ts}), input line, the
     * material in force there, and the instances that placed it, outermost first (empty at
     * the top level).
     */
    public record Source(String type, int line, Material material, List<Placed> placedBy) {}

    /** One model instance on the way to a primitive: the model's name and the line that placed it. */
    public record Placed(String model, int line) {}

    /**
     * A placement chain, innermost instance first, sharing its outer part with its siblings;
     * names and lines only, so that it keeps no model of the scene alive.
     */
    record Chain(Placed placed, Chain outer) {
        Chain(Instance i, Chain outer) { this(new Placed(i.name(), i.line()), outer); }

        static List<Placed> list(Chain c) {
            List<Placed> out = new ArrayList<>();
            for (; c != null; c = c.outer) out.add(c.placed);
            Collections.reverse(out);
            return List.copyOf(out);
        }
    }

    private final List<Material> sceneMaterials;
    final List<Sphere> spheres = new ArrayList<>();
    final List<Plane> planes = new ArrayList<>();
    final List<Chain> sphereChains = new ArrayList<>(), planeChains = new ArrayList<>(), instanceChains = new ArrayList<>();
    /** Per child instance of this level: the instances from the level's root to it, the child's own io line first. */
    final List<Chain> childChains = new ArrayList<>();
    SceneGeometry geometry; // set once built

    Provenance(List<Material> sceneMaterials) { this.sceneMaterials = sceneMaterials; }

    /**
     * The source of the primitive a hit names, in whatever level it lies: the instances that
     * placed it are those of the path's child instances, level by level, then the level's own.
     */
    public Source of(Hit h) {
        if (h.depth == 0) return of(h.kind, h.index, h.instance);
        List<Placed> chain = new ArrayList<>();
        SceneGeometry g = geometry;
        for (int k = 0; k < h.depth; k++) {
            chain.addAll(Chain.list(g.provenance().childChains.get(h.path[k])));
            g = g.childLevel[h.path[k]];
        }
        Source s = g.provenance().of(h.kind, h.index, h.instance);
        chain.addAll(s.placedBy());
        return new Source(s.type(), s.line(), s.material(), List.copyOf(chain));
    }

    /** The source of the world's primitive: {@link Hit#kind}, {@link Hit#index}, {@link Hit#instance}. */
    public Source of(int kind, int index, int instance) {
        return switch (kind) {
            case Hit.SPHERE -> surface("ss", spheres.get(index), sphereChains.get(index));
            case Hit.PLANE -> surface("ps", planes.get(index), planeChains.get(index));
            default -> new Source("ts", geometry.triangleLine(instance, index),
                    sceneMaterials.get(geometry.triangleMaterial(instance, index)), Chain.list(instanceChains.get(instance)));
        };
    }

    private static Source surface(String type, Surface s, Chain chain) {
        return new Source(type, s.line(), s.material(), Chain.list(chain));
    }
}
