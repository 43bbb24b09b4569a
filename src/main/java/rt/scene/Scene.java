package rt.scene;

import java.util.List;

/**
 * An immutable scene, as the reader builds it and the renderer reads it. Surfaces refer to
 * {@link #vertices()} by index; every index in it is valid, every degenerate surface, bad
 * reference and unknown instance has already been left out (with a message).
 */
public record Scene(Vertices vertices, Group root, List<Light> lights, Camera camera, Settings settings) {
    public Scene {
        lights = List.copyOf(lights);
    }

    public Scene withCamera(Camera c) { return new Scene(vertices, root, lights, c, settings); }

    public Scene withSettings(Settings s) { return new Scene(vertices, root, lights, camera, s); }
}
