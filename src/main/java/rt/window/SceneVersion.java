package rt.window;

import rt.render.RenderOptions;
import rt.render.Renderer;
import rt.scene.Camera;

/**
 * A reading the window renders, compiled (acceleration structure built), numbered 1, 2, … in
 * the order the window takes them up; every frame carries the number of the version it was
 * rendered from.
 *
 * @param camera the scene's own camera (its {@code cc} line, or the default)
 * @param step the first move step for that camera ({@link SceneExtent#defaultStep})
 * @param reading its messages (the scene itself is let go once compiled)
 */
record SceneVersion(long number, Renderer renderer, Camera camera, double step, Reading reading) {
    /** Compiles {@code r}, which must hold a scene; slow for a big scene: never on the event thread. */
    static SceneVersion compile(long number, Reading r, RenderOptions options) {
        Renderer renderer = new Renderer(r.scene(), options);
        renderer.prepare();
        Camera c = r.scene().camera();
        return new SceneVersion(number, renderer, c, SceneExtent.defaultStep(c, SceneExtent.of(r.scene())), r.withoutScene());
    }
}
