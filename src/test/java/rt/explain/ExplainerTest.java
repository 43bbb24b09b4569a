package rt.explain;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.junit.jupiter.api.Test;
import rt.explain.PixelExplanation.LightTerm;
import rt.explain.PixelExplanation.Ray;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.parse.SourceInput;
import rt.render.Mode;
import rt.render.Renderer;
import rt.render.RenderOptions;

/** What an explanation says, on scenes built so that the answer is known. */
class ExplainerTest {
    static final RenderOptions REFERENCE = new RenderOptions(512, 512, 1, Mode.REFERENCE, 1);

    static PixelExplanation explain(String text, RenderOptions options, int x, int y) {
        ReadResult r = SceneReader.read(text);
        assertThat(r.diagnostics()).isEmpty();
        return new Explainer(r.scene(), r.sources(), options).explain(x, y);
    }

    static Ray primary(PixelExplanation e) { return e.samples().get(0).ray(); }

    static String lines(String... lines) { return String.join("\n", lines) + "\n"; }

    @Test
    void aSurfaceInsideModelsNamesItsLineTheIoChainAndTheMaterialLines() {
        String scene = lines(
                "vv 0 0 5 0 0 -1",      // 1
                "cc 0",                 // 2
                "vv 0 10 5 0 0 0",      // 3
                "pl 1 0.8",             // 4
                "am 0.1 0.2 0.3",       // 5
                "so tile",              // 6
                "dm 0.5 0.5 0.5",       // 7
                "vv -1 -1 0 0 0 0",     // 8
                "vv 1 -1 0 0 0 0",      // 9
                "vv 0 1 0 0 0 0",       // 10
                "ts 2 3 4",             // 11
                "eo h",                 // 12
                "so row",               // 13
                "tx 0 0 -1",            // 14
                "io tile",              // 15
                "eo h",                 // 16
                "io row");              // 17
        Ray ray = primary(explain(scene, REFERENCE, 256, 256));
        assertThat(ray.hit().surface().type()).isEqualTo("ts");
        assertThat(ray.hit().surface().line().at()).isEqualTo("rts:11");
        assertThat(ray.hit().surface().placedBy()).extracting(p -> p.model() + "@" + p.line().at())
                .containsExactly("row@rts:17", "tile@rts:15");
        // z = 5 to −2 (the tx is still current at the io row line too), along a d of length √3/2
        assertThat(ray.hit().t()).isCloseTo(7 / (Math.sqrt(3) / 2), within(1e-9));
        var m = ray.hit().material();
        assertThat(m.am().at()).isEqualTo("rts:5");
        assertThat(m.dm().at()).isEqualTo("rts:7");
        assertThat(m.sm().isNone()).isTrue();
        assertThat(ray.ambient().x()).isEqualTo(0.1 * 1.0);
        LightTerm light = ray.lights().get(0);
        assertThat(light.line().at()).isEqualTo("rts:4");
        assertThat(light.type()).isEqualTo("pl");
        assertThat(light.faces()).isTrue();
        assertThat(light.shadowed()).isFalse();
        String text = ExplanationText.of(explain(scene, REFERENCE, 256, 256));
        assertThat(text).contains("hit ts rts:11 at t = 8.0829", "in model 'row' placed at rts:17, in model 'tile' placed at rts:15",
                "k_a (0.1, 0.2, 0.3) (rts:5)", "k_d (0.5, 0.5, 0.5) (rts:7)", "p 64 (initial)", "light pl rts:4");
    }

    /**
     * The camera looks down at the floor's origin; a wall stands 0.005 behind that point,
     * between it and a light 10 away, so the shadow ray meets the wall at segment parameter
     * 0.0005: reference mode's 0.001 rule lets the light through, precise mode does not.
     */
    static final String WALL = lines(
            "vv 0 5 5 0 -1 -1",          // 1 camera
            "cc 0",                      // 2
            "vv 0 1 -10 0 0 0",          // 3
            "pl 1 1",                    // 4 the light behind the wall
            "vv 0 0 0 0 1 0",            // 5
            "ps 2",                      // 6 the floor
            "vv -1 -0.1 -0.005 0 0 0",   // 7
            "vv 1 -0.1 -0.005 0 0 0",    // 8
            "vv 0 2 -0.005 0 0 0",       // 9
            "ts 3 4 5");                 // 10 the wall

    @Test
    void referenceModeNamesTheOccluderThatTheThousandthRuleLetThrough() {
        Ray ray = primary(explain(WALL, REFERENCE, 256, 256));
        assertThat(ray.hit().surface().line().at()).isEqualTo("rts:6");
        LightTerm light = ray.lights().get(0);
        assertThat(light.shadowed()).isFalse();
        assertThat(light.shadow().tMin()).isEqualTo(0.001);
        assertThat(light.shadow().excluded()).anySatisfy(o -> {
            assertThat(o.surface().line().at()).isEqualTo("rts:10");
            assertThat(o.t()).isCloseTo(0.0005, within(1e-6));
            assertThat(o.self()).isFalse();
        });
        assertThat(light.diffuse().x()).isPositive();
        assertThat(ExplanationText.of(explain(WALL, REFERENCE, 256, 256)))
                .contains("not counted (t <= 0.001): ts rts:10 at t = 0.0005");
    }

    @Test
    void preciseModeNamesTheSameSurfaceAsTheOccluder() {
        Ray ray = primary(explain(WALL, REFERENCE.withMode(Mode.PRECISE), 256, 256));
        LightTerm light = ray.lights().get(0);
        assertThat(light.shadowed()).isTrue();
        assertThat(light.shadow().occluder().surface().line().at()).isEqualTo("rts:10");
        assertThat(light.shadow().occluder().t()).isCloseTo(0.0005, within(1e-6));
        assertThat(light.shadow().excluded()).isEmpty(); // precise mode starts at an offset and counts everything beyond
        assertThat(light.diffuse()).isEqualTo(rt.math.Vec3.ZERO);
        assertThat(light.note()).isEqualTo("in shadow: nothing added");
    }

    /** A mirror sphere over a floor: the reasons a chain ends. */
    static String mirrors(String settings, String floorSpecular) {
        return lines(
                settings,
                "vv 0 0 6 0 0 -1", "cc 0",
                "vv 0 8 6 0 0 0", "pl 1 1",
                "sm 1 1 1 64",
                "vv 0 0 0 1 0 0", "ss 2",
                "sm " + floorSpecular + " 8",
                "vv 0 -1 0 0 1 0", "ps 3");
    }

    @Test
    void aChainEndsAtDepthMOrAtANonMirror() {
        // pixel (256, 290): below the sphere's centre, so the mirror ray goes down to the floor
        Ray ray = primary(explain(mirrors("se d s a 1 1", "0.5 0.5 0.5"), REFERENCE, 256, 290));
        assertThat(ray.hit().surface().type()).isEqualTo("ss");
        assertThat(ray.reflection()).isNotNull();
        assertThat(ray.reflection().hit().surface().type()).isEqualTo("ps");
        assertThat(ray.reflection().reflection()).isNull();
        assertThat(ray.reflection().noReflection()).isEqualTo("depth m = 1 reached");

        Ray deeper = primary(explain(mirrors("se d s a 5 1", "0 0 0"), REFERENCE, 256, 290));
        assertThat(deeper.reflection().noReflection()).isEqualTo("k_s is zero: not a mirror");

        Ray off = primary(explain(mirrors("se d s a 0 1", "0 0 0"), REFERENCE, 256, 290));
        assertThat(off.noReflection()).isEqualTo("mirror reflection is off (m = 0)");
    }

    /** Two facing parallel mirrors, the camera between them looking along their normal. */
    static String corridor(String ka, String ks) {
        return lines("se x x x 5000 1",
                "vv 0 0 0 0 0 -1", "cc 0",
                "am " + ka,
                "sm " + ks + " 1",
                "vv 0 0 -1 0 0 1", "ps 1",
                "vv 0 0 1 0 0 -1", "ps 2");
    }

    @Test
    void aChainEndsAtTheBoundOrWhereItsRestCannotChangeTheBytes() {
        // black perfect mirrors: nothing ever settles the colour, so the hard bound ends the chain
        Ray r = primary(explain(corridor("0 0 0", "1 1 1"), REFERENCE, 256, 256));
        while (r.reflection() != null) r = r.reflection();
        assertThat(r.depth()).isEqualTo(Renderer.MAX_MIRROR_DEPTH);
        assertThat(r.noReflection()).isEqualTo("the bound of " + Renderer.MAX_MIRROR_DEPTH + " bounces reached");

        // grey mirrors: 0.1 per bounce, clamped to 1 after ten; the rest can change nothing then
        PixelExplanation white = explain(corridor("0.1 0.1 0.1", "1 1 1"), REFERENCE, 256, 256);
        assertThat(white.rgb()).isEqualTo(0xffffff);
        Ray grey = primary(white);
        while (grey.reflection() != null) grey = grey.reflection();
        assertThat(grey.depth()).isBetween(9L, 12L);
        assertThat(grey.noReflection()).startsWith("the rest of the mirror chain can add at most");
    }

    @Test
    void aCurvedTriangleShowsItsBlendedNormalUnrenormalisedInReferenceModeOnly() {
        String scene = lines(
                "vv 0 0 5 0 0 -1", "cc 0", "vv 0 0 10 0 0 0", "pl 1 1",
                "vv -1 -1 0 -1 0 1", "vv 1 -1 0 1 0 1", "vv 0 1 0 0 1 1", "ts 2 3 4");
        PixelExplanation.Hit ref = primary(explain(scene, REFERENCE, 256, 270)).hit();
        assertThat(ref.curved()).isTrue();
        assertThat(ref.normal().length()).isLessThan(0.999);
        assertThat(ref.barycentric().x() + ref.barycentric().y() + ref.barycentric().z()).isCloseTo(1, within(1e-12));
        PixelExplanation.Hit precise = primary(explain(scene, REFERENCE.withMode(Mode.PRECISE), 256, 270)).hit();
        assertThat(precise.normal().length()).isCloseTo(1, within(1e-12));
    }

    @Test
    void aRayFromInsideASphereMeetsItsInside() {
        Ray ray = primary(explain(lines("vv 0 0 0 0 0 -1", "cc 0", "vv 0 0 0 3 0 0", "ss 1"), REFERENCE, 100, 100));
        assertThat(ray.hit().outside()).isFalse();
        assertThat(ray.reflection().hit().outside()).isFalse(); // the default k_s = 1 and m = 1: one bounce inside
    }

    @Test
    void lightsThatAddNothingSayWhy() {
        String scene = lines(
                "vv 0 0 5 0 0 -1", "cc 0",
                "vv 0 0 10 0 0 0", "pl 1 0",           // 3, 4: intensity 0
                "vv 0 0 -10 0 0 0", "pl 2 1",          // 5, 6: behind the surface
                "vv 0 0 0 0 0 -1", "dl 3 1",           // 7, 8: directional, towards the surface's front
                "sm 0 0 0 1",
                "vv 0 0 0 0 0 1", "ps 4");
        Ray ray = primary(explain(scene, REFERENCE, 256, 256));
        assertThat(ray.lights()).extracting(LightTerm::note).containsExactly(
                "intensity 0: it lights nothing",
                "faces away (n.l <= 0): no shadow ray, nothing added",
                "lit");
        assertThat(ray.lights().get(2).shadow().tMax()).isInfinite();
        assertThat(ray.noReflection()).isEqualTo("k_s is zero: not a mirror");
    }

    @Test
    void theMissedRayIsBlackAndTheSamplesAverage() {
        String scene = lines("vv 0 0 -5 1 0 0", "ss 0");
        RenderOptions four = new RenderOptions(64, 64, 4, Mode.REFERENCE, 1);
        PixelExplanation corner = explain(scene, four, 0, 0);
        assertThat(corner.samples()).hasSize(4);
        assertThat(corner.samples()).allSatisfy(s -> {
            assertThat(s.ray().hit()).isNull();
            assertThat(s.ray().colour()).isEqualTo(rt.math.Vec3.ZERO);
            assertThat(s.sx()).isBetween(-0.5, 0.5);
        });
        assertThat(corner.rgb()).isZero();
        assertThat(ExplanationText.of(corner)).contains("sample 4 of 4", "misses everything: black", "mean of the 4 sample colours");
    }

    @Test
    void jsonEscapesFileNamesAndKeepsEveryNumberExact() throws IOException {
        String name = "we\"ird\\ \u00e9t\u00e9\t\u0001.rts";
        InputStream in = new ByteArrayInputStream(WALL.getBytes(StandardCharsets.UTF_8));
        ReadResult r;
        try (SourceInput s = SourceInput.of(List.of(name), List.of(in))) {
            r = SceneReader.read(s);
        }
        PixelExplanation e = new Explainer(r.scene(), r.sources(), REFERENCE).explain(256, 256);
        String json = ExplanationJson.of(e);
        assertThat(json).doesNotContain("\n").matches("\\p{ASCII}*");
        JsonNode doc = new ObjectMapper().readTree(json);
        JsonNode hit = doc.get("samples").get(0).get("hit");
        assertThat(hit.get("at").asText()).isEqualTo(name + ":6");
        assertThat(hit.get("line").asInt()).isEqualTo(6);
        assertThat(hit.get("t").asDouble()).isEqualTo(primary(e).hit().t());
        assertThat(doc.get("pixel").get(0).asInt()).isEqualTo(256);
        assertThat(doc.get("samples").get(0).get("lights").get(0).get("shadow_ray").get("excluded").get(0).get("at").asText())
                .endsWith(":10");
    }
}
