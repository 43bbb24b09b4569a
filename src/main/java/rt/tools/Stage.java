package rt.tools;

import java.io.IOException;
import java.io.Writer;
import rt.math.Vec3;
import rt.scene.Material;

/**
 * Stages an OBJ model as a complete RTS scene, ready to render or to open in the window:
 * the model scaled and set on the origin, a camera that frames it from a three-quarter view
 * above, a key and a fill light, a mildly reflective ground plane touching its lowest point,
 * shadows and one mirror bounce on.
 *
 * <p><b>Scale.</b> The seed's number format has at most 4 decimals and 4 integer digits
 * (RTS-SPEC §1), so another reader rounds every coordinate to a quantum of 10⁻⁴ and stops at
 * 9999.9999. The model is scaled by a power of ten (so the OBJ's own decimals carry over
 * exactly: 0.037830 × 1000 = 37.83) chosen as the smallest that makes its short edges (the
 * shortest 1 %) at least 1000 quanta long — a rounding error of at most 0.05 % of such an
 * edge, so facet normals move by less than 0.1° — and its largest extent at least 10 units;
 * but never more than makes the largest extent 1000 units, which leaves room for the camera
 * and lights (a few extents away) under 9999.9999. A model whose short edges cannot get 100
 * quanta within that (its short edges are below 10⁻⁵ of its size: more than ~10⁹ triangles,
 * or tiny features on a big part) gets a warning. The 1 % quantile rather than the minimum,
 * so that a few slivers of a scan do not dictate the scale; vertices closer than a quantum
 * merge, triangles that lose their area are left out and counted.
 *
 * <p>With {@code keepUnits} the model keeps its units and place, and the numbers get as many
 * decimals as its short edges need for the same 1000 quanta (at least 4); rt reads them
 * (the spec accepts any decimal), but a reader of the seed's format would round the mesh.
 * A note says so when it happens.
 */
final class Stage {
    /** How to stage: keep the model's units and position; the widest W/H picture the camera must fit. */
    record Options(boolean keepUnits, double widestAspect, double turn) {
        static final Options DEFAULT = new Options(false, 16.0 / 9, 0);
    }

    /** The model cannot be staged (no triangle with an area, or coordinates beyond double range). */
    static final class Unstageable extends Exception {
        Unstageable(String message) { super(message); }
    }

    static final double QUANTA_PER_SHORT_EDGE = 1000, MIN_QUANTA_PER_SHORT_EDGE = 100;
    static final double MIN_SIZE = 10, MAX_SIZE = 1000;
    /** Margin of the frame on each side, a fraction of its half-width (or half-height). */
    static final double MARGIN = 0.1;
    /** The view: from the front (+z) turned this far towards +x (the viewer's right), this far above the horizon. */
    static final double AZIMUTH = 35, ELEVATION = 25;
    static final double AMBIENT = 0.25;
    /**
     * Lights as (azimuth from the camera's, elevation), degrees: the key high on the viewer's left
     * (its shadow falls to the back right, in view), the fill low beside the camera (its shadow
     * hides behind the model). Both from the front, so the shadow terminator of smooth meshes
     * (facets shadowing each other where the light grazes) falls on the far side.
     */
    static final double[] KEY = {-60, 45}, FILL = {30, 20};
    static final double KEY_INTENSITY = 0.75, FILL_INTENSITY = 0.3;

    /** For a model without materials: a warm clay. k_s is also the mirror reflectance in RTS, so it stays small. */
    static final Material CLAY = new Material(new Vec3(0.82, 0.65, 0.5), new Vec3(0.82, 0.65, 0.5), new Vec3(0.06, 0.06, 0.06), 32);
    /** The ground: mid grey with a faint, sharp reflection; little ambient, so it fades to black at the horizon. */
    static final Material GROUND = new Material(new Vec3(0.15, 0.15, 0.16), new Vec3(0.55, 0.55, 0.57), new Vec3(0.15, 0.15, 0.15), 128);

    private Stage() {}

    /** Writes the staged scene for {@code model} (read from {@code source}) to {@code out}. */
    static void write(ObjModel model, String source, Options options, Writer out, Warnings warnings)
            throws IOException, Unstageable {
        ObjMesh mesh = model.mesh();
        Extent e = Extent.of(mesh);
        if (e == null) throw new Unstageable(source + ": no face to stage");
        double size = e.largestSide();
        if (!(size > 0) || !Double.isFinite(size) || !(e.shortEdge > 0)) {
            throw new Unstageable(source + ": " + (Double.isFinite(size) ? "all faces are degenerate (no area)"
                    : "coordinates too large to stage"));
        }
        double scale;
        int decimals;
        double[] origin;
        if (options.keepUnits()) {
            scale = 1;
            origin = new double[3];
            decimals = (int) Math.max(SceneText.SEED_DECIMALS, Math.min(15, Math.ceil(Math.log10(QUANTA_PER_SHORT_EDGE / e.shortEdge))));
        } else {
            scale = scale(size, e.shortEdge);
            decimals = SceneText.SEED_DECIMALS;
            // centred over the origin, the lowest point on y = 0
            origin = new double[] {(e.min[0] + e.max[0]) / 2, e.min[1], (e.min[2] + e.max[2]) / 2};
            double quanta = e.shortEdge * scale * 1e4;
            if (quanta < MIN_QUANTA_PER_SHORT_EDGE) {
                warnings.note(source + ": its short edges are " + Math.round(quanta) + " quanta (10^-4) long at the largest"
                        + " scale the format leaves room for; detail below that is lost to rounding");
            }
        }
        RtsMesh rts = new RtsMesh(mesh, model.materials(), origin, scale, decimals);
        if (rts.triangleCount == 0) throw new Unstageable(source + ": no triangle keeps an area once rounded to " + decimals + " decimals");
        if (rts.degenerate > 0) {
            warnings.note(source + ": " + rts.degenerate + " triangle(s) without area (once rounded to " + decimals
                    + " decimals) left out");
        }

        SceneText s = new SceneText(out, decimals, !options.keepUnits());
        String name = source.replaceAll("\\p{Cntrl}", "?"); // a comment is one line
        s.line("## " + name + " staged by rt.tools.Generate obj --stage: " + rts.triangleCount + " triangles, "
                + (options.keepUnits() ? "in the model's own units" : "scaled by " + plain(scale, 15) + " about its base centre"));
        s.line("## its short edges (the shortest 1 %) are at least " + plain(e.shortEdge * scale, decimals + 1) + " units, "
                + Math.round(e.shortEdge * scale * Math.pow(10, decimals)) + " quanta of the " + decimals + "-decimal numbers");
        s.line("## shadows on, one mirror bounce (the ground reflects a little), ambient " + AMBIENT);
        s.word("se d s a 1").num(AMBIENT).end();
        writeSetting(s, rts, options, decimals);
        rts.write(s, CLAY);
        s.flush();
        if (options.keepUnits() && s.beyondSeedFormat() > 0) {
            warnings.note(source + ": --keep-units: " + s.beyondSeedFormat() + " number(s) need more than the seed format's"
                    + " 4 decimals or 4 digits (up to " + decimals + " decimals here); rt reads them, other RTS readers may round them");
        }
    }

    /** Camera, lights and ground, on vertices 0–3. */
    private static void writeSetting(SceneText s, RtsMesh m, Options options, int decimals) throws IOException {
        double[] lo = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY};
        double[] hi = {Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
        for (int v = 0; v < m.vertexCount; v++) {
            for (int k = 0; k < 3; k++) {
                lo[k] = Math.min(lo[k], m.vertex[6 * v + k]);
                hi[k] = Math.max(hi[k], m.vertex[6 * v + k]);
            }
        }
        Vec3 centre = new Vec3((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
        double radius = new Vec3(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]).length() / 2;

        double azimuth = AZIMUTH + options.turn();
        Vec3 view = direction(azimuth, ELEVATION).times(-1);
        Vec3 d = round(view, decimals);
        Vec3 eye = round(Framing.eye(m.vertex, 6, m.vertexCount, d, options.widestAspect(), MARGIN, radius / 50), decimals);
        s.line("## camera: a three-quarter view from above; the model fills the frame but a margin at W:H up to "
                + plain(options.widestAspect(), 3) + " (--size), and every narrower picture");
        Generators.vertex(s, eye.x(), eye.y(), eye.z(), d.x(), d.y(), d.z());
        s.line("cc 0");
        s.line("## key light (upper left) and fill light (low, right of the camera)");
        light(s, centre, radius, azimuth + KEY[0], KEY[1], decimals);
        s.word("pl 1").num(KEY_INTENSITY).end();
        light(s, centre, radius, azimuth + FILL[0], FILL[1], decimals);
        s.word("pl 2").num(FILL_INTENSITY).end();
        // A face lying on the ground would fight it for the same hits (a flat model, a sheet at the
        // base): then the ground goes a hair lower, 10 quanta, far below what a picture resolves.
        double ground = m.minY();
        boolean flatBase = m.hasTriangleAtHeight(ground);
        if (flatBase) ground = SceneText.round(ground - 10 * Math.pow(10, -decimals), decimals);
        s.line(flatBase ? "## ground: 10 quanta under the model's flat base (faces on it would fight it for the same hits)"
                : "## ground: touches the model's lowest point");
        s.line("## the ground's k_s is also its mirror reflectance: it reflects 15 %");
        Generators.vertex(s, 0, ground, 0, 0, 1, 0);
        RtsMesh.materialLines(s, GROUND);
        s.line("ps 3");
        s.line("## the model");
    }

    private static void light(SceneText s, Vec3 centre, double radius, double azimuth, double elevation, int decimals)
            throws IOException {
        Vec3 p = round(centre.plus(direction(azimuth, elevation).times(4 * radius)), decimals);
        Generators.vertex(s, p.x(), p.y(), p.z(), 0, 0, 0);
    }

    /** The unit vector from the model towards a viewer at this azimuth (from +z towards +x) and elevation, degrees. */
    static Vec3 direction(double azimuth, double elevation) {
        double a = Math.toRadians(azimuth), e = Math.toRadians(elevation);
        return new Vec3(Math.cos(e) * Math.sin(a), Math.sin(e), Math.cos(e) * Math.cos(a));
    }

    private static Vec3 round(Vec3 v, int decimals) {
        return new Vec3(SceneText.round(v.x(), decimals), SceneText.round(v.y(), decimals), SceneText.round(v.z(), decimals));
    }

    /**
     * The power of ten for a model of largest side {@code size} whose short edges are
     * {@code shortEdge} long (see the class comment).
     */
    static double scale(double size, double shortEdge) {
        double want = Math.max(QUANTA_PER_SHORT_EDGE * 1e-4 / shortEdge, MIN_SIZE / size);
        int k = (int) Math.ceil(Math.log10(want) - 1e-9);
        int most = (int) Math.floor(Math.log10(MAX_SIZE / size) + 1e-9);
        return Math.pow(10, Math.min(k, most));
    }

    /** v for a comment: fixed point when that is short enough, else Java's notation. */
    private static String plain(double v, int decimals) {
        if (Math.abs(v) >= 1e15 || (v != 0 && Math.abs(v) < 1e-15)) return Double.toString(v);
        StringBuilder b = new StringBuilder();
        SceneText.appendFixed(b, v, decimals);
        return b.toString();
    }

    /** Bounding box of the positions the faces use, and the length of the short edges (1 % quantile). */
    record Extent(double[] min, double[] max, double shortEdge) {
        double largestSide() { return Math.max(max[0] - min[0], Math.max(max[1] - min[1], max[2] - min[2])); }

        /** Null when there is no face. */
        static Extent of(ObjMesh m) {
            if (m.cornerCount == 0) return null;
            double[] lo = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY};
            double[] hi = {Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
            // edge lengths binned by their power of two: a quantile in one pass, no sort
            int[] bins = new int[2 * 1100];
            long edges = 0;
            double[] p = m.pos;
            for (int c = 0; c < m.cornerCount; c++) {
                int a = 3 * m.cornerPos[c], b = 3 * m.cornerPos[c % 3 == 2 ? c - 2 : c + 1];
                for (int k = 0; k < 3; k++) {
                    lo[k] = Math.min(lo[k], p[a + k]);
                    hi[k] = Math.max(hi[k], p[a + k]);
                }
                double dx = p[b] - p[a], dy = p[b + 1] - p[a + 1], dz = p[b + 2] - p[a + 2];
                double len = Math.sqrt(dx * dx + dy * dy + dz * dz);
                if (len == Double.POSITIVE_INFINITY) len = Math.hypot(Math.hypot(dx, dy), dz); // squares beyond 1e308
                if (len > 0 && Double.isFinite(len)) {
                    bins[Math.getExponent(len) + 1100]++;
                    edges++;
                }
            }
            double shortEdge = 0;
            long need = Math.max(1, edges / 100), seen = 0;
            for (int i = 0; i < bins.length && edges > 0; i++) {
                seen += bins[i];
                if (seen >= need) {
                    shortEdge = Math.scalb(1.0, i - 1100); // the bin's lower end: errs towards the larger scale
                    break;
                }
            }
            return new Extent(lo, hi, shortEdge);
        }
    }
}
