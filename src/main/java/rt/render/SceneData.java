package rt.render;

import java.util.Arrays;
import java.util.List;
import rt.accel.Bvh;
import rt.accel.Intersector;
import rt.accel.SceneGeometry;
import rt.scene.Light;
import rt.scene.Scene;
import rt.scene.Settings;

/**
 * A scene compiled for rendering: world-space geometry, its acceleration structure, the lights
 * as flat arrays (lights of intensity 0 dropped: they cannot light anything), and the
 * settings as plain fields. Immutable and shared by all threads; independent of the camera,
 * so moving the view re-uses it.
 */
final class SceneData {
    final SceneGeometry geometry;
    private volatile Bvh bvh;
    final boolean precise, diffuse, specular, shadows;
    final double ambient;
    final long maxDepth;
    final int lightCount;
    final boolean[] lightIsPoint;
    /** Per light: the position of a point light, the unit direction towards a directional one. */
    final double[] lightVector;
    final double[] lightIntensity;
    /** Per light: its index in the scene's list (lights of intensity 0 are left out here). */
    final int[] lightSource;
    private long bvhBuildNanos;
    /**
     * True except in tests: false casts every ray the work-skipping rules avoid (shadow
     * rays that cannot matter, mirror rays of k_s = 0, lights of intensity 0, the light
     * loop of an ambient-only scene) and ignores the result, to prove the skips change no byte.
     */
    final boolean skipWork;

    SceneData(Scene scene, Mode mode) { this(scene, mode, true, false); }

    SceneData(Scene scene, Mode mode, boolean skipWork) { this(scene, mode, skipWork, false); }

    /** {@code provenance}: the geometry also records where each primitive came from (explaining pixels). */
    SceneData(Scene scene, Mode mode, boolean skipWork, boolean provenance) {
        this(scene, mode, skipWork, provenance, SceneGeometry.FLATTEN_ALL, SceneGeometry.FLATTEN_SMALL);
    }

    /** With the geometry's levels chosen by {@code flattenAll} and {@code flattenSmall} (see {@link SceneGeometry#of(Scene, long, long)}). */
    SceneData(Scene scene, Mode mode, boolean skipWork, boolean provenance, long flattenAll, long flattenSmall) {
        this.skipWork = skipWork;
        geometry = provenance ? SceneGeometry.withProvenance(scene, flattenAll, flattenSmall)
                : SceneGeometry.of(scene, flattenAll, flattenSmall);
        Settings st = scene.settings();
        precise = mode == Mode.PRECISE;
        diffuse = st.diffuse();
        specular = st.specular();
        shadows = st.shadows();
        ambient = st.ambient();
        maxDepth = Math.min(st.mirrorDepth(), Renderer.MAX_MIRROR_DEPTH);
        List<Light> all = scene.lights();
        int[] source = new int[all.size()];
        int n = 0;
        for (int k = 0; k < all.size(); k++) if (all.get(k).intensity() > 0 || !skipWork) source[n++] = k;
        lightCount = n;
        lightSource = Arrays.copyOf(source, n);
        lightIsPoint = new boolean[lightCount];
        lightVector = new double[3 * lightCount];
        lightIntensity = new double[lightCount];
        for (int i = 0; i < lightCount; i++) {
            Light l = all.get(lightSource[i]);
            lightIntensity[i] = l.intensity();
            if (l instanceof Light.Point p) {
                lightIsPoint[i] = true;
                lightVector[3 * i] = p.position().x();
                lightVector[3 * i + 1] = p.position().y();
                lightVector[3 * i + 2] = p.position().z();
            } else if (l instanceof Light.Directional d) {
                lightVector[3 * i] = -d.direction().x();
                lightVector[3 * i + 1] = -d.direction().y();
                lightVector[3 * i + 2] = -d.direction().z();
            }
        }
    }

    /**
     * The BVHs, built on first use rather than with the rest: by then the caller can have
     * let go of the {@link Scene} (whose surface records a big mesh no longer needs), so
     * the build's scratch memory does not add to theirs.
     */
    Bvh acceleration() {
        Bvh a = bvh;
        if (a != null) return a;
        synchronized (this) {
            if (bvh == null) {
                long start = System.nanoTime();
                bvh = Intersector.accelerate(geometry);
                bvhBuildNanos = System.nanoTime() - start + geometry.meshBuildNanos();
            }
            return bvh;
        }
    }

    /** Time the BVH build took (0 before it). */
    synchronized long bvhBuildNanos() { return bvhBuildNanos; }
}
