package rt.tools;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.fail;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.regex.Pattern;
import rt.math.Vec3;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.render.Image;
import rt.render.Mode;
import rt.render.RenderOptions;
import rt.render.Renderer;
import rt.scene.Material;
import rt.scene.Plane;
import rt.scene.Scene;
import rt.scene.Surface;
import rt.scene.Triangles;

/** Test helpers for staged scenes: running the generator, checking the numbers, rendering, finding the model's pixels. */
final class StagedScenes {
    private StagedScenes() {}

    record Run(int rc, String out, String err) {
        String rts() {
            assertThat(rc).as(err).isZero();
            return out;
        }
    }

    static Run generate(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        int rc = Generate.run(args, new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        return new Run(rc, out.toString(StandardCharsets.US_ASCII), err.toString(StandardCharsets.UTF_8));
    }

    static Path write(Path dir, String name, String text) throws IOException {
        Path p = dir.resolve(name);
        Files.writeString(p, text, StandardCharsets.UTF_8);
        return p;
    }

    /** The seed's number: an optional sign, 1–4 digits, optionally '.' and 1–4 digits (RTS-SPEC §1). */
    static final Pattern SEED_NUMBER = Pattern.compile("[+-]?\\d{1,4}(\\.\\d{1,4})?");
    static final Pattern INDEX = Pattern.compile("\\d+");

    /** Every field of every line is of the seed's format: numbers 4.4 digits, indices and p non-negative integers. */
    static void assertSeedFormat(String rts) {
        int n = 0;
        for (String line : rts.split("\n", -1)) {
            n++;
            if (line.isEmpty() || line.startsWith("##")) continue;
            String[] f = line.split(" ");
            String shape = switch (f[0]) {
                case "vv" -> "NNNNNN";
                case "am", "dm" -> "NNN";
                case "sm" -> "NNNP";
                case "se" -> "FFFIN";
                case "pl" -> "IN";
                case "ts" -> "III";
                case "ps", "cc", "ss", "rv" -> "I";
                default -> null;
            };
            if (shape == null) fail("line " + n + ": unexpected line type: " + line);
            assertThat(f).as("line %d: %s", n, line).hasSize(shape.length() + 1);
            for (int k = 0; k < shape.length(); k++) {
                String v = f[k + 1];
                boolean ok = switch (shape.charAt(k)) {
                    case 'N' -> SEED_NUMBER.matcher(v).matches();
                    case 'I' -> INDEX.matcher(v).matches();
                    case 'P' -> INDEX.matcher(v).matches() && Integer.parseInt(v) >= 1 && Integer.parseInt(v) <= 128;
                    default -> v.length() == 1;
                };
                if (!ok) fail("line " + n + ": field " + (k + 1) + " '" + v + "' is not of the seed's format: " + line);
            }
        }
    }

    /** The scene, read without a single diagnostic. */
    static Scene read(String rts) {
        ReadResult r = SceneReader.read(rts);
        assertThat(r.diagnostics()).as("the reader's messages on the staged scene").isEmpty();
        return r.scene();
    }

    /**
     * A staged scene ready to look at: its renderer, and two for finding the model's pixels.
     * Those render it without mirror reflection, the model (every triangle) once black and
     * once ambient grey (k_a 1, nothing else); the ground, its shadows and the sky are the
     * same in both, so the pixels that differ are where the model is seen directly. Each
     * renderer builds its BVH once for all the sizes asked for.
     */
    static final class Views {
        final Scene scene;
        private final Renderer picture, dark, grey;
        private final java.util.Map<String, boolean[]> masks = new java.util.HashMap<>();

        Views(String rts, Mode mode) {
            scene = read(rts);
            picture = renderer(scene, mode);
            dark = renderer(repainted(scene, Vec3.ZERO), Mode.REFERENCE);
            grey = renderer(repainted(scene, new Vec3(1, 1, 1)), Mode.REFERENCE);
        }

        Image image(int w, int h) { return render(picture, w, h); }

        boolean[] modelMask(int w, int h) {
            return masks.computeIfAbsent(w + "x" + h, k -> {
                Image a = render(dark, w, h), b = render(grey, w, h);
                boolean[] mask = new boolean[w * h];
                for (int i = 0; i < mask.length; i++) mask[i] = a.rgb()[i] != b.rgb()[i];
                return mask;
            });
        }

        private Image render(Renderer r, int w, int h) { return r.render(scene.camera(), w, h, 1, () -> false, tiles -> { }); }

        private static Renderer renderer(Scene s, Mode mode) { return new Renderer(s, new RenderOptions(128, 128, 1, mode, 2)); }

        /** The scene with every triangle's material replaced (the ground, a plane, keeps its own). */
        private static Scene repainted(Scene s, Vec3 ambient) {
            Material m = new Material(ambient, Vec3.ZERO, Vec3.ZERO, 1);
            return new Scene(s.vertices(), Collections.nCopies(s.materials().size(), m), s.root(), s.lights(), s.camera(),
                    s.settings().withMirrorDepth(0));
        }
    }

    /** The bounding box of the mask's pixels: x0, y0, x1, y1 (inclusive), or null when empty. */
    static int[] box(boolean[] mask, int w, int h) {
        int x0 = w, y0 = h, x1 = -1, y1 = -1;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                if (!mask[y * w + x]) continue;
                x0 = Math.min(x0, x);
                y0 = Math.min(y0, y);
                x1 = Math.max(x1, x);
                y1 = Math.max(y1, y);
            }
        }
        return x1 < 0 ? null : new int[] {x0, y0, x1, y1};
    }

    /**
     * The model is in the picture at W×H: it fills one dimension to at least {@code fill}
     * and keeps at least {@code border} pixels from every edge.
     */
    static void assertFramed(Views v, int w, int h, double fill, int border) {
        int[] b = box(v.modelMask(w, h), w, h);
        assertThat(b).as("model pixels at %dx%d", w, h).isNotNull();
        assertThat(b[0]).as("left margin at %dx%d", w, h).isGreaterThanOrEqualTo(border);
        assertThat(b[1]).as("top margin at %dx%d", w, h).isGreaterThanOrEqualTo(border);
        assertThat(w - 1 - b[2]).as("right margin at %dx%d", w, h).isGreaterThanOrEqualTo(border);
        assertThat(h - 1 - b[3]).as("bottom margin at %dx%d", w, h).isGreaterThanOrEqualTo(border);
        double fillX = (b[2] - b[0] + 1.0) / w, fillY = (b[3] - b[1] + 1.0) / h;
        assertThat(Math.max(fillX, fillY)).as("share of the frame the model spans at %dx%d", w, h).isGreaterThanOrEqualTo(fill);
    }

    static void assertFramed(String rts, int w, int h, double fill, int border) {
        assertFramed(new Views(rts, Mode.REFERENCE), w, h, fill, border);
    }

    /** Mean of the brightest channel over the pixels where {@code mask} is (or, with null, over all), 0–255. */
    static double mean(Image im, boolean[] mask) {
        double sum = 0;
        long n = 0;
        for (int i = 0; i < im.rgb().length; i++) {
            if (mask != null && !mask[i]) continue;
            int c = im.rgb()[i];
            sum += Math.max((c >> 16) & 255, Math.max((c >> 8) & 255, c & 255));
            n++;
        }
        return n == 0 ? 0 : sum / n;
    }

    /** One triangle of a scene's top level, as the tests look at it. */
    /** A triangle of a staged scene; its material's values only (the am/dm/sm lines that set them are left out). */
    record Triangle(int a, int b, int c, Material material, int line) {}

    static List<Triangle> triangles(Scene s) {
        List<Triangle> t = new ArrayList<>();
        for (Triangles tr : s.root().triangles()) {
            for (int i = 0; i < tr.count(); i++) {
                t.add(new Triangle(tr.corner(i, 0), tr.corner(i, 1), tr.corner(i, 2), s.materials().get(tr.material(i)).withoutLines(), tr.line(i)));
            }
        }
        return t;
    }

    static Plane ground(Scene s) {
        List<Plane> planes = new ArrayList<>();
        for (Surface x : s.root().surfaces()) if (x instanceof Plane p) planes.add(p);
        assertThat(planes).hasSize(1);
        return planes.get(0);
    }

    /** The lowest y of any triangle corner. */
    static double lowest(Scene s) {
        double y = Double.POSITIVE_INFINITY;
        for (Triangle t : triangles(s)) {
            for (int v : new int[] {t.a(), t.b(), t.c()}) y = Math.min(y, s.vertices().position(v).y());
        }
        return y;
    }

    /** The full check of a staged scene: seed-format numbers, a clean read, a ground touching the model, framed at three aspects, not black. */
    static Scene assertStagedWell(String rts) {
        assertSeedFormat(rts);
        Views v = new Views(rts, Mode.REFERENCE);
        Scene s = v.scene;
        assertThat(s.lights()).hasSize(2);
        assertThat(s.settings().shadows()).isTrue();
        assertThat(s.settings().mirrorDepth()).isEqualTo(1);
        Plane g = ground(s);
        assertThat(s.vertices().direction(g.vertex()).normalized().y()).isEqualTo(1.0);
        double gap = lowest(s) - s.vertices().position(g.vertex()).y();
        assertThat(gap).as("the ground touches the model's lowest point").isBetween(0.0, 0.0011);
        assertFramed(v, 128, 128, 0.4, 3);
        assertFramed(v, 128, 72, 0.75, 2);   // 16:9, the widest the default framing is for: one dimension nearly filled
        assertFramed(v, 72, 128, 0.25, 2);   // portrait: the horizontal share is the square's, the vertical one smaller
        Image im = v.image(128, 128);
        assertThat(mean(im, null)).as("the picture's mean level").isGreaterThan(30);
        assertThat(mean(im, v.modelMask(128, 128))).as("the model's mean level").isGreaterThan(60);
        return s;
    }
}
