package rt.scene;

import java.util.List;

/**
 * An immutable scene, as the reader builds it and the renderer reads it. Surfaces refer to
 * {@link #vertices()} by index, triangles to {@link #materials()} by index; every index in it
 * is valid, every degenerate surface, bad reference and unknown instance has already been
 * left out (with a message).
 *
 * @param materials every material the input set, in input order (the initial one first): a
 *     triangle's material index points here
 */
public record Scene(Vertices vertices, List<Material> materials, Group root, List<Light> lights, Camera camera,
        Settings settings) {
    /**
     * Planes have no box to bound them, so every copy of a plane is copied out into the
     * world and tested by every ray: one model or the scene places at most this many (k
     * models that each instance the previous one twice would otherwise place 2^k planes from
     * a few lines). An instance whose planes would pass it is placed without them (see
     * {@link Instance#planes()}). Every ray tests every plane: at 512², 4000 planes add some
     * 3–4 s to a render, so this bounds what they can cost to seconds (docs/robustness.md).
     */
    public static final long MAX_PLACED_PLANES = 1L << 12;

    public Scene {
        materials = List.copyOf(materials);
        lights = List.copyOf(lights);
    }

    public Scene withCamera(Camera c) { return new Scene(vertices, materials, root, lights, c, settings); }

    public Scene withSettings(Settings s) { return new Scene(vertices, materials, root, lights, camera, s); }
}
