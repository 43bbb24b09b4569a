package rt.render;

import java.util.List;
import rt.accel.Hit;
import rt.math.Vec3;

/**
 * Watches the shading of one pixel, step by step, as the renderer computes it (see
 * {@link PixelReplay}): every value it receives is the renderer's own, so an explanation
 * built from them is the render, not a second computation that could drift from it.
 *
 * <p>The calls nest like the ray tree: {@link #ray} opens a ray and {@link #colour} closes
 * it; between them come {@link #hit} (unless the ray missed), then per light
 * {@link #light}, optionally {@link #shadowRay}, {@link #diffuse} and {@link #specular},
 * then possibly a nested mirror ray (depth + 1). The renderer evaluates a mirror chain from
 * its far end back, so the rays of one sample are all opened first, then {@link #stopped}
 * says why the chain ends, then the {@link #colour} calls close them, innermost first. A
 * pixel of N samples is N such trees, each announced by {@link #sample}; should its mean's
 * rounding be in doubt after a first {@link #pass}, a second pass traces them all again.
 */
public interface ShadingProbe {
    /** Why a mirror chain ends where it does. */
    enum Stop {
        /** The last ray met nothing. */
        MISS,
        /** The last hit is at depth m (or at the hard bound {@code Renderer.MAX_MIRROR_DEPTH}). */
        DEPTH,
        /** The last hit's k_s is zero: it casts no mirror ray. */
        NOT_A_MIRROR,
        /** The rest of the chain could no longer change what was asked of it (see {@code MirrorChain.settled}). */
        SETTLED
    }

    /**
     * A pixel of several samples starts a pass over them, each sample traced to within
     * {@code tolerance} of its exact colour; a second pass (to the arithmetic's resolution)
     * replaces the first's samples.
     */
    default void pass(double tolerance) {}

    /**
     * The chain of the current sample ends; with {@link Stop#SETTLED}, {@code rest} is how
     * much more per channel its unfollowed rest could add to the root's colour (else 0).
     */
    default void stopped(Stop why, Vec3 rest) {}

    /** The next primary ray is the sample through image position (sx, sy). */
    void sample(double sx, double sy);

    /**
     * A ray o + t·d is traced: the camera ray at depth 0, mirror rays below it; {@code weight}
     * is the product of the mirrors' largest k_s channel above it (1 for the camera ray).
     */
    void ray(long depth, double weight, Vec3 origin, Vec3 direction);

    /**
     * The ray's nearest hit (a copy): the point, the unit geometric normal and the shading
     * normal as used (both turned to face the ray; in reference mode a curved triangle's
     * shading normal is the unrenormalised blend), whether the ray met the surface's outside,
     * the material (an index into {@code SceneGeometry.materials}) and the ambient term k_a·I.
     */
    void hit(Hit hit, Vec3 point, Vec3 geometricNormal, Vec3 normal, boolean outside, int material, Vec3 ambient);

    /** Light {@code light} (an index into the scene's lights) lies along the unit l from the point; n·l as computed. */
    void light(int light, Vec3 l, double nl);

    /**
     * The shadow ray towards the last light: o + t·d for t in (tMin, tMax), and the
     * renderer's verdict. {@code occluder} is the nearest surface in that range (null when
     * none); {@code excluded} the surfaces at 0 < t ≤ tMin that the range left out, nearest
     * first (only when tMin > 0: reference mode's 0.001 rule). Both are found by extra
     * queries the render does not make.
     */
    void shadowRay(Vec3 origin, Vec3 direction, double tMin, double tMax, boolean occluded, Hit occluder, List<Hit> excluded);

    /** The last light's diffuse term k_d·I_L·(n·l), as added to the colour. */
    void diffuse(Vec3 term);

    /** The last light's specular term k_s·I_L·(n·h)^p, as added to the colour (only when n·h > 0). */
    void specular(double nh, Vec3 term);

    /** The ray's colour: the sum of its terms before clamping, and the clamped colour it returns. */
    void colour(Vec3 sum, Vec3 colour);
}
