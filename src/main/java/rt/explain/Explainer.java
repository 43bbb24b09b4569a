package rt.explain;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import rt.accel.Provenance;
import rt.accel.SceneGeometry;
import rt.explain.PixelExplanation.Hit;
import rt.explain.PixelExplanation.LightTerm;
import rt.explain.PixelExplanation.Line;
import rt.explain.PixelExplanation.MaterialInForce;
import rt.explain.PixelExplanation.Occluder;
import rt.explain.PixelExplanation.Placement;
import rt.explain.PixelExplanation.Ray;
import rt.explain.PixelExplanation.Sample;
import rt.explain.PixelExplanation.ShadowRay;
import rt.explain.PixelExplanation.SourceRef;
import rt.math.Vec3;
import rt.parse.SourceMap;
import rt.render.PixelReplay;
import rt.render.RenderOptions;
import rt.render.Renderer;
import rt.render.ShadingProbe;
import rt.scene.Camera;
import rt.scene.Light;
import rt.scene.Material;
import rt.scene.Scene;
import rt.scene.Settings;

/**
 * Explains pixels of a scene: for any pixel, view and sampling, the ray tree behind its
 * colour ({@link PixelExplanation}). The values come from the renderer itself, replaying the
 * pixel through its own shading code with a probe attached ({@link PixelReplay}), so the
 * explanation is the render: its bytes are the bytes the render writes. This class only
 * names where things came from (input lines, via the geometry's {@link Provenance}) and
 * says in words why a term is what it is.
 *
 * <p>Built once per scene and options (it keeps an explaining copy of the scene's geometry
 * and acceleration structure); then {@link #explain} any pixel of any view. Not thread-safe.
 */
public final class Explainer {
    private final Camera camera;
    private final List<Light> lights;
    private final Settings settings;
    private final SourceMap sources;
    private final RenderOptions options;
    private final Renderer renderer;
    private final SceneGeometry geometry;
    private final Provenance provenance;
    // the replay of the last view, reused while the view stays (adaptive sampling renders it whole once)
    private PixelReplay replay;
    private Camera replayCamera;

    /** {@code options}: the render's mode, sampling and (for {@link #explain(int, int)}) size. */
    public Explainer(Scene scene, SourceMap sources, RenderOptions options) {
        this(Renderer.explaining(scene, options), scene, sources);
    }

    /**
     * Explains the renders of {@code renderer}, made {@link Renderer#explaining} from
     * {@code scene}, whose lights, settings and camera this keeps (not the scene itself).
     */
    public Explainer(Renderer renderer, Scene scene, SourceMap sources) {
        if (renderer.geometry().provenance() == null) throw new IllegalArgumentException("not an explaining renderer");
        this.camera = scene.camera();
        this.lights = List.copyOf(scene.lights());
        this.settings = scene.settings();
        this.sources = sources;
        this.options = renderer.options();
        this.renderer = renderer;
        this.geometry = renderer.geometry();
        this.provenance = geometry.provenance();
    }

    public RenderOptions options() { return options; }

    /** Pixel (x, y) of the render with the scene's camera, at the options' size and samples per pixel. */
    public PixelExplanation explain(int x, int y) {
        return explain(camera, options.width(), options.height(), options.samples(), x, y);
    }

    /** Pixel (x, y) of a render with this camera, size and samples per pixel (the most, when adaptive). */
    public PixelExplanation explain(Camera camera, int width, int height, int samples, int x, int y) {
        PixelReplay r = replay;
        if (r == null || !camera.equals(replayCamera) || r.width() != width || r.height() != height || r.samples() != samples) {
            r = replay = renderer.replay(camera, width, height, samples);
            replayCamera = camera;
        }
        TreeBuilder tree = new TreeBuilder();
        int rgb = r.trace(x, y, tree);
        return new PixelExplanation(x, y, width, height, options.mode(), samples, tree.samples, mean(tree.samples), rgb,
                r.adaptiveDecision(x, y));
    }

    /** The mean colour of the samples, summed in order as the uniform sampler sums them. */
    private static Vec3 mean(List<Sample> samples) {
        double r = 0, g = 0, b = 0;
        for (Sample s : samples) {
            r += s.ray().colour().x();
            g += s.ray().colour().y();
            b += s.ray().colour().z();
        }
        int n = samples.size();
        return n == 1 ? samples.get(0).ray().colour() : new Vec3(r / n, g / n, b / n);
    }

    private Line line(int line) {
        return line <= 0 ? Line.NONE : new Line(sources.localLine(line), sources.locate(line));
    }

    private SourceRef source(Provenance.Source s) {
        List<Placement> placed = new ArrayList<>();
        for (Provenance.Placed i : s.placedBy()) placed.add(new Placement(i.model(), line(i.line())));
        return new SourceRef(s.type(), line(s.line()), placed);
    }

    private static boolean same(rt.accel.Hit a, rt.accel.Hit b) {
        if (a.kind != b.kind || a.index != b.index || a.depth != b.depth) return false;
        if (a.kind == rt.accel.Hit.TRIANGLE && a.instance != b.instance) return false;
        return a.depth == 0 || a.level == b.level && java.util.Arrays.equals(a.path, 0, a.depth, b.path, 0, b.depth);
    }

    /** Builds the trees from the probe's calls, which nest as the rays do. */
    private final class TreeBuilder implements ShadingProbe {
        final List<Sample> samples = new ArrayList<>();
        int passes;
        private final Deque<RayBuilder> open = new ArrayDeque<>();
        private double sx, sy;

        @Override public void sample(double sx, double sy) {
            this.sx = sx;
            this.sy = sy;
        }

        @Override public void pass(double tolerance) {
            samples.clear(); // a second pass replaces the first's samples, as in the render
            passes++;
        }

        @Override public void stopped(ShadingProbe.Stop why, Vec3 rest) {
            RayBuilder r = open.peek();
            r.stop = why;
            r.rest = rest;
        }

        @Override public void ray(long depth, double weight, Vec3 origin, Vec3 direction) {
            open.push(new RayBuilder(depth, weight, origin, direction));
        }

        @Override public void hit(rt.accel.Hit hit, Vec3 point, Vec3 geometricNormal, Vec3 normal, boolean outside,
                int material, Vec3 ambient) {
            RayBuilder r = open.peek();
            r.rawHit = hit;
            r.ambient = ambient;
            boolean triangle = hit.kind == rt.accel.Hit.TRIANGLE;
            boolean curved = false;
            if (triangle) {
                double[] n = new double[12];
                geometry.triangleNormals(hit, n);
                curved = n[3] != 0 || n[4] != 0 || n[5] != 0;
            }
            Provenance.Source src = provenance.of(hit);
            r.hit = new Hit(source(src), hit.t, point, geometricNormal, normal, curved,
                    triangle ? new Vec3(hit.wa, hit.wb, hit.wc) : null, outside, material(material, src.material()));
            for (Light l : lights) r.lights.add(new LightBuilder(l));
        }

        /** The values the renderer used (its material table) and the lines that set them. */
        private MaterialInForce material(int index, Material m) {
            double[] a = geometry.materials;
            int o = index * SceneGeometry.MATERIAL_STRIDE;
            return new MaterialInForce(new Vec3(a[o], a[o + 1], a[o + 2]), new Vec3(a[o + 3], a[o + 4], a[o + 5]),
                    new Vec3(a[o + 6], a[o + 7], a[o + 8]), a[o + 9],
                    line(m.ambientLine()), line(m.diffuseLine()), line(m.specularLine()));
        }

        @Override public void light(int light, Vec3 l, double nl) {
            RayBuilder r = open.peek();
            r.current = r.lights.get(light);
            r.current.considered = true;
            r.current.l = l;
            r.current.nl = nl;
        }

        @Override public void shadowRay(Vec3 origin, Vec3 direction, double tMin, double tMax, boolean occluded,
                rt.accel.Hit occluder, List<rt.accel.Hit> excluded) {
            RayBuilder r = open.peek();
            List<Occluder> near = new ArrayList<>();
            for (rt.accel.Hit h : excluded) near.add(occluder(h, r.rawHit));
            r.current.shadow = new ShadowRay(origin, direction, tMin, tMax, occluded,
                    occluder == null ? null : occluder(occluder, r.rawHit), near);
        }

        private Occluder occluder(rt.accel.Hit h, rt.accel.Hit lit) {
            return new Occluder(source(provenance.of(h)), h.t, same(h, lit));
        }

        @Override public void diffuse(Vec3 term) { open.peek().current.diffuse = term; }

        @Override public void specular(double nh, Vec3 term) {
            LightBuilder l = open.peek().current;
            l.specular = term;
            l.nh = nh;
        }

        @Override public void colour(Vec3 sum, Vec3 colour) {
            Ray done = open.pop().build(sum, colour);
            RayBuilder parent = open.peek();
            if (parent != null) parent.reflection = done;
            else samples.add(new Sample(sx, sy, done));
        }
    }

    private final class RayBuilder {
        final long depth;
        final double weight;
        final Vec3 origin, direction;
        rt.accel.Hit rawHit;
        Hit hit;
        Vec3 ambient;
        final List<LightBuilder> lights = new ArrayList<>();
        LightBuilder current;
        Ray reflection;
        ShadingProbe.Stop stop;
        Vec3 rest;

        RayBuilder(long depth, double weight, Vec3 origin, Vec3 direction) {
            this.depth = depth;
            this.weight = weight;
            this.origin = origin;
            this.direction = direction;
        }

        Ray build(Vec3 sum, Vec3 colour) {
            List<LightTerm> terms = new ArrayList<>();
            for (LightBuilder l : lights) terms.add(l.build());
            String why = hit == null || reflection != null ? null : noReflection();
            return new Ray(depth, weight, origin, direction, hit, ambient, terms, reflection, why, sum, colour);
        }

        /** Why no mirror ray left this hit, in the terms of RTS-SPEC §3 and §5. */
        private String noReflection() {
            long m = settings.mirrorDepth(), limit = Math.min(m, Renderer.MAX_MIRROR_DEPTH);
            Vec3 ks = hit.material().ks();
            if (depth >= limit) {
                if (m == 0) return "mirror reflection is off (m = 0)";
                if (depth >= m) return "depth m = " + m + " reached";
                return "the bound of " + Renderer.MAX_MIRROR_DEPTH + " bounces reached";
            }
            if (stop == ShadingProbe.Stop.SETTLED) {
                return "the rest of the mirror chain can add at most " + ExplanationText.vec(rest)
                        + " to the pixel's colour: it cannot change its bytes (see docs/explain.md)";
            }
            if (ks.isZero()) return "k_s is zero: not a mirror";
            return "no mirror ray";
        }
    }

    private final class LightBuilder {
        final Light light;
        boolean considered;
        Vec3 l;
        double nl = Double.NaN, nh = Double.NaN;
        ShadowRay shadow;
        Vec3 diffuse = Vec3.ZERO, specular = Vec3.ZERO;

        LightBuilder(Light light) { this.light = light; }

        LightTerm build() {
            boolean faces = considered && nl > 0;
            return new LightTerm(light instanceof Light.Point ? "pl" : "dl", line(light.line()), light.intensity(), l, nl,
                    faces, shadow, diffuse, specular, nh, note(faces));
        }

        private String note(boolean faces) {
            Settings st = settings;
            if (!considered) {
                if (light.intensity() == 0) return "intensity 0: it lights nothing";
                if (!st.diffuse() && !st.specular()) return "diffuse and specular are both off (se): only the ambient term counts";
                return "the light is at the hit point itself: no direction to it";
            }
            if (!faces) return "faces away (n.l <= 0): no shadow ray, nothing added";
            if (shadow != null && shadow.occluded()) return "in shadow: nothing added";
            List<String> why = new ArrayList<>();
            if (!st.shadows()) why.add("shadows are off (se): no shadow ray");
            if (!st.diffuse()) why.add("diffuse is off (se)");
            if (!st.specular()) why.add("specular is off (se)");
            else if (Double.isNaN(nh)) why.add("n.h <= 0: no highlight");
            return why.isEmpty() ? "lit" : "lit; " + String.join("; ", why);
        }
    }
}
