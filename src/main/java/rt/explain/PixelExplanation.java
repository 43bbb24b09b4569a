package rt.explain;

import java.util.List;
import rt.math.Vec3;
import rt.render.Mode;
import rt.render.PixelReplay.Adaptive;

/**
 * Why a pixel has its colour: the ray tree of each of its samples, every value in it the
 * renderer's own (see {@link Explainer}), with the input lines each part came from. An
 * immutable tree of records, rendered as text by {@link ExplanationText} and as JSON by
 * {@link ExplanationJson}.
 *
 * @param x the pixel, 0,0 top left
 * @param width the image size the pixel belongs to
 * @param samplesPerPixel uniform sampling's count, or adaptive sampling's most
 * @param samples the ray tree of each sample, in the order the render traces them
 * @param mean the mean of the samples' colours (the colour itself with one sample)
 * @param rgb the pixel's value as the render writes it, 0xRRGGBB
 * @param adaptive how adaptive sampling treated the pixel; null with uniform sampling
 */
public record PixelExplanation(int x, int y, int width, int height, Mode mode, int samplesPerPixel,
        List<Sample> samples, Vec3 mean, int rgb, Adaptive adaptive) {
    public PixelExplanation {
        samples = List.copyOf(samples);
    }

    /** The bytes r, g, b of {@link #rgb}. */
    public int[] bytes() { return new int[] {rgb >> 16 & 0xff, rgb >> 8 & 0xff, rgb & 0xff}; }

    /** One sample: the image position its camera ray passes through, and that ray's tree. */
    public record Sample(double sx, double sy, Ray ray) {}

    /**
     * One traced ray (camera or mirror) and how its colour was made:
     * {@code colour = clamp(ambient + Σ_lights (diffuse + specular) + k_s ⊙ reflection.colour)},
     * summed in that order (per light: diffuse, then specular), as the renderer sums it.
     *
     * @param depth 0 for the camera ray, n for the n-th mirror bounce
     * @param weight the product of the largest k_s channel of the mirrors above this ray
     * @param direction the ray's direction as traced (not normalised)
     * @param hit the nearest hit, or null when the ray met nothing (then the colour is black)
     * @param ambient k_a·I, or null on a miss
     * @param lights every light of the scene, in input order (empty on a miss)
     * @param reflection the mirror ray, or null when none was cast ({@code noReflection} says why)
     * @param sum the colour before clamping
     * @param colour the clamped colour this ray returns
     */
    public record Ray(long depth, double weight, Vec3 origin, Vec3 direction, Hit hit, Vec3 ambient,
            List<LightTerm> lights, Ray reflection, String noReflection, Vec3 sum, Vec3 colour) {
        public Ray {
            lights = List.copyOf(lights);
        }

        /** "primary" (the camera ray) or "mirror". */
        public String kind() { return depth == 0 ? "primary" : "mirror"; }
    }

    /**
     * Where a ray met a surface.
     *
     * @param surface the surface line, and the instances that placed this copy of it
     * @param geometricNormal the unit facet (or sphere, plane) normal, turned to face the ray
     * @param normal the shading normal as the lighting used it, turned likewise; for a curved
     *     triangle in reference mode the unrenormalised blend of the corner normals
     * @param curved whether the surface is a curved triangle (shading normal blended from corner normals)
     * @param barycentric a triangle's weights of its corners a, b, c (null for spheres and planes)
     * @param outside whether the ray met the side the surface's normal points to (a sphere's
     *     outside); if not, both normals were flipped
     */
    public record Hit(SourceRef surface, double t, Vec3 point, Vec3 geometricNormal, Vec3 normal, boolean curved,
            Vec3 barycentric, boolean outside, MaterialInForce material) {}

    /** An input line (0 for none) and how messages name it: {@code FILE:LINE} or {@code rts:LINE}. */
    public record Line(int line, String at) {
        /** The material's initial value, set by no line. */
        public static final Line NONE = new Line(0, null);

        public boolean isNone() { return line == 0; }
    }

    /**
     * A surface and where it came from: its line type ({@code ss}, {@code ts}, {@code ps}),
     * its line, and the instances that placed this copy, outermost first (empty at the top level).
     */
    public record SourceRef(String type, Line line, List<Placement> placedBy) {
        public SourceRef {
            placedBy = List.copyOf(placedBy);
        }
    }

    /**
     * A model instance on the way to a surface: the model's name and the line that placed
     * it — its {@code io} line, or for a model shown where it is defined ({@code eo x}) its
     * {@code so} line.
     */
    public record Placement(String model, Line line) {}

    /** The material in force for a surface, with the am, dm and sm lines that set it ({@link Line#NONE}: the initial value). */
    public record MaterialInForce(Vec3 ka, Vec3 kd, Vec3 ks, double p, Line am, Line dm, Line sm) {}

    /**
     * One light's part in a hit's colour.
     *
     * @param type "pl" or "dl"
     * @param l the unit vector towards the light, or null when it was not considered
     * @param nl n·l, NaN when not considered
     * @param faces n·l > 0
     * @param shadow the shadow ray, or null when none was cast
     * @param diffuse the diffuse term added to the colour (0 when none)
     * @param specular the specular term added to the colour (0 when none)
     * @param nh n·h of the specular term, NaN when there is none
     * @param note why this light added what it did, in words
     */
    public record LightTerm(String type, Line line, double intensity, Vec3 l, double nl, boolean faces, ShadowRay shadow,
            Vec3 diffuse, Vec3 specular, double nh, String note) {
        /** Whether a shadow ray found the light blocked. */
        public boolean shadowed() { return shadow != null && shadow.occluded(); }
    }

    /**
     * A shadow ray o + t·d for t in (tMin, tMax) (tMax infinite for a directional light),
     * and the renderer's verdict.
     *
     * @param occluder the nearest surface in the range (null when the light is unblocked)
     * @param excluded surfaces at 0 < t ≤ tMin that the range left out (reference mode's 0.001 rule), nearest first
     */
    public record ShadowRay(Vec3 origin, Vec3 direction, double tMin, double tMax, boolean occluded,
            Occluder occluder, List<Occluder> excluded) {
        public ShadowRay {
            excluded = List.copyOf(excluded);
        }
    }

    /** A surface on a shadow ray, at ray parameter t; {@code self} when it is the very surface being lit. */
    public record Occluder(SourceRef surface, double t, boolean self) {}
}
