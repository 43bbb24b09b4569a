package rt.explain;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.stream.Stream;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.ShrinkingMode;
import net.jqwik.api.constraints.LongRange;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.parse.SourceInput;
import rt.render.Image;
import rt.render.Mode;
import rt.render.RenderOptions;
import rt.render.Renderer;

/**
 * The explanation is the render (issue 11, "Done when"): for thousands of random pixels of
 * the course scenes (scenes/course, and ../shared/reference where it exists, or the folder
 * {@code -Drt.reference=DIR} names), the bundled
 * scenes and generated scenes ({@link LitScenes}), in both modes and with uniform and
 * adaptive sampling, the explained rgb is the rendered pixel, and in the JSON document every
 * ray's colour is exactly clamp(ambient + Σ(diffuse + specular) + k_s ⊙ reflection.colour),
 * summed in the renderer's order, read back from the JSON's numbers.
 */
class ExplainMatchesRenderTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    static Stream<Arguments> courseAndBundledScenes() throws IOException {
        List<Arguments> out = new ArrayList<>();
        // -Drt.reference=DIR: the course's folder when it is not at ../shared/reference (a worktree elsewhere)
        Path reference = Path.of(System.getProperty("rt.reference", Path.of("..", "shared", "reference").toString()));
        for (Path dir : new Path[] {Path.of("scenes", "course"), reference, Path.of("scenes")}) {
            if (!Files.isDirectory(dir)) continue;
            try (Stream<Path> files = Files.list(dir)) {
                for (Path f : files.filter(p -> p.toString().endsWith(".rts")).sorted().toList()) {
                    for (Mode m : Mode.values()) out.add(Arguments.of(f, m));
                }
            }
        }
        return out.stream();
    }

    /** 60 random pixels of each scene (at 160x120, a size with its own aspect ratio), in each mode. */
    @ParameterizedTest(name = "{0} {1}")
    @MethodSource("courseAndBundledScenes")
    void courseAndBundledScenePixelsAreTheRender(Path file, Mode mode) throws IOException {
        ReadResult read;
        try (SourceInput in = SourceInput.open(List.of(file))) {
            read = SceneReader.read(in);
        }
        RenderOptions options = new RenderOptions(160, 120, 1, mode, 2);
        check(read, options, 60, file.hashCode());
    }

    /** Generated scenes, 16 random pixels each, in both modes. */
    @Property(tries = 120, shrinking = ShrinkingMode.OFF)
    void generatedScenePixelsAreTheRender(@ForAll @LongRange(min = 0, max = 1L << 40) long seed) {
        ReadResult read = SceneReader.read(LitScenes.scene(seed));
        for (Mode mode : Mode.values()) check(read, new RenderOptions(40, 30, 1, mode, 1), 16, seed);
    }

    /** With 4 samples per pixel, and adaptive sampling: every sample's tree holds, and the bytes are the render's. */
    @Property(tries = 25, shrinking = ShrinkingMode.OFF)
    void sampledPixelsAreTheRender(@ForAll @LongRange(min = 0, max = 1L << 40) long seed) {
        ReadResult read = SceneReader.read(LitScenes.scene(seed));
        Mode mode = seed % 2 == 0 ? Mode.REFERENCE : Mode.PRECISE;
        check(read, new RenderOptions(24, 20, 4, mode, 1), 8, seed);
        check(read, new RenderOptions(24, 20, 16, mode, 1).withAdaptive(seed % 3 == 0 ? 0.5 : 2), 8, seed);
    }

    private static void check(ReadResult read, RenderOptions options, int pixels, long seed) {
        Image image = new Renderer(read.scene(), options).render(read.scene().camera());
        Explainer explainer = new Explainer(read.scene(), read.sources(), options);
        SplittableRandom r = new SplittableRandom(seed);
        for (int k = 0; k < pixels; k++) {
            int x = r.nextInt(options.width()), y = r.nextInt(options.height());
            PixelExplanation e = explainer.explain(x, y);
            String where = "pixel (" + x + ", " + y + ") " + options;
            assertThat(hex(e.rgb())).as(where).isEqualTo(hex(image.get(x, y)));
            JsonNode doc = parse(ExplanationJson.of(e));
            int[] b = {image.get(x, y) >> 16 & 0xff, image.get(x, y) >> 8 & 0xff, image.get(x, y) & 0xff};
            for (int c = 0; c < 3; c++) assertThat(doc.get("rgb").get(c).asInt()).as(where).isEqualTo(b[c]);
            int expected = options.adaptive() ? 1 << (2 * e.adaptive().level()) : options.samples();
            assertThat(doc.get("samples").size()).as(where).isEqualTo(expected);
            try {
                for (JsonNode ray : doc.get("samples")) checkRay(ray, 0, where);
            } catch (AssertionError failed) {
                throw new AssertionError(failed.getMessage() + "\n" + ExplanationText.of(e), failed);
            }
            if (!options.adaptive()) { // uniform sampling: rgb = round(255·mean), the mean as the sampler sums it
                for (int c = 0; c < 3; c++) assertThat((int) (255 * doc.get("mean").get(c).asDouble() + 0.5)).as(where).isEqualTo(b[c]);
            }
        }
    }

    /** colour = clamp(ambient + Σ(diffuse + specular) + k_s ⊙ reflection.colour), in the renderer's order, for this ray and below. */
    private static void checkRay(JsonNode ray, int depth, String where) {
        assertThat(ray.get("depth").asInt()).as(where).isEqualTo(depth);
        assertThat(ray.get("kind").asText()).isEqualTo(depth == 0 ? "primary" : "mirror");
        double[] sum = new double[3];
        JsonNode hit = ray.get("hit");
        if (hit.isNull()) {
            assertThat(ray.get("lights").size()).isZero();
            assertThat(ray.get("reflection").isNull()).isTrue();
        } else {
            assertThat(hit.get("line").asInt()).as(where).isPositive();
            assertThat(List.of("ss", "ts", "ps")).contains(hit.get("surface").asText());
            for (int c = 0; c < 3; c++) sum[c] = ray.get("ambient").get(c).asDouble();
            for (JsonNode l : ray.get("lights")) {
                checkLight(l, where);
                for (int c = 0; c < 3; c++) {
                    sum[c] += l.get("diffuse").get(c).asDouble();
                    sum[c] += l.get("specular").get(c).asDouble();
                }
            }
            JsonNode mirror = ray.get("reflection");
            assertThat(mirror.isNull()).as(where).isEqualTo(!ray.get("no_reflection").isNull());
            if (!mirror.isNull()) {
                checkRay(mirror, depth + 1, where);
                JsonNode ks = hit.get("material").get("ks");
                for (int c = 0; c < 3; c++) sum[c] += ks.get(c).asDouble() * mirror.get("colour").get(c).asDouble();
            }
        }
        for (int c = 0; c < 3; c++) {
            assertThat(ray.get("sum").get(c).asDouble()).as("%s: sum, channel %d", where, c).isEqualTo(sum[c]);
            double clamped = sum[c] > 1 ? 1 : sum[c] > 0 ? sum[c] : 0;
            assertThat(ray.get("colour").get(c).asDouble()).as("%s: colour, channel %d", where, c).isEqualTo(clamped);
        }
    }

    /** What a light's record must say of itself, whatever the scene. */
    private static void checkLight(JsonNode l, String where) {
        JsonNode shadow = l.get("shadow_ray");
        boolean shadowed = l.get("shadowed").asBoolean();
        boolean added = false;
        for (int c = 0; c < 3; c++) added |= l.get("diffuse").get(c).asDouble() != 0 || l.get("specular").get(c).asDouble() != 0;
        if (!l.get("n_dot_l").isNull()) assertThat(l.get("faces").asBoolean()).as(where).isEqualTo(l.get("n_dot_l").asDouble() > 0);
        if (!l.get("faces").asBoolean() || shadowed) assertThat(added).as(where).isFalse();
        if (shadow.isNull()) {
            assertThat(shadowed).isFalse();
            return;
        }
        assertThat(shadowed).isEqualTo(shadow.get("occluded").asBoolean());
        double tMin = shadow.get("t_min").asDouble(), tMax = shadow.get("t_max").isNull() ? Double.POSITIVE_INFINITY : shadow.get("t_max").asDouble();
        JsonNode occluder = shadow.get("occluder");
        // the verdict and the extra nearest-hit query agree: blocked exactly when an occluder is named
        assertThat(occluder.isNull()).as(where).isEqualTo(!shadowed);
        if (shadowed) {
            assertThat(occluder.get("t").asDouble()).as(where).isGreaterThan(tMin).isLessThan(tMax);
            assertThat(l.get("occluder_line").asInt()).as(where).isEqualTo(occluder.get("line").asInt());
        } else {
            assertThat(l.get("occluder_line").isNull()).isTrue();
        }
        for (JsonNode o : shadow.get("excluded")) assertThat(o.get("t").asDouble()).as(where).isGreaterThan(0).isLessThanOrEqualTo(tMin);
    }

    private static JsonNode parse(String json) {
        try {
            return JSON.readTree(json);
        } catch (IOException e) {
            throw new UncheckedIOException(json, e);
        }
    }

    private static String hex(int rgb) { return String.format("#%06x", rgb); }
}
