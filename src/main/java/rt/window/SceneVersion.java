package rt.window;

import rt.explain.Explainer;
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
 * @param explainer explains its pixels, with the renderer's own geometry (a click in the view)
 */
record SceneVersion(long number, Renderer renderer, Camera camera, double step, Reading reading, Explainer explainer) {
    /**
     * Compiles {@code r}, which must hold a scene; slow for a big scene: never on the event
     * thread. The renderer is built {@link Renderer#explaining}: it renders the same bytes at
     * the same speed, and its geometry also knows the input line of each sphere and plane
     * (a list beside the flat arrays), so a click explains a pixel without a second build.
     */
    static SceneVersion compile(long number, Reading r, RenderOptions options) {
        Renderer renderer = Renderer.explaining(r.scene(), options);
        renderer.prepare();
        Camera c = r.scene().camera();
        return new SceneVersion(number, renderer, c, SceneExtent.defaultStep(c, SceneExtent.of(r.scene())), r.withoutScene(),
                new Explainer(renderer, r.scene(), r.sources()));
    }
}
