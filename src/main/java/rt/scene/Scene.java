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
    public Scene {
        materials = List.copyOf(materials);
        lights = List.copyOf(lights);
    }

    public Scene withCamera(Camera c) { return new Scene(vertices, materials, root, lights, c, settings); }

    public Scene withSettings(Settings s) { return new Scene(vertices, materials, root, lights, camera, s); }
}
